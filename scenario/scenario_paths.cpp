#include "scenario/scenario_paths.h"

#include <fmt/format.h>

#include "scenario/text.h"

namespace polywall {

namespace {

using nlohmann::json;

[[noreturn]] void fail(std::string_view path, const std::string& what) {
  throw JsonPathError(fmt::format("{}: {}", path, what));
}

std::string prefix_name(const std::vector<JsonPathStep>& steps, size_t n) {
  std::string out;
  for (size_t i = 0; i < n; ++i) {
    if (const auto* key = std::get_if<std::string>(&steps[i]))
      out += (out.empty() ? "" : ".") + *key;
    else
      out += fmt::format("[{}]", std::get<size_t>(steps[i]));
  }
  return out.empty() ? "(top level)" : out;
}

const char* kind_of(const json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "a list";
  if (v.is_string()) return "a string";
  if (v.is_number()) return "a number";
  if (v.is_boolean()) return "a boolean";
  return "null";
}

// Walks `steps` from `doc`; returns nullptr at the first absent key or index, or throws with
// `explain` set, naming the step that failed and why.
template <typename Json>
Json* walk(Json& doc, std::string_view path, const std::vector<JsonPathStep>& steps, size_t count,
           bool explain) {
  Json* at = &doc;
  for (size_t i = 0; i < count; ++i) {
    if (const auto* key = std::get_if<std::string>(&steps[i])) {
      if (!at->is_object()) {
        if (!explain) return nullptr;
        fail(path, fmt::format("{} is {}, not an object with key \"{}\"", prefix_name(steps, i), kind_of(*at),
                               *key));
      }
      auto it = at->find(*key);
      if (it == at->end()) {
        if (!explain) return nullptr;
        std::vector<std::string> keys;
        for (const auto& [k, _] : at->items()) keys.push_back(k);
        const std::string near = nearest_word(*key, keys);
        fail(path, fmt::format("no key \"{}\" in {}{}", *key, prefix_name(steps, i),
                               near.empty() ? fmt::format(" (its keys: {})", fmt::join(keys, ", "))
                                            : fmt::format("; did you mean \"{}\"?", near)));
      }
      at = &*it;
    } else {
      const size_t index = std::get<size_t>(steps[i]);
      if (!at->is_array()) {
        if (!explain) return nullptr;
        fail(path, fmt::format("{} is {}, not a list", prefix_name(steps, i), kind_of(*at)));
      }
      if (index >= at->size()) {
        if (!explain) return nullptr;
        fail(path, fmt::format("index {} is out of range: {} has {} element{}", index, prefix_name(steps, i),
                               at->size(), at->size() == 1 ? "" : "s"));
      }
      at = &(*at)[index];
    }
  }
  return at;
}

}  // namespace

std::vector<JsonPathStep> parse_json_path(std::string_view path) {
  std::vector<JsonPathStep> steps;
  size_t i = 0;
  if (path.empty()) fail("(empty path)", "expected a path such as methods.polygon_wall.k_w");
  while (i < path.size()) {
    if (path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string_view::npos) fail(path, fmt::format("unclosed '[' at character {}", i + 1));
      const std::string_view digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string_view::npos)
        fail(path, fmt::format("expected a list index [0], [1], ... at character {}", i + 1));
      steps.emplace_back(static_cast<size_t>(std::stoul(std::string(digits))));
      i = close + 1;
      if (i < path.size() && path[i] != '.' && path[i] != '[')
        fail(path, fmt::format("expected '.' or '[' after ']' at character {}", i + 1));
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) fail(path, "the path ends with '.'");
      }
      continue;
    }
    const size_t end = path.find_first_of(".[]", i);
    const std::string_view key =
        path.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i);
    if (key.empty()) fail(path, fmt::format("empty key at character {}", i + 1));
    steps.emplace_back(std::string(key));
    i = end == std::string_view::npos ? path.size() : end;
    if (i < path.size() && path[i] == ']') fail(path, fmt::format("unmatched ']' at character {}", i + 1));
    if (i < path.size() && path[i] == '.') {
      ++i;
      if (i == path.size()) fail(path, "the path ends with '.'");
    }
  }
  return steps;
}

const json* find_json_path(const json& doc, std::string_view path) {
  const std::vector<JsonPathStep> steps = parse_json_path(path);
  return walk(doc, path, steps, steps.size(), false);
}

void set_json_path(json& doc, std::string_view path, const json& value, PathMode mode) {
  const std::vector<JsonPathStep> steps = parse_json_path(path);
  const auto* last_key = std::get_if<std::string>(&steps.back());
  if (mode == PathMode::new_last_key && last_key) {
    json* parent = walk(doc, path, steps, steps.size() - 1, true);
    if (parent->is_object()) {
      (*parent)[*last_key] = value;
      return;
    }
  }
  *walk(doc, path, steps, steps.size(), true) = value;
}

bool keep_only_method(json& doc, Method keep) {
  json* methods = doc.is_object() && doc.contains("methods") ? &doc["methods"] : nullptr;
  if (!methods || !methods->is_object()) return true;
  const char* name = method_name(keep);
  if (!methods->contains(name)) return false;
  if (methods->size() == 1) return true;
  if (const auto wall = methods->find(method_name(Method::polygon_wall));
      keep != Method::polygon_wall && !doc.contains("clear_margin") && wall != methods->end() &&
      wall->is_object() && wall->contains("H") && (*wall)["H"].is_number())
    doc["clear_margin"] = (*wall)["H"];
  *methods = json{{name, (*methods)[name]}};
  return true;
}

}  // namespace polywall
