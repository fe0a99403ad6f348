// The statement engine behind fsg::ql::Connection: scene selection, binding,
// planning and execution of find / count / explain, and show / path.
#pragma once

#include "fsg/query.h"
#include "query/executor.h"
#include "query/label_matcher.h"

#include <atomic>
#include <map>
#include <memory>
#include <string>

namespace fsg::ql {

class Engine {
 public:
  explicit Engine(Store store, const LabelMatcher& matcher = default_label_matcher());

  // Throws QueryError (caret messages) and StoreError; Connection turns them into Results.
  Result run(const std::string& text, const QueryOptions& options);

  bool use_scene(const std::string& name_or_id);
  const std::string& current_scene() const { return current_; }
  std::vector<std::string> scene_names() const;
  SceneContext* context(const std::string& name_or_id);  // nullptr: no such scene
  SceneContext* context_of_node(std::int64_t id);
  // A node's approach frame (Row::approach); empty when there is no such node.
  std::optional<NodeFrame> approach_of(std::int64_t id);
  void refresh() { contexts_.clear(); }
  // Async-signal-safe: the running statement (if any) stops with "interrupted".
  void interrupt() { interrupted_.store(true, std::memory_order_relaxed); }
  const Store& store() const { return store_; }

 private:
  std::optional<Scene> find_scene(const std::string& name_or_id) const;
  SceneContext& context(const Scene& scene);
  Result show(const ast::Statement& st, SceneContext& ctx);
  Result finish(Result r, SceneContext& ctx, const QueryOptions& options);
  void finish_rows(std::vector<Row>& rows, SceneContext& ctx, const QueryOptions& options);
  // A find / count / explain in one scene: its rows, the labels that matched
  // nothing (when there is no row) and the plan (explain).
  struct SceneAnswer {
    ExecutionResult ex;
    std::vector<std::string> unmatched;
    std::string plan;
  };
  SceneAnswer answer_in(const ast::Statement& st, const std::string& text, SceneContext& ctx,
                        const QueryOptions& options);
  Result run_all_scenes(const ast::Statement& st, const std::string& text, const QueryOptions& options);
  static std::vector<std::string> suggestion_labels(const std::vector<SceneContext*>& contexts);
  static std::vector<LabelSuggestion> suggest_labels(const std::vector<std::string>& unmatched,
                                                     const std::vector<std::string>& labels);
  static std::string hint_text(const std::vector<LabelSuggestion>& suggestions);
  Result path(const ast::Statement& st, SceneContext& ctx);

  Store store_;
  const LabelMatcher& matcher_;
  std::string current_;
  std::map<SceneId, std::unique_ptr<SceneContext>> contexts_;
  std::atomic<bool> interrupted_{false};
  static_assert(std::atomic<bool>::is_always_lock_free, "interrupt() is called from signal handlers");
};

}  // namespace fsg::ql
