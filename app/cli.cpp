#include "app/cli.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "scenario/text.h"

namespace polywall::cli {

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  return nearest_word(word, candidates);
}

bool wants_help(int argc, char** argv) {
  for (int i = 0; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return false;
}

std::optional<Args> Args::parse(int argc, char** argv, std::vector<std::string> valued,
                                std::vector<std::string> flags, std::string_view help) {
  if (wants_help(argc, argv)) {
    fmt::print("{}", help);
    return std::nullopt;
  }
  return Args(argc, argv, valued, flags);
}

Args::Args(int argc, char** argv, const std::vector<std::string>& valued,
           const std::vector<std::string>& flags) {
  std::vector<std::string> known;
  for (const auto& v : valued) known.push_back("--" + v);
  for (const auto& f : flags) known.push_back("--" + f);
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      positionals_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), val;
    bool has_val = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      val = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_val = true;
    }
    if (std::find(valued.begin(), valued.end(), name) != valued.end()) {
      if (!has_val) {
        if (i + 1 >= argc) throw InputError(fmt::format("option --{} needs a value", name));
        val = argv[++i];
      }
      values_[name] = val;
    } else if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
      if (has_val) throw InputError(fmt::format("option --{} takes no value", name));
      flags_[name] = true;
    } else {
      std::string near = nearest("--" + name, known);
      throw InputError(fmt::format("unknown option --{}{}", name,
                                   near.empty() ? "" : fmt::format(" (did you mean {}?)", near)));
    }
  }
}

bool Args::flag(const std::string& name) const { return flags_.count(name) > 0; }

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

std::optional<long long> Args::integer(const std::string& name, long long lo, long long hi) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  long long x = std::strtoll(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || errno == ERANGE || x < lo || x > hi)
    throw InputError(fmt::format("--{} {}: expected an integer in {}..{}", name, *v, lo, hi));
  return x;
}

std::optional<double> Args::number(const std::string& name, double lo, double hi) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(x) || x < lo || x > hi)
    throw InputError(fmt::format("--{} {}: expected a number in [{}, {}]", name, *v, lo, hi));
  return x;
}

}  // namespace polywall::cli
