// The shape every `control` stage shares at the boundary (docs/scenarios.md): a string naming the stage's
// off choice, or an object whose selector key names its law, then that law's fields. One reader for it,
// so that the collision law, the safety filter, the guidance and every later stage say the same things in
// the same words.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/json_reader.h"

namespace polywall {

struct StageShape {
  std::string path;               // the stage's JSON path, e.g. "control.safety"
  std::string selector;           // the key naming the law, e.g. "filter"
  std::string off;                // the choice that turns the stage off, e.g. "none"
  std::vector<std::string> laws;  // the choices that take an object, e.g. {"barrier"}
  std::vector<std::string> keys;  // every key the object may hold, the selector among them
  std::string law_as_string;      // what a law given as a bare string needs, e.g. "an object for the
                                  // barrier filter: {\"filter\": \"barrier\"}"
  std::string off_takes_no_keys;  // e.g. "the filter \"none\" takes no other keys (they belong to ...)"
  std::string default_law;        // the law of an object without the selector; "" when it is required
};

// The chosen law: `shape.off` or one of `shape.laws`, once the value's shape and keys are checked; the
// caller reads the law's fields. Throws ScenarioError naming the path for anything else.
std::string read_stage_law(const JsonReader<nlohmann::json>& rd, const nlohmann::json& j,
                           const StageShape& shape);

}  // namespace polywall
