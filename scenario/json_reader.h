// The checks every polywall input file shares (scenarios, sweep files): each failure is one ScenarioError
// naming the file, the JSON path and what was expected; an unknown key suggests the nearest valid one.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/text.h"

namespace polywall {

// `Json` is nlohmann::json, or nlohmann::ordered_json where key order means something (a sweep's axes).
template <class Json>
class JsonReader {
 public:
  // `prefix` goes before every path the reader names: a contender's control is read by the same code as
  // the scenario's, its errors named "contenders[2].control.safety.gamma".
  explicit JsonReader(std::string source, std::string prefix = {})
      : source_(std::move(source)), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    const std::string full = prefix_.empty() ? path : path.empty() ? prefix_ : prefix_ + "." + path;
    throw ScenarioError(fmt::format("{}: {}: {}", source_, full.empty() ? "(top level)" : full, what));
  }
  const std::string& source() const { return source_; }
  // Rejects keys outside `allowed`, suggesting the nearest valid one.
  void check_keys(const Json& obj, const std::string& path, const std::vector<std::string>& allowed) const {
    for (const auto& [key, _] : obj.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      fail(join(path, key), unknown_key_message(key, allowed));
    }
  }
  const Json& required(const Json& parent, const std::string& path, const std::string& key) const {
    if (!parent.contains(key)) fail(join(path, key), "missing required key");
    return parent.at(key);
  }
  double number(const Json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number");
    double x = v.template get<double>();
    if (!std::isfinite(x)) fail(path, "expected a finite number");
    return x;
  }
  std::string string(const Json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string");
    return v.template get<std::string>();
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string source_;
  std::string prefix_;
};

}  // namespace polywall
