// Calibration of answer probabilities against ground truth (docs/evaluation.md,
// "Answer probabilities"): is a row printed with probability 0.3 the right
// answer 3 times in 10? The sample set comes from the ground truth, not from
// what the method returns: for each chain shape (U <- C <- O, U <- O, C <- O)
// the queries formed from the ground-truth labels, every row they return
// (tentative nodes and low posteriors included) a sample, right when each node
// of the row's chain is matched to the nodes of a ground-truth chain of the
// query. The probability is the query library's own (Row::probability).
#pragma once

#include "engine/eval/calibration.h"
#include "engine/eval/evaluation.h"

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace fsg::ql {
class Connection;
}

namespace fsg::eval {

// One query formed from ground-truth labels, with the ground-truth chains it
// asks for: every chain of the graph with these labels, in this shape.
struct AnswerQuery {
  std::string shape;  // "U <- C <- O", "U <- O" or "C <- O" (the ground-truth roles)
  std::string text;   // the chain in FSGQL, each label quoted: "handle" <- "drawer" <- "cabinet"
  // Ground-truth node ids in term order (left to right), sorted, distinct.
  std::vector<std::vector<NodeId>> chains;
};

// One query per distinct (shape, labels) of the ground truth's chains, in the
// order of (shape, text). A chain follows edges of either kind (part, remote)
// from child to parent, as `<-` does; U, C, O are the ground-truth roles.
std::vector<AnswerQuery> answer_queries(const SceneGraph& truth);

// A row's chain (the ids of the path's nodes that matched a term, in term
// order) is right when it has a node per term, every node is matched to a
// ground-truth node (`truth_of`: predicted -> ground truth) and the matched
// ids are one of the query's chains.
bool answer_row_right(const AnswerQuery& query, const std::vector<NodeId>& chain,
                      const std::unordered_map<NodeId, NodeId>& truth_of);

struct AnswerSamples {
  std::vector<CalibrationSample> rows;  // every returned row: (Row::probability, right)
  std::map<std::string, std::vector<CalibrationSample>> by_shape;
  std::size_t queries{0};
  std::vector<std::string> errors;  // queries the library refused: "QUERY: ERROR"
};

// Runs every answer query of `truth` in scene `scene` through `connection`
// (tentative nodes allowed, min_p 0: no edge cut) and scores each row.
// `matching` must be the evaluation with include_tentative set, as for
// calibration_samples().
AnswerSamples answer_samples(ql::Connection& connection, const std::string& scene, const SceneGraph& truth,
                             const EvalReport& matching);

void append(AnswerSamples& total, const AnswerSamples& scene);

}  // namespace fsg::eval
