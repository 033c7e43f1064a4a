// The command-line layer's argument parser. Errors are sim/error.h's; main maps them to exit codes.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/error.h"

namespace polywall::cli {

// True when the arguments ask for help (--help or -h anywhere): the one test of it, for main and Args.
bool wants_help(int argc, char** argv);

// Parses "--name value", "--name=value", "--flag" and positionals, against a declared set of options.
// Unknown options are an InputError that names the nearest known one. Every command takes --help and -h.
class Args {
 public:
  // With --help or -h: prints `help` to stdout and returns nothing, and the command exits 0. Otherwise
  // parses the arguments; `valued` are options that take a value, `flags` are options that do not.
  static std::optional<Args> parse(int argc, char** argv, std::vector<std::string> valued,
                                   std::vector<std::string> flags, std::string_view help);

  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  // Integer option within [lo, hi]; InputError otherwise.
  std::optional<long long> integer(const std::string& name, long long lo, long long hi) const;
  std::optional<double> number(const std::string& name, double lo, double hi) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  Args(int argc, char** argv, const std::vector<std::string>& valued, const std::vector<std::string>& flags);

  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
  std::vector<std::string> positionals_;
};

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace polywall::cli
