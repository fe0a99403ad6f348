#include "cli/repl_session.h"
#include "io/printable.h"

#include "cli/common.h"
#include "cli/look_output.h"
#include "cli/output_file.h"
#include "cli/scene_summary.h"
#include "query/errors.h"
#include "query/format.h"

#include <cctype>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fsg::cli {
namespace {

constexpr int kMaxReadDepth = 16;  // .read inside .read: enough for includes, not for a loop

struct MetaCommand {
  const char* name;
  const char* args;
  const char* help;
};
const std::vector<MetaCommand>& meta_commands() {
  static const std::vector<MetaCommand> all = {
      {".help", "", "this text"},
      {".scenes", "", "the scenes of the database (* the current one)"},
      {".use", "SCENE", "query this scene (name or id) when a statement names none"},
      {".schema", "[SCENE]", "what a scene holds: counts, labels by role, links between labels"},
      {".labels", "[SCENE]", "each label with its role and node count"},
      {".look", "QUERY", "the nodes of QUERY's answer the map is unsure about and where to look (as fsg look)"},
      {".mode", "MODE", "output: table, box, markdown, csv, tsv or json"},
      {".headers", "on|off", "column names in table, box, markdown, csv and tsv output"},
      {".output", "[FILE]", "results to FILE (truncated); without FILE back to standard output"},
      {".once", "FILE", "the next statement's result to FILE"},
      {".read", "FILE", "run the statements and meta commands in FILE"},
      {".bail", "on|off", "stop a script or .read at the first error (exit code 1)"},
      {".timer", "on|off", "print each statement's time (on standard error)"},
      {".min-p", "[P]", "edge cut: follow edges confirmed or with posterior >= P (default 0.5); alone: the current one"},
      {".quit", "", "leave (also .exit, or Ctrl-D)"},
      {".exit", "", ""},
  };
  return all;
}

std::string help_text() {
  std::ostringstream o;
  o << "statements: find Q | count Q | explain Q | show NODE | path NODE   [in scene \"S\"]\n"
       "  e.g. handle <- drawer[2] <- cabinet near kettle     (docs/query-language.md)\n"
       "  ';' separates statements on one line; a statement continues on the next line\n"
       "  after an arrow, and/or/not/of, an open bracket or quote, or a trailing '\\'.\n"
       "meta commands:\n";
  for (const MetaCommand& m : meta_commands()) {
    if (!*m.help) continue;
    const std::string left = std::string(m.name) + (*m.args ? " " : "") + m.args;
    o << "  " << std::left << std::setw(18) << left << m.help << "\n";
  }
  o << "Ctrl-C drops the input being typed, or stops the running statement or .read.\n";
  return o.str();
}

std::string unquoted(std::string s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) s = s.substr(1, s.size() - 2);
  return s;
}

std::optional<bool> on_off(const std::string& arg) {
  if (arg == "on") return true;
  if (arg == "off") return false;
  return std::nullopt;
}

}  // namespace

ReplSession::ReplSession(std::string db_path, ql::Connection conn, bool interactive)
    : db_path_(std::move(db_path)), conn_(std::move(conn)), interactive_(interactive) {}

std::ostream& ReplSession::out() {
  if (once_) return *once_;
  if (output_) return *output_;
  return std::cout;
}

void ReplSession::error(const std::string& raw, const std::string& source, const ReplItem& item) {
  ++errors_;
  const std::string message = io::printable(raw);  // it quotes the statement
  if (interactive_ && source.empty()) {
    std::cerr << "error: " << message << "\n";
    return;
  }
  const std::string of = source.empty() ? "" : " of " + io::printable(source);
  // A query error's position within the statement, made one position in the
  // input ("line 1, column 23" of a statement on line 4 is line 4 of the file).
  if (const auto at = position_in_input(item, message))
    std::cerr << "error at line " << at->line << ", column " << at->column << of << ": " << at->message << "\n";
  else
    std::cerr << "error near line " << item.line << of << ": " << message << "\n";
}

void ReplSession::confirm(const std::string& message) {
  if (interactive_) std::cout << message << "\n";
}

const Store& ReplSession::store() {
  if (!store_) store_.emplace(open_store_for_reading(db_path_));
  return *store_;
}

std::string ReplSession::scene_for_introspection(const std::string& arg) {
  if (!arg.empty()) return unquoted(arg);
  if (!conn_.current_scene().empty()) return conn_.current_scene();
  const std::vector<std::string> scenes = conn_.scenes();
  if (scenes.size() == 1) return scenes.front();
  throw CommandError(scenes.empty() ? std::string("the database holds no scene")
                                    : "the database holds " + std::to_string(scenes.size()) +
                                          " scenes; name one (e.g. .schema " + scenes.front() + ") or .use one");
}

