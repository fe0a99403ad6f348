// A small command-line parser for fsg's subcommands: positionals, `--name
// value` / `--name=value` options, boolean flags, and `--help`.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsg::cli {

// Exit codes (documented in docs/cli.md).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // bad input, database or query
constexpr int kExitUsage = 2;    // bad command line

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;  // without dashes
  std::string value_name;  // empty: a flag
  std::string help;
  char short_name{0};
  bool required{false};  // Args::parse refuses a command line without it
};

struct CommandSpec {
  std::string name;
  // "DB FILE... [--format F]": optional options in brackets; an unbracketed
  // option is a required one (a test checks this against OptionSpec::required,
  // or the option's help saying when it is required).
  std::string synopsis;
  std::string summary;  // the first sentence is the command's line in `fsg --help`
  std::vector<OptionSpec> options;
  std::size_t min_positionals{0};
  std::size_t max_positionals{0};  // SIZE_MAX: unbounded
};

class Args {
 public:
  // Throws UsageError on unknown options, missing values or wrong arity.
  // Returns std::nullopt when --help was asked (help already printed).
  static std::optional<Args> parse(const CommandSpec& spec, const std::vector<std::string>& argv);

  const std::string& command() const { return command_; }
  const std::vector<std::string>& positionals() const { return positionals_; }
  const std::string& positional(std::size_t i) const { return positionals_.at(i); }
  bool has(const std::string& name) const { return flags_.count(name) || values_.count(name); }
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  long long int_or(const std::string& name, long long fallback) const;
  double double_or(const std::string& name, double fallback) const;

 private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::string command_;
};

// `fsg CMD --help` / `fsg help CMD`.
std::string help_text(const CommandSpec& spec);
// `fsg --help`: every command with the first sentence of its summary, wrapped.
std::string usage_text(const std::vector<CommandSpec>& commands);
// The first sentence of a summary, its line breaks joined.
std::string first_sentence(const std::string& summary);

}  // namespace fsg::cli
