#include "scenario/scenario_liveness.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenario/names.h"

namespace polywall {

using nlohmann::json;

namespace {

// The keys every rule takes (the detection's), and each rule's own.
const std::vector<std::string> kSharedKeys = {"rule", "window", "progress", "removed", "hold"};

std::vector<std::string> own_keys(LivenessRule r) {
  switch (r) {
    case LivenessRule::tangent:
      return {"flips"};
    case LivenessRule::yield:
      return {"yield"};
    case LivenessRule::noise:
      return {"noise"};
    case LivenessRule::field:
    case LivenessRule::none:
      break;
  }
  return {};
}

}  // namespace

LivenessDef read_liveness(const JsonReader<json>& rd, const json& j) {
  const std::string p = "control.liveness";
  LivenessDef d;
  const char* expected = "expected \"none\" or an object {\"rule\": \"tangent\", ...}";
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "none") return d;
    if (parse_liveness_rule(s))
      rd.fail(p, fmt::format("expected an object for the rule: {{\"rule\": \"{}\"}}", s));
    rd.fail(p, fmt::format("{}, got \"{}\"", expected, s));
  }
  if (!j.is_object()) rd.fail(p, expected);
  d.rule = kRecommendedLiveness;
  if (j.contains("rule")) {
    const std::string name = rd.string(j["rule"], p + ".rule");
    const std::optional<LivenessRule> r = parse_liveness_rule(name);
    if (!r)
      rd.fail(
          p + ".rule",
          fmt::format("expected \"none\", \"field\", \"tangent\", \"yield\" or \"noise\", got \"{}\"", name));
    d.rule = *r;
  }
  if (d.rule == LivenessRule::none) {
    if (j.size() > 1) rd.fail(p, "the rule \"none\" takes no other keys");
    return d;
  }
  std::vector<std::string> allowed = kSharedKeys, own = own_keys(d.rule);
  allowed.insert(allowed.end(), own.begin(), own.end());
  for (const auto& [key, _] : j.items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      for (LivenessRule other : {LivenessRule::tangent, LivenessRule::yield, LivenessRule::noise}) {
        const auto theirs = own_keys(other);
        if (std::find(theirs.begin(), theirs.end(), key) != theirs.end())
          rd.fail(p + "." + key, fmt::format("belongs to the rule \"{}\", not \"{}\"",
                                             liveness_rule_name(other), liveness_rule_name(d.rule)));
      }
    }
  rd.check_keys(j, p, allowed);
  const auto whole = [&](const char* key, int& out, int lo, int hi) {
    if (!j.contains(key)) return;
    const json& v = j[key];
    const double x = rd.number(v, p + "." + key);
    if (std::floor(x) != x || x < lo || x > hi)
      rd.fail(p + "." + key, fmt::format("expected an integer in {}..{}, got {}", lo, hi, v.dump()));
    out = static_cast<int>(x);
  };
  const auto share = [&](const char* key, double& out, bool zero_ok) {  // a share: (0, 1], or [0, 1]
    if (!j.contains(key)) return;
    out = rd.number(j[key], p + "." + key);
    if (!(out <= 1 && (zero_ok ? out >= 0 : out > 0)))
      rd.fail(p + "." + key, fmt::format("expected a number in {}0, 1], got {:g}", zero_ok ? "[" : "(", out));
  };
  whole("window", d.window, 1, 1'000'000);
  share("progress", d.progress, false);
  share("removed", d.removed, true);
  whole("hold", d.hold, 1, 1'000'000);
  whole("flips", d.flips, 0, 1'000);
  share("yield", d.yield, true);
  share("noise", d.noise, false);
  return d;
}

void check_liveness_needs(const JsonReader<json>& rd, const ControlDef& c) {
  if (c.liveness.rule == LivenessRule::none) return;
  if (c.safety.filter == SafetyFilter::none)
    rd.fail(
        "control.liveness",
        "needs the safety filter (control.safety {\"filter\": \"barrier\"}): it detects a deadlock from the "
        "filter's active rows");
  if (c.liveness.rule == LivenessRule::field && c.guidance.field != Guidance::harmonic)
    rd.fail("control.liveness.rule",
            "\"field\" needs the navigation field (control.guidance {\"field\": \"harmonic\"})");
}

}  // namespace polywall
