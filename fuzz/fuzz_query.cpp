// libFuzzer target: the parser and the binder on arbitrary bytes. Every input
// must either parse and bind, or throw QueryError; anything else (a crash, an
// ASan report, another exception) is a bug.
#include "query/binder.h"
#include "query/errors.h"
#include "query/parse.h"

#include <cstdint>
#include <string>

namespace {

// Exact matching keeps the target free of WordNet (the label library has its own tests).
class ExactMatcher final : public fsg::ql::LabelMatcher {
 public:
  fsg::ql::TermMatch match(std::string_view t, std::string_view l) const override {
    return {fsg::ql::exact_label_match(t, l) ? 1.0 : 0.0, {}};
  }
  std::string name() const override { return "exact"; }
};

// A small scene (cabinet, drawers, handles, a remote switch) to bind against.
const fsg::ql::SceneData& scene() {
  static const fsg::ql::SceneData data = [] {
    fsg::Scene s;
    s.id = 1;
    s.name = "fuzz";
    std::vector<fsg::Node> nodes;
    std::vector<fsg::Edge> edges;
    const char* labels[] = {"cabinet", "drawer", "drawer handle", "kitchen cabinet", "light switch", "ceiling light",
                            "chest of drawers / dresser", "knob"};
    for (int i = 0; i < 8; ++i) {
      fsg::Node n;
      n.id = i + 1;
      n.label = labels[i];
      n.external_id = "n" + std::to_string(i + 1);
      n.box = fsg::Box3::from_min_max(Eigen::Vector3d(i, 0, 0), Eigen::Vector3d(i + 0.5, 0.5, 0.5));
      n.centroid = n.box.center();
      nodes.push_back(n);
    }
    for (auto [c, p] : {std::pair{2, 1}, {3, 2}, {5, 6}, {8, 7}}) {
      fsg::Edge e;
      e.child_id = c, e.parent_id = p;
      edges.push_back(e);
    }
    return fsg::ql::SceneData::build(s, nodes, edges, {});
  }();
  return data;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fsg::ql::ast::Statement st = fsg::ql::parse_statement(text);
    if (!st.chain.terms.empty()) {
      static const ExactMatcher matcher;
      fsg::ql::LabelScoreCache cache;
      const fsg::ql::BoundChain b = fsg::ql::bind_chain(st.chain, st.answer ? &*st.answer : nullptr, scene(),
                                                        matcher, cache, text);
      (void)b;
    }
  } catch (const fsg::ql::QueryError& e) {
    (void)e.what();
  }
  return 0;
}
