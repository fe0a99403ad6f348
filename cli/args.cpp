#include "cli/args.h"

#include "query/errors.h"

#include <cctype>
#include <cstdint>
#include <iostream>
#include <sstream>

namespace fsg::cli {
namespace {

const OptionSpec* find_option(const CommandSpec& spec, const std::string& name, char short_name) {
  for (const OptionSpec& o : spec.options)
    if ((!name.empty() && o.name == name) || (short_name && o.short_name == short_name)) return &o;
  return nullptr;
}

// "unknown option '--jsn' (did you mean '--json'?)".
UsageError unknown_option(const CommandSpec& spec, const std::string& arg) {
  std::vector<std::string> names{"help"};
  for (const OptionSpec& o : spec.options) names.push_back(o.name);
  std::string word = arg.substr(arg.find_first_not_of('-'));
  word = word.substr(0, word.find('='));
  const std::string near = arg.size() > 2 && arg[1] == '-' ? ql::closest_word(word, names) : "";
  return UsageError("fsg " + spec.name + ": unknown option '" + arg + "'" +
                    (near.empty() ? " (try --help)" : " (did you mean '--" + near + "'?)"));
}

// Words of `text` filled into lines of at most `width` columns, each line after
// the first starting with `indent`.
std::string wrap(const std::string& text, std::size_t first_column, std::size_t indent, std::size_t width) {
  std::istringstream words(text);
  std::string word, out;
  std::size_t column = first_column;
  bool line_start = true;
  while (words >> word) {
    if (!line_start && column + 1 + word.size() > width) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
      line_start = true;
    }
    if (!line_start) out += ' ', ++column;
    out += word;
    column += word.size();
    line_start = false;
  }
  return out;
}

}  // namespace

std::string first_sentence(const std::string& summary) {
  std::string joined;
  for (char c : summary) joined += c == '\n' ? ' ' : c;
  // A sentence ends at ". " (or the end); "e.g. " and "i.e. " do not end one.
  for (std::size_t i = joined.find(". "); i != std::string::npos; i = joined.find(". ", i + 1)) {
    const bool abbreviation = (i >= 3 && joined.compare(i - 3, 3, "e.g") == 0) || (i >= 3 && joined.compare(i - 3, 3, "i.e") == 0);
    if (!abbreviation) return joined.substr(0, i + 1);
  }
  return joined;
}

std::string usage_text(const std::vector<CommandSpec>& commands) {
  std::ostringstream out;
  out << "usage: fsg COMMAND [ARGS]   (fsg help COMMAND or fsg COMMAND --help for details)\n\ncommands:\n";
  for (const CommandSpec& c : commands) {
    const std::size_t column = 12;
    out << "  " << c.name << std::string(c.name.size() + 2 < column ? column - 2 - c.name.size() : 1, ' ')
        << wrap(first_sentence(c.summary), column, column, 88) << "\n";
  }
  out << "\nExit codes: 0 success, 1 failure (input, database, query, output), 2 usage (docs/cli.md).\n";
  return out.str();
}

std::string help_text(const CommandSpec& spec) {
  std::ostringstream out;
  out << "usage: fsg " << spec.name << (spec.synopsis.empty() ? "" : " ") << spec.synopsis << "\n\n"
      << spec.summary << "\n";
  if (!spec.options.empty()) {
    out << "\noptions:\n";
    for (const OptionSpec& o : spec.options) {
      std::string left = "  ";
      left += o.short_name ? std::string("-") + o.short_name + ", " : "    ";
      left += "--" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
      out << left << std::string(left.size() < 30 ? 30 - left.size() : 1, ' ') << o.help
          << (o.required ? " (required)" : "") << "\n";
    }
  }
  out << "  -h, --help                  show this help\n";
  return out.str();
}

std::optional<Args> Args::parse(const CommandSpec& spec, const std::vector<std::string>& argv) {
  Args a;
  a.command_ = spec.name;
  bool only_positionals = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& arg = argv[i];
    if (only_positionals || arg.size() < 2 || arg[0] != '-' ||
        (arg[1] != '-' && !std::isalpha(static_cast<unsigned char>(arg[1])))) {
      a.positionals_.push_back(arg);
      continue;
    }
    if (arg == "--") {
      only_positionals = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      std::cout << help_text(spec);
      return std::nullopt;
    }
    std::string name, value;
    bool has_value = false;
    const OptionSpec* opt = nullptr;
    if (arg[1] == '-') {
      name = arg.substr(2);
      const auto eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_value = true;
      }
      opt = find_option(spec, name, 0);
    } else {
      if (arg.size() != 2) throw unknown_option(spec, arg);
      opt = find_option(spec, "", arg[1]);
    }
    if (!opt) throw unknown_option(spec, arg);
    if (opt->value_name.empty()) {
      if (has_value) throw UsageError("fsg " + spec.name + ": --" + opt->name + " takes no value");
      a.flags_.insert(opt->name);
      continue;
    }
    if (!has_value) {
      if (i + 1 >= argv.size())
        throw UsageError("fsg " + spec.name + ": --" + opt->name + " needs a value (" + opt->value_name + ")");
      value = argv[++i];
    }
    a.values_[opt->name] = value;
  }
  if (a.positionals_.size() < spec.min_positionals || a.positionals_.size() > spec.max_positionals)
    throw UsageError("usage: fsg " + spec.name + " " + spec.synopsis + " (try --help)");
  for (const OptionSpec& o : spec.options)
    if (o.required && !a.has(o.name))
      throw UsageError("fsg " + spec.name + ": --" + o.name + " " + o.value_name + " is required (try --help)");
  return a;
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

long long Args::int_or(const std::string& name, long long fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const long long n = std::stoll(*v, &used);
    if (used != v->size()) throw std::invalid_argument("trailing");
    return n;
  } catch (const std::exception&) {
    throw UsageError("fsg " + command_ + ": --" + name + " expects an integer, got '" + *v + "'");
  }
}

double Args::double_or(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used != v->size()) throw std::invalid_argument("trailing");
    return d;
  } catch (const std::exception&) {
    throw UsageError("fsg " + command_ + ": --" + name + " expects a number, got '" + *v + "'");
  }
}

}  // namespace fsg::cli
