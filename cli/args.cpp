#include "cli/args.h"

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

}  // namespace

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
      out << left << std::string(left.size() < 30 ? 30 - left.size() : 1, ' ') << o.help << "\n";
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
      if (arg.size() != 2) throw UsageError("fsg " + spec.name + ": unknown option '" + arg + "' (try --help)");
      opt = find_option(spec, "", arg[1]);
    }
    if (!opt) throw UsageError("fsg " + spec.name + ": unknown option '" + arg + "' (try --help)");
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
