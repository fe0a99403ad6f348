#include "python/src/results.h"

#include "fsg/query.h"
#include "query/format.h"

#include <nlohmann/json.hpp>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

namespace fsg::py {
namespace {

namespace pyb = pybind11;
using ql::PathStep;
using ql::Result;
using ql::Row;

// The edge from a path step to the next one: the JSON's "edge" object.
struct StepEdge {
  double posterior{0};
  std::string kind;
  std::string arrow;
  std::string relation;
};

const char* kind_name(ql::StatementKind k) {
  switch (k) {
    case ql::StatementKind::Find: return "find";
    case ql::StatementKind::Count: return "count";
    case ql::StatementKind::Explain: return "explain";
    case ql::StatementKind::Show: return "show";
    case ql::StatementKind::Path: return "path";
  }
  return "find";
}

pyb::object text_or_none(const std::string& s) { return s.empty() ? pyb::none() : pyb::object(pyb::str(s)); }

const Row& row_at(const Result& r, pyb::ssize_t i) {
  const auto n = static_cast<pyb::ssize_t>(r.rows().size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw pyb::index_error("row index out of range");
  return r.rows()[static_cast<std::size_t>(i)];
}

// (N, 3) float64 of one vector per row.
template <class Get>
pyb::array_t<double> stack(const Result& r, Get get) {
  pyb::array_t<double> a({static_cast<pyb::ssize_t>(r.rows().size()), pyb::ssize_t{3}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.rows().size(); ++i) {
    const Eigen::Vector3d& x = get(r.rows()[i]);
    for (int k = 0; k < 3; ++k) v(static_cast<pyb::ssize_t>(i), k) = x[k];
  }
  return a;
}

// result[i], with Python's negative indices; result[a:b:c] is a list of rows.
pyb::object item(const pyb::object& self, const pyb::object& index) {
  const Result& r = self.cast<const Result&>();
  if (pyb::isinstance<pyb::slice>(index)) {
    pyb::ssize_t start = 0, stop = 0, step = 0, length = 0;
    if (!index.cast<pyb::slice>().compute(static_cast<pyb::ssize_t>(r.rows().size()), &start, &stop, &step, &length))
      throw pyb::error_already_set();
    pyb::list out;
    for (pyb::ssize_t k = 0; k < length; ++k, start += step)
      out.append(pyb::cast(&r.rows()[static_cast<std::size_t>(start)], pyb::return_value_policy::reference_internal, self));
    return std::move(out);
  }
  if (!PyIndex_Check(index.ptr()))
    throw pyb::type_error("Result indices must be integers or slices, not " +
                          std::string(pyb::str(pyb::type::handle_of(index).attr("__name__"))));
  const Row& row = row_at(r, PyNumber_AsSsize_t(index.ptr(), PyExc_IndexError));
  if (PyErr_Occurred()) throw pyb::error_already_set();
  return pyb::cast(&row, pyb::return_value_policy::reference_internal, self);
}

std::string row_repr(const Row& row) {
  return "<fsg.Row #" + std::to_string(row.id) + (row.external_id.empty() ? "" : " (" + row.external_id + ")") + " '" +
         row.label + "' " + row.role + " confidence=" + std::to_string(row.confidence) + ">";
}

}  // namespace

pyb::object python_of(const nlohmann::json& j) { return pyb::module_::import("json").attr("loads")(j.dump()); }

// One row as its object in `fsg query --json`. Python's results are always in
// the scene frame (Database.query never asks for the world frame), where the
// JSON row has no oriented_box.
pyb::object row_dict(const Row& row) {
  const Result one(ql::StatementKind::Find, "", {row}, 1, "", "");
  return python_of(ql::result_json(one)["rows"][0]);
}

void register_results(pyb::module_& m) {
  pyb::class_<StepEdge>(m, "StepEdge", "The edge from a path step to the next step.")
      .def_readonly("posterior", &StepEdge::posterior, "The edge's posterior.")
      .def_readonly("kind", &StepEdge::kind, "'part' or 'remote'.")
      .def_readonly("arrow", &StepEdge::arrow, "'<-': this step is the child of the next; '->': its parent.")
      .def_readonly("relation", &StepEdge::relation, "The edge's relation text (the affordance), may be ''.")
      .def("__repr__", [](const StepEdge& e) { return "<fsg.StepEdge " + e.arrow + " " + e.kind + " " + std::to_string(e.posterior) + ">"; });

  pyb::class_<PathStep>(m, "PathStep", "One node of the path that justified a row, in chain order.")
      .def_readonly("id", &PathStep::id)
      .def_readonly("external_id", &PathStep::external_id)
      .def_readonly("label", &PathStep::label)
      .def_readonly("role", &PathStep::role, "'object', 'carrier' or 'unit'.")
      .def_readonly("term", &PathStep::term, "Index of the query term it matched; -1: an intermediate node of `<<-`.")
      .def_readonly("label_score", &PathStep::label_score,
                    "The term's label-match score of this node (1: an identical label, *, #ref, or no term), a "
                    "factor of the row's probability.")
      .def_readonly("label_from_votes", &PathStep::label_from_votes,
                    "True when the node matched its term by its label votes, not its label.")
      .def_property_readonly(
          "edge",
          [](const PathStep& s) -> std::optional<StepEdge> {
            if (!s.posterior) return std::nullopt;
            return StepEdge{*s.posterior, s.edge_kind, s.arrow, s.relation};
          },
          "The edge to the next step (StepEdge), None on the last step.")
      .def("__repr__", [](const PathStep& s) { return "<fsg.PathStep #" + std::to_string(s.id) + " '" + s.label + "'>"; });

  pyb::class_<ql::LabelSuggestion>(m, "LabelSuggestion",
                                   "A term whose label matched no node, and the scene's labels nearest to it.")
      .def_readonly("term", &ql::LabelSuggestion::term, "The label as written in the query.")
      .def_readonly("labels", &ql::LabelSuggestion::labels, "The nearest labels, closest first (at most 3).")
      .def("__repr__", [](const ql::LabelSuggestion& s) {
        std::string l;
        for (const std::string& x : s.labels) l += (l.empty() ? "" : ", ") + ("'" + x + "'");
        return "<fsg.LabelSuggestion '" + s.term + "' -> [" + l + "]>";
      });

  pyb::class_<ql::Alternative>(m, "Alternative",
                               "Another way a row's answer could have gone (docs/query-language.md, "
                               "\"Probability, alternatives and near-misses\").")
      .def_readonly("kind", &ql::Alternative::kind,
                    "'parent': a path edge's child may belong to another parent (path: child and runner-up); "
                    "'position': a selector may pick another candidate (path: the whole chain through it).")
      .def_readonly("probability", &ql::Alternative::probability,
                    "'parent': the runner-up's posterior; 'position': the chain's answer probability.")
      .def_readonly("id", &ql::Alternative::id, "The alternative's node (the runner-up parent; 0: no parent).")
      .def_readonly("label", &ql::Alternative::label)
      .def_readonly("path", &ql::Alternative::path, "list of PathStep.")
      .def_readonly("reason", &ql::Alternative::reason)
      .def("__repr__", [](const ql::Alternative& a) {
        return "<fsg.Alternative " + a.kind + " #" + std::to_string(a.id) + " p=" + std::to_string(a.probability) + ">";
      });

  pyb::class_<Row>(m, "Row", "One answer: a node with its geometry, path and confidence.")
      .def_readonly("scene", &Row::scene, "The scene the node is in (rows of `in all scenes` come from several).")
      .def_readonly("scene_id", &Row::scene_id, "That scene's id.")
      .def_readonly("id", &Row::id, "Store id.")
      .def_readonly("external_id", &Row::external_id, "Id in the dataset it came from ('' when none).")
      .def_readonly("label", &Row::label)
      .def_readonly("role", &Row::role, "'object', 'carrier' or 'unit'.")
      .def_readonly("centroid", &Row::centroid,
                    "(3,) float64, metres in the result's frame (Result.frame): the scene frame, "
                    "gravity-aligned as stored (read-only view).")
      .def_readonly("box_min", &Row::box_min, "(3,) float64, in the result's frame.")
      .def_readonly("box_max", &Row::box_max, "(3,) float64, in the result's frame.")
      .def_readonly("score", &Row::score, "The node's detection score.")
      .def_readonly("confidence", &Row::confidence, "Product of the path's edge posteriors x the label-match scores.")
      .def_readonly("probability", &Row::probability,
                    "The answer probability: confidence x P(exists) of every node on the path (1 where the store "
                    "has none). Rows rank by it.")
      .def_property_readonly("reason", [](const Row& r) { return text_or_none(r.reason); },
                             "Why the decision is not clear (runner-up parent, position, label, tentative node), "
                             "None when it is; for a near miss: what missed the cut.")
      .def_readonly("alternatives", &Row::alternatives, "list of Alternative (other parents or chains).")
      .def_readonly("existence", &Row::existence,
                    "P(the node exists) from ingest's existence belief; None for imported graphs.")
      .def_readonly("tentative", &Row::tentative,
                    "Existence not yet above its threshold (only in results asked with tentative=True).")
      .def_readonly("view_dependent", &Row::view_dependent, "An ordinal was taken in the scene's reference view.")
      .def_readonly("approach", &Row::approach,
                    "NodeFrame: how to come at the node (a grasp approaches along -approach.front), with its source.")
      .def_readonly("path", &Row::path, "list of PathStep, left to right.")
      .def("to_dict", &row_dict,
           "The row as plain Python values: exactly its object in `fsg query --json` (id, external_id, "
           "label, role, centroid, box_min, box_max, score, confidence, probability, view_dependent, existence, "
           "tentative, approach {front, right, up, source}, path [{id, external_id, label, role, term, "
           "edge {posterior, kind, arrow, relation}}], reason, alternatives); json.dumps takes it.")
      .def("__repr__", &row_repr);

  pyb::class_<Result, std::shared_ptr<Result>>(m, "Result",
                                                "The answer to one statement: a sequence of Row plus the scene, "
                                                "kind, count, note and text (explain/show/path).")
      .def("__len__", [](const Result& r) { return r.rows().size(); })
      .def("__getitem__", &item, pyb::arg("index"),
           "result[i] is a Row (negative i counts from the end); result[a:b] a list of Row, as for a list.")
      .def(
          "__iter__", [](const Result& r) { return pyb::make_iterator(r.rows().begin(), r.rows().end()); },
          pyb::keep_alive<0, 1>())
      .def_property_readonly(
          "rows",
          [](const pyb::object& self) {
            pyb::list out;
            for (const Row& row : self.cast<const Result&>().rows())
              out.append(pyb::cast(&row, pyb::return_value_policy::reference_internal, self));
            return out;
          },
          "list of Row (each a view into this result).")
      .def_property_readonly("scene", [](const Result& r) { return r.all_scenes() ? pyb::none() : pyb::object(pyb::str(r.scene())); },
                             "The scene that answered; None for `in all scenes` (each Row.scene says).")
      .def_property_readonly("all_scenes", [](const Result& r) { return r.all_scenes(); },
                             "True when the statement ran in every scene (`in all scenes`, all_scenes=True).")
      .def_property_readonly(
          "suggestions", [](const Result& r) { return r.suggestions(); },
          "For an empty answer: a LabelSuggestion (term 'handel', labels ['handle']) for each term whose label "
          "matched no node, with the nearest labels (closest first, at most 3); [] otherwise.")
      .def_property_readonly(
          "near_misses",
          [](const pyb::object& self) {
            pyb::list out;
            for (const Row& row : self.cast<const Result&>().near_misses())
              out.append(pyb::cast(&row, pyb::return_value_policy::reference_internal, self));
            return out;
          },
          "For an empty or short answer (fewer than 3 rows): the chains just below the cut, best first, at "
          "most 3, as Row with .reason ('1 edge below p >= 0.5: knob #20 <-0.31 drawer #10'); [] otherwise.")
      .def_property_readonly("kind", [](const Result& r) { return kind_name(r.kind()); },
                             "'find', 'count', 'explain', 'show' or 'path'.")
      .def_property_readonly("count", [](const Result& r) { return r.total_rows(); },
                             "Rows before the limit (the answer of `count`).")
      .def_property_readonly("frame", [](const Result& r) { return r.frame() == ql::GeometryFrame::World ? "world" : "scene"; },
                             "The frame of the rows' geometry: 'scene' (gravity-aligned, as stored) or 'world'.")
      .def_property_readonly("note", [](const Result& r) { return text_or_none(r.note()); },
                             "Why a result is empty or cut; None otherwise.")
      .def_property_readonly("text", [](const Result& r) { return text_or_none(r.text()); },
                             "explain: the plan; show/path: the details; None otherwise.")
      .def_property_readonly("centroids", [](const Result& r) { return stack(r, [](const Row& x) -> const Eigen::Vector3d& { return x.centroid; }); },
                             "(N, 3) float64 of the rows' centroids.")
      .def_property_readonly(
          "boxes",
          [](const Result& r) {
            pyb::array_t<double> a({static_cast<pyb::ssize_t>(r.rows().size()), pyb::ssize_t{2}, pyb::ssize_t{3}});
            auto v = a.mutable_unchecked<3>();
            for (std::size_t i = 0; i < r.rows().size(); ++i)
              for (int k = 0; k < 3; ++k) {
                v(static_cast<pyb::ssize_t>(i), 0, k) = r.rows()[i].box_min[k];
                v(static_cast<pyb::ssize_t>(i), 1, k) = r.rows()[i].box_max[k];
              }
            return a;
          },
          "(N, 2, 3) float64: [i, 0] = box_min, [i, 1] = box_max.")
      .def(
          "to_dict", [](const Result& r) { return python_of(ql::result_json(r)); },
          "The whole answer as plain Python values: exactly the document of `fsg query --json` (scene, "
          "kind, rows (as Row.to_dict), frame, count, note, and text for explain/show/path).")
      .def("__repr__", [](const Result& r) {
        return "<fsg.Result " + std::string(kind_name(r.kind())) +
               (r.all_scenes() ? std::string(" in all scenes") : " in '" + r.scene() + "'") + ": " +
               std::to_string(r.rows().size()) + " rows>";
      });
}

}  // namespace fsg::py
