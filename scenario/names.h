// Names from files that become folder or file names: the scenario `name`, and sweep and study names.
// A file from someone else must not reach outside the output folder through one (`..`, `/`, an absolute
// path) or pass for a command-line option (a leading '-'), so such a name is checked where it is read.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "scenario/scenario.h"

namespace polywall {

// At most this many characters: any file system takes it, with room for the suffixes polywall adds.
inline constexpr size_t kMaxPathNameLength = 100;

// What the rule allows, in words, for messages.
inline constexpr std::string_view kPathNameRule =
    "a name holds only ASCII letters, digits, '.', '_' and '-', has 1 to 100 characters, "
    "is not \".\" or \"..\" and does not start with '-'";

// "" when `name` is a valid path name, otherwise what is wrong with it followed by kPathNameRule, e.g.
// "'/' (character 3) is not allowed; a name holds only ...". The message never repeats the name itself,
// which may hold terminal control characters.
std::string path_name_problem(std::string_view name);

// `text` (a file's stem) turned into a valid path name instead of rejected: each run of other characters
// becomes one '_', a leading '-' becomes '_', a name of dots only has them replaced by '_', it is cut to
// kMaxPathNameLength, and an empty one becomes "scenario".
std::string sanitized_path_name(std::string_view text);

// Every method's name quoted, for messages: "\"potential\", \"polygon_wall\" or \"orca\"".
std::string method_choices();

// control.safety's filters: "none" or "barrier", the same token in JSON, tables and code.
const char* safety_filter_name(SafetyFilter f);
std::optional<SafetyFilter> parse_safety_filter(std::string_view s);

// control.liveness's rules: "none", "field", "tangent", "yield" or "noise", the same token everywhere.
const char* liveness_rule_name(LivenessRule r);
std::optional<LivenessRule> parse_liveness_rule(std::string_view s);

}  // namespace polywall
