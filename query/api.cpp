// The public API edge: exceptions stop here and become Result / Database errors.
#include "fsg/query.h"

#include "query/engine.h"
#include "query/errors.h"
#include "query/parse.h"

namespace fsg::ql {

Result Result::failure(std::string error) {
  Result r;
  r.error_ = error.empty() ? "unknown error" : std::move(error);
  return r;
}

Result::Result(StatementKind kind, std::string scene, std::vector<Row> rows, std::size_t total, std::string note,
               std::string text)
    : kind_(kind), scene_(std::move(scene)), note_(std::move(note)), text_(std::move(text)), rows_(std::move(rows)),
      total_(total) {}

struct Connection::Impl {
  std::unique_ptr<Engine> engine;
  std::string error;  // why there is no engine
  std::string none;
};

Connection::Connection(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Connection::Connection(Connection&&) noexcept = default;
Connection& Connection::operator=(Connection&&) noexcept = default;
Connection::~Connection() = default;

Result Connection::execute(const std::string& statement, const QueryOptions& options) {
  if (!impl_->engine) return Result::failure(impl_->error);
  try {
    return impl_->engine->run(statement, options);
  } catch (const std::exception& e) {
    return Result::failure(e.what());
  }
}

void Connection::interrupt() {
  if (impl_ && impl_->engine) impl_->engine->interrupt();
}

bool Connection::use_scene(const std::string& name_or_id) {
  if (!impl_->engine) return false;
  try {
    return impl_->engine->use_scene(name_or_id);
  } catch (const std::exception&) {
    return false;
  }
}

const std::string& Connection::current_scene() const {
  return impl_->engine ? impl_->engine->current_scene() : impl_->none;
}

std::vector<std::string> Connection::scenes() const {
  if (!impl_->engine) return {};
  try {
    return impl_->engine->scene_names();
  } catch (const std::exception&) {
    return {};
  }
}

std::vector<std::string> Connection::labels(const std::string& scene) const {
  if (!impl_->engine) return {};
  try {
    SceneContext* c = impl_->engine->context(scene);
    return c ? c->data.labels : std::vector<std::string>{};
  } catch (const std::exception&) {
    return {};
  }
}

std::vector<std::string> Connection::node_refs(const std::string& scene) const {
  if (!impl_->engine) return {};
  try {
    SceneContext* c = impl_->engine->context(scene);
    std::vector<std::string> out;
    if (!c) return out;
    for (const Node& n : c->data.nodes) {
      out.push_back("#" + std::to_string(n.id));
      if (!n.external_id.empty()) out.push_back("#" + n.external_id);
    }
    return out;
  } catch (const std::exception&) {
    return {};
  }
}

std::optional<NodeFrame> Connection::frame(std::int64_t node_id) {
  if (!impl_->engine) return std::nullopt;
  try {
    return impl_->engine->approach_of(node_id);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void Connection::refresh() {
  if (impl_->engine) impl_->engine->refresh();
}

Database Database::open(const std::string& path) {
  Database db;
  db.path_ = path;
  try {
    OpenOptions o;
    o.mode = OpenOptions::Mode::ReadOnly;
    Store::open(path, o);
  } catch (const std::exception& e) {
    db.error_ = e.what();
  }
  return db;
}

Connection Database::connect() const {
  auto impl = std::make_unique<Connection::Impl>();
  if (!ok()) {
    impl->error = error_;
  } else {
    try {
      OpenOptions o;
      o.mode = OpenOptions::Mode::ReadOnly;
      impl->engine = std::make_unique<Engine>(Store::open(path_, o));
    } catch (const std::exception& e) {
      impl->error = e.what();
    }
  }
  return Connection(std::move(impl));
}

const std::vector<std::string>& language_keywords() { return keywords(); }

}  // namespace fsg::ql