void ReplSession::set_output(const std::string& path, bool once) {
  // Truncating the open database (or a script being read) would destroy it.
  std::vector<std::string> inputs = database_files(db_path_);
  inputs.insert(inputs.end(), reading_.begin(), reading_.end());
  refuse_output_over_input(path, inputs);
  auto file = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*file) throw CommandError("cannot write '" + path + "': " + os_cause());
  (once ? once_ : output_) = std::move(file);
  (once ? once_path_ : output_path_) = path;
}

Completion ReplSession::completions(const std::string& before) {
  if (!vocabulary_) {
    CompletionVocabulary v;
    for (const MetaCommand& m : meta_commands()) v.meta_commands.push_back(m.name);
    const auto quoted_if_spaced = [](std::string s) { return s.find(' ') != std::string::npos ? "\"" + s + "\"" : s; };
    const std::vector<std::string> scenes = conn_.scenes();
    for (const std::string& s : scenes) v.scenes.push_back(quoted_if_spaced(s));
    std::string scene = conn_.current_scene();
    if (scene.empty() && scenes.size() == 1) scene = scenes.front();
    if (!scene.empty()) {
      for (const std::string& l : conn_.labels(scene)) v.labels.push_back(quoted_if_spaced(l));
      v.node_refs = conn_.node_refs(scene);
    }
    vocabulary_ = std::move(v);
  }
  return complete_at(before, *vocabulary_);
}

void ReplSession::run(const std::string& statement) {
  const auto t0 = std::chrono::steady_clock::now();
  ql::QueryOptions options;
  options.min_p = min_p_;
  const ql::Result r = conn_.execute(statement, options);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r.ok()) throw CommandError(r.error() + scene_choice_hint(r.error(), ".use SCENE"));
  require_known_scene(r, conn_);  // as in `fsg query`
  std::ostream& o = out();
  o << ql::format_result(r, mode_, headers_, &o == &std::cout ? stdout_terminal_width() : 0);
  if (ql::machine_readable(mode_) && mode_ != ql::OutputMode::Json && !r.note().empty())
    std::cerr << "note: " << io::printable(r.note()) << "\n";
  if (timer_) std::cerr << "time: " << std::fixed << std::setprecision(3) << ms << " ms\n";
  o.flush();
  if (!o) throw CommandError("cannot write " + (once_ ? "'" + once_path_ + "'" : output_ ? "'" + output_path_ + "'" : std::string("standard output")));
}

ReplSession::Next ReplSession::handle(const ReplItem& item, const std::string& source) {
  if (source.empty()) interrupt_reported_ = false;
  const std::size_t before = errors_;
  Next next = Next::Continue;
  try {
    if (item.kind == ReplItem::Kind::Meta) {
      next = meta(item.text);
    } else {
      run(item.text);
      once_.reset();
    }
  } catch (const std::exception& e) {
    once_.reset();
    // A statement of a .read that Ctrl-C stopped: the .read says where it stopped, once.
    if (!source.empty() && interrupted_ && interrupted_()) {
      ++errors_;
      return Next::Interrupted;
    }
    error(e.what(), source, item);
  }
  if (next == Next::Continue && errors_ > before && bail_ && !(interactive_ && source.empty())) return Next::Stop;
  return next;
}

ReplSession::Next ReplSession::run_lines(std::istream& in, const std::string& source) {
  StatementReader reader;
  std::string line;
  // Ctrl-C (on a terminal) stops a .read before its next item, or in the
  // middle of one; the innermost .read names the line that did not run.
  auto step = [&](const ReplItem& item) {
    const bool reading = !source.empty();
    Next n = reading && interrupted_ && interrupted_() ? Next::Interrupted : handle(item, source);
    if (n == Next::Interrupted && reading && !interrupt_reported_) {
      std::cerr << "interrupted at line " << item.line << " of " << io::printable(source) << "\n";
      interrupt_reported_ = true;
    }
    return n;
  };
  while (std::getline(in, line))
    for (const ReplItem& item : reader.feed(line)) {
      const Next n = step(item);
      if (n != Next::Continue) return n;
    }
  for (const ReplItem& item : reader.finish()) {
    const Next n = step(item);
    if (n != Next::Continue) return n;
  }
  return Next::Continue;
}

