// The command-line layer's shared pieces: error kinds mapped to exit codes, and a small argument parser.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace polywall::cli {

// Exit codes of every polywall command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;  // the work itself failed (a renderer, ffmpeg, the disk)
inline constexpr int kExitInput = 2;    // bad usage or bad input: the user can fix it

// Bad usage or bad input; main prints "polywall: <what>" and exits 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses "--name value", "--name=value", "--flag" and positionals, against a declared set of options.
// Unknown options are an InputError that names the nearest known one.
class Args {
 public:
  // `valued` are options that take a value, `flags` are options that do not.
  Args(int argc, char** argv, std::vector<std::string> valued, std::vector<std::string> flags);

  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  // Integer option within [lo, hi]; InputError otherwise.
  std::optional<long long> integer(const std::string& name, long long lo, long long hi) const;
  std::optional<double> number(const std::string& name, double lo, double hi) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
  std::vector<std::string> positionals_;
};

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace polywall::cli
