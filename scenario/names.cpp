#include "scenario/names.h"
#include "scenario/text.h"

#include <fmt/format.h>

namespace polywall {

namespace {

// ASCII only: a letter of another script can be one of several byte sequences that file systems
// normalise differently.
bool allowed_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-';
}

bool only_dots(std::string_view s) {
  return !s.empty() && s.find_first_not_of('.') == std::string_view::npos;
}

// A character as a message may show it: printable ASCII quoted, anything else as its byte value.
std::string shown(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u == '\'') return "a quote \"'\"";
  if (u == ' ') return "a space";
  return u > 0x20 && u < 0x7f ? fmt::format("'{}'", c) : fmt::format("byte 0x{:02x}", u);
}

}  // namespace

std::string path_name_problem(std::string_view name) {
  std::string what;
  if (name.empty()) {
    what = "the name is empty";
  } else if (name.size() > kMaxPathNameLength) {
    what = fmt::format("the name has {} characters", name.size());
  } else if (name == "." || name == "..") {
    what = fmt::format("\"{}\" names a folder, not a run", name);
  } else if (name.front() == '-') {
    what = "the name starts with '-'";
  } else {
    for (size_t i = 0; i < name.size(); ++i)
      if (!allowed_char(name[i])) {
        what = fmt::format("{} (character {}) is not allowed", shown(name[i]), i + 1);
        break;
      }
  }
  return what.empty() ? what : fmt::format("{}; {}", what, kPathNameRule);
}

std::string sanitized_path_name(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (allowed_char(c))
      out += c;
    else if (out.empty() || out.back() != '_')
      out += '_';  // a UTF-8 letter becomes one '_', not several
  }
  if (out.size() > kMaxPathNameLength) out.resize(kMaxPathNameLength);
  if (!out.empty() && out.front() == '-') out.front() = '_';
  if (only_dots(out)) out.assign(out.size(), '_');
  return out.empty() ? "scenario" : out;
}

const char* safety_filter_name(SafetyFilter f) { return f == SafetyFilter::barrier ? "barrier" : "none"; }

std::string method_choices() {
  std::vector<std::string> quoted;
  for (Method m : kAllMethods) quoted.push_back(fmt::format("\"{}\"", method_name(m)));
  return joined_words(quoted, " or ");
}

std::optional<SafetyFilter> parse_safety_filter(std::string_view s) {
  for (SafetyFilter f : {SafetyFilter::none, SafetyFilter::barrier})
    if (s == safety_filter_name(f)) return f;
  return std::nullopt;
}

const char* liveness_rule_name(LivenessRule r) {
  switch (r) {
    case LivenessRule::field:
      return "field";
    case LivenessRule::tangent:
      return "tangent";
    case LivenessRule::yield:
      return "yield";
    case LivenessRule::noise:
      return "noise";
    case LivenessRule::none:
      break;
  }
  return "none";
}

std::optional<LivenessRule> parse_liveness_rule(std::string_view s) {
  for (LivenessRule r : {LivenessRule::none, LivenessRule::field, LivenessRule::tangent, LivenessRule::yield,
                         LivenessRule::noise})
    if (s == liveness_rule_name(r)) return r;
  return std::nullopt;
}

}  // namespace polywall
