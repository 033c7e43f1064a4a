// The one reader of a `control` stage's "off, or an object naming its law" shape (scenario/stage_reader.h).
#include "scenario/stage_reader.h"
#include "scenario/text.h"

#include <fmt/format.h>

#include <algorithm>

namespace polywall {

namespace {

bool is_law(const StageShape& s, const std::string& name) {
  return std::find(s.laws.begin(), s.laws.end(), name) != s.laws.end();
}

// "\"none\" or \"barrier\"", "\"none\", \"a\" or \"b\"": every choice, quoted.
std::string choices(const StageShape& s) {
  std::vector<std::string> all = {fmt::format("\"{}\"", s.off)};
  for (const std::string& law : s.laws) all.push_back(fmt::format("\"{}\"", law));
  return joined_words(all, " or ");
}

}  // namespace

std::string read_stage_law(const JsonReader<nlohmann::json>& rd, const nlohmann::json& j,
                           const StageShape& s) {
  const std::string expected =
      fmt::format("expected \"{}\" or an object {{\"{}\": \"{}\", ...}}", s.off, s.selector, s.laws.front());
  if (j.is_string()) {
    const std::string name = j.get<std::string>();
    if (name == s.off) return name;
    if (is_law(s, name)) rd.fail(s.path, "expected " + s.law_as_string);
    rd.fail(s.path, fmt::format("{}, got \"{}\"", expected, name));
  }
  if (!j.is_object()) rd.fail(s.path, expected);
  rd.check_keys(j, s.path, s.keys);
  if (!j.contains(s.selector) && !s.default_law.empty()) return s.default_law;
  const std::string sel = s.path + "." + s.selector;
  const std::string name = rd.string(rd.required(j, s.path, s.selector), sel);
  if (name == s.off) {
    if (j.size() > 1) rd.fail(s.path, s.off_takes_no_keys);
    return name;
  }
  if (!is_law(s, name)) rd.fail(sel, fmt::format("expected {}, got \"{}\"", choices(s), name));
  return name;
}

}  // namespace polywall