ReplSession::Next ReplSession::meta(const std::string& line) {
  std::string cmd = line, arg;
  const std::size_t sp = line.find_first_of(" \t");
  if (sp != std::string::npos) {
    cmd = line.substr(0, sp);
    const std::size_t b = line.find_first_not_of(" \t", sp);
    arg = b == std::string::npos ? "" : line.substr(b);
  }
  if (cmd == ".quit" || cmd == ".exit") return Next::Quit;
  if (cmd == ".help") {
    out() << help_text();
  } else if (cmd == ".scenes") {
    for (const std::string& s : conn_.scenes()) out() << (s == conn_.current_scene() ? "* " : "  ") << s << "\n";
  } else if (cmd == ".use") {
    if (arg.empty()) throw CommandError(".use SCENE (see .scenes)");
    if (!conn_.use_scene(unquoted(arg))) {
      // An ambiguous reference throws its own message (naming both scenes), as in `fsg query --scene`.
      (void)store().find_scene_by_name_or_id(unquoted(arg));
      throw CommandError("no scene '" + unquoted(arg) + "' (see .scenes)");
    }
    confirm("using scene '" + conn_.current_scene() + "'");
  } else if (cmd == ".schema") {
    const std::string wanted = scene_for_introspection(arg);
    out() << describe_scene(store(), resolve_scene(store(), wanted));
  } else if (cmd == ".labels") {
    const std::string wanted = scene_for_introspection(arg);
    const ql::OutputMode m = mode_ == ql::OutputMode::Json ? ql::OutputMode::Table : mode_;
    out() << ql::render_table(label_table(store(), resolve_scene(store(), wanted)), m, headers_);
  } else if (cmd == ".look") {
    if (arg.empty()) throw CommandError(".look QUERY (see docs/planning.md)");
    ql::QueryOptions options;
    if (!conn_.current_scene().empty()) options.scene = conn_.current_scene();
    const LookSettings settings;  // the defaults of `fsg look`
    LookAnswer answer;
    try {
      answer = look(db_path_, arg, options, settings);
    } catch (const LookError& e) {
      throw CommandError(e.what());
    }
    std::ostream& o = out();
    o << (mode_ == ql::OutputMode::Json ? look_answer_json(answer).dump(2) + "\n"
                                        : look_answer_text(answer, settings.decided_probability));
    o.flush();
  } else if (cmd == ".mode") {
    const auto m = ql::parse_output_mode(arg);
    if (!m) throw CommandError(".mode " + ql::output_mode_list() + (arg.empty() ? "" : ", not '" + arg + "'"));
    mode_ = *m;
    confirm(std::string("mode ") + ql::to_string(mode_));
  } else if (cmd == ".headers" || cmd == ".bail" || cmd == ".timer") {
    const auto v = on_off(arg);
    if (!v) throw CommandError(cmd + " on|off");
    (cmd == ".headers" ? headers_ : cmd == ".bail" ? bail_ : timer_) = *v;
    confirm(cmd.substr(1) + " " + arg);
  } else if (cmd == ".min-p") {
    if (arg.empty()) {
      out() << "min-p " << min_p_ << "\n";
    } else {
      double p = -1;
      try {
        std::size_t used = 0;
        p = std::stod(arg, &used);
        if (used != arg.size()) p = -1;
      } catch (const std::exception&) {
        p = -1;
      }
      if (!(p >= 0.0 && p <= 1.0)) throw CommandError(".min-p P: a probability in [0, 1], not '" + arg + "'");
      min_p_ = p;
      confirm("min-p " + arg);
    }
  } else if (cmd == ".output") {
    if (arg.empty() || arg == "stdout") {
      output_.reset();
      confirm("output to standard output");
    } else {
      set_output(unquoted(arg), false);
      confirm("output to '" + output_path_ + "'");
    }
  } else if (cmd == ".once") {
    if (arg.empty()) throw CommandError(".once FILE");
    set_output(unquoted(arg), true);
  } else if (cmd == ".read") {
    if (arg.empty()) throw CommandError(".read FILE");
    const std::string path = unquoted(arg);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CommandError("cannot read '" + path + "'");
    if (read_depth_ >= kMaxReadDepth) throw CommandError(".read nested more than 16 deep (does '" + path + "' read itself?)");
    ++read_depth_;
    reading_.push_back(path);
    const Next n = run_lines(in, path);
    reading_.pop_back();
    --read_depth_;
    if (n != Next::Continue) return n;
  } else {
    std::vector<std::string> names;
    for (const MetaCommand& m : meta_commands()) names.push_back(m.name);
    const std::string near = ql::closest_word(cmd, names);
    throw CommandError("unknown command '" + cmd + "'" +
                       (near.empty() ? " (try .help)" : " (did you mean '" + near + "'?)"));
  }
  return Next::Continue;
}

}  // namespace fsg::cli
