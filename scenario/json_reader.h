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
  explicit JsonReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw ScenarioError(fmt::format("{}: {}: {}", source_, path.empty() ? "(top level)" : path, what));
  }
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
};

}  // namespace polywall
