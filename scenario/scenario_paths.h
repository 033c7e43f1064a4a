// Paths into a scenario's JSON, as sweep axes and overrides name them: dotted keys with [i] for list
// elements, e.g. "methods.polygon_wall.k_w", "obstacles[2].vertices[0][1]", "swarm.rows".
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "scenario/scenario.h"

namespace polywall {

// A path that does not parse, or does not lead anywhere in the document. what() names the path, the
// step that failed and what was there instead; it is an input error (exit 2) like every ScenarioError.
class JsonPathError : public ScenarioError {
 public:
  using ScenarioError::ScenarioError;
};

// One step of a path: an object key or a list index.
using JsonPathStep = std::variant<std::string, size_t>;

// Splits "a.b[2][0].c" into {"a", "b", 2, 0, "c"}. Throws JsonPathError for an empty key, an
// unclosed or non-numeric index, or a stray character.
std::vector<JsonPathStep> parse_json_path(std::string_view path);

// The value at `path`, or nullptr when some key is absent or an index is out of range. Throws
// JsonPathError only for a path that does not parse.
const nlohmann::json* find_json_path(const nlohmann::json& doc, std::string_view path);

// What set_json_path may create.
enum class PathMode {
  existing,      // every key and index must already exist
  new_last_key,  // the last step may be a key absent from an existing object (an optional scenario key)
};

// Replaces the value at `path` with `value`. Throws JsonPathError naming the path when a key does not
// exist (suggesting the nearest existing key), an index is out of range, or a step meets a value of
// the wrong kind (a key into a list, an index into a number).
void set_json_path(nlohmann::json& doc, std::string_view path, const nlohmann::json& value,
                   PathMode mode = PathMode::existing);

// Keeps only `keep`'s parameters under "methods", as a sweep's study runs one method; false when the
// document defines none for it. The margin of "past the obstacles" stays the scenario's as given
// (docs/model.md, "Past the obstacles"): dropping methods.polygon_wall writes its H as clear_margin,
// unless the document gives clear_margin itself. A document without a "methods" object is left alone, for
// the parser to name what is wrong.
bool keep_only_method(nlohmann::json& doc, Method keep);

}  // namespace polywall
