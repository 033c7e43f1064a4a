#include "sweep/study_contenders.h"

#include <fmt/format.h>

#include <algorithm>

#include "scenario/contenders.h"
#include "scenario/names.h"
#include "scenario/text.h"

namespace polywall::sweep {

namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

std::string names_of(const std::vector<StudyContender>& list) {
  std::string out;
  for (const StudyContender& c : list) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", c.name);
  return out;
}

// The contender `name` of the base, or a failure at `path` that lists the base's contenders.
const StudyContender& find_named(const SweepReader& rd, const std::string& path, const std::string& name,
                                 const Study& st, const std::vector<StudyContender>& all) {
  for (const StudyContender& c : all)
    if (c.name == name) return c;
  std::vector<std::string> names;
  for (const StudyContender& c : all) names.push_back(c.name);
  const std::string near = nearest_word(name, names);
  rd.fail(path, fmt::format("\"{}\" is not a contender of {}{}; its contenders are {}", name, st.base_file,
                            near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near), names_of(all)));
}

}  // namespace

std::vector<StudyContender> base_contenders(const SweepReader& rd, const std::string& path,
                                            const std::string& base_file, const json& base) {
  std::vector<StudyContender> out;
  const json* methods = base.contains("methods") && base["methods"].is_object() ? &base["methods"] : nullptr;
  if (!base.contains("contenders")) {
    // A file without `contenders` compares its methods, named after themselves (scenario/contenders.h).
    for (Method m : kAllMethods)
      if (methods && methods->contains(method_name(m))) {
        json alone = base;
        out.push_back({method_name(m), m, std::move(alone)});
      }
    return out;
  }
  const json& list = base["contenders"];
  const auto bad = [&](const std::string& what) {
    rd.fail(path, fmt::format("in {}: {} (polywall validate names what is wrong)", base_file, what));
  };
  if (!list.is_array()) bad("contenders is not a list");
  for (size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string())
      bad(fmt::format("contenders[{}] has no name", i));
    StudyContender c;
    c.name = e["name"].get<std::string>();
    if (e.contains("run") || e.contains("trajectory"))
      bad(fmt::format("contenders[{}] (\"{}\") is a run of your own method, which a sweep cannot vary", i,
                      c.name));
    const json& method = e.contains("method") ? e["method"] : e["name"];
    const std::optional<Method> m =
        method.is_string() ? parse_method(method.get<std::string>()) : std::nullopt;
    if (!m) bad(fmt::format("contenders[{}] (\"{}\") names no method polywall has", i, c.name));
    c.method = *m;
    c.scenario = base;
    c.scenario.erase("contenders");
    if (e.contains("control"))
      c.scenario["control"] = merge_control_patch(base.value("control", json::object()), e["control"]);
    out.push_back(std::move(c));
  }
  return out;
}

void read_study_runs(const SweepReader& rd, const ojson& j, const std::string& p, Study& st) {
  const bool axis = j.contains("axes") && j["axes"].is_object() && j["axes"].contains(kContenderAxis);
  const bool method = j.contains("method"), contender = j.contains("contender");
  if (method && contender)
    rd.fail(p + ".contender", "give \"method\" or \"contender\", not both: a contender names its method");
  if (axis && (method || contender))
    rd.fail(fmt::format("{}.axes[\"{}\"]", p, kContenderAxis),
            fmt::format("a study with a contender axis gives no \"{}\": each contender names its method",
                        method ? "method" : "contender"));
  if (axis) return;  // read_contender_axis takes the contenders, in the axis's order
  if (contender) {
    st.contender = rd.string(j["contender"], p + ".contender");
    if (std::string problem = contender_name_problem(st.contender); !problem.empty())
      rd.fail(p + ".contender", problem);
    const std::vector<StudyContender> all = base_contenders(rd, p + ".contender", st.base_file, st.base);
    st.contenders = {find_named(rd, p + ".contender", st.contender, st, all)};
    st.method = st.contenders.front().method;
    return;
  }
  const std::string m = rd.string(rd.required(j, p, "method"), p + ".method");
  if (auto parsed = parse_method(m))
    st.method = *parsed;
  else
    rd.fail(p + ".method", fmt::format("expected {}, got \"{}\"", method_choices(), m));
}

Axis read_contender_axis(const SweepReader& rd, const std::string& p, const ojson& v, Study& st) {
  if (!v.is_array()) rd.fail(p, "expected a list of the base scenario's contender names");
  if (v.empty()) rd.fail(p, "expected at least one contender name");
  const std::vector<StudyContender> all = base_contenders(rd, p, st.base_file, st.base);
  Axis axis;
  axis.path = kContenderAxis;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string at = fmt::format("{}[{}]", p, i);
    const std::string name = rd.string(v[i], at);
    for (size_t k = 0; k < st.contenders.size(); ++k)
      if (st.contenders[k].name == name) rd.fail(at, fmt::format("\"{}\" is already [{}]", name, k));
    st.contenders.push_back(find_named(rd, at, name, st, all));
    axis.values.emplace_back(name);
  }
  st.method = st.contenders.front().method;
  return axis;
}

std::vector<Method> study_methods(const Study& st) {
  if (st.contenders.empty()) return {st.method};
  std::vector<Method> out;
  for (const StudyContender& c : st.contenders)
    if (std::find(out.begin(), out.end(), c.method) == out.end()) out.push_back(c.method);
  return out;
}

const StudyContender* run_contender(const Study& st, const std::vector<json>& values) {
  if (st.contender_axis < 0) return st.contenders.empty() ? nullptr : &st.contenders.front();
  const json& name = values[static_cast<size_t>(st.contender_axis)];
  for (const StudyContender& c : st.contenders)
    if (name == c.name) return &c;
  return nullptr;  // not a value of the axis: the plan never makes one
}

Method run_method(const Study& st, const std::vector<json>& values) {
  const StudyContender* c = run_contender(st, values);
  return c ? c->method : st.method;
}

std::string run_contender_name(const Study& st, const std::vector<json>& values) {
  const StudyContender* c = run_contender(st, values);
  return c ? c->name : std::string();
}

}  // namespace polywall::sweep
