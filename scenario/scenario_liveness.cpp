#include "scenario/scenario_liveness.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenario/names.h"
#include "scenario/stage_reader.h"

namespace polywall {

using nlohmann::json;

namespace {

// The keys every rule takes (the detection's), and each rule's own.
const std::vector<std::string> kSharedKeys = {"rule", "window", "progress", "removed", "hold", "lag"};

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
  std::vector<std::string> keys = kSharedKeys;
  std::vector<std::string> laws;
  for (LivenessRule r :
       {LivenessRule::tangent, LivenessRule::field, LivenessRule::yield, LivenessRule::noise}) {
    laws.push_back(liveness_rule_name(r));
    for (const std::string& k : own_keys(r)) keys.push_back(k);
  }
  const StageShape shape{p,
                         "rule",
                         liveness_rule_name(LivenessRule::none),
                         laws,
                         keys,
                         "an object for the rule: {\"rule\": \"tangent\"}",
                         "the rule \"none\" takes no other keys (they belong to the rules)",
                         liveness_rule_name(kRecommendedLiveness)};
  d.rule = *parse_liveness_rule(read_stage_law(rd, j, shape));
  if (d.rule == LivenessRule::none) return d;
  // A key of another rule would be read by none: refused, naming whose it is.
  for (LivenessRule other : {LivenessRule::tangent, LivenessRule::yield, LivenessRule::noise}) {
    if (other == d.rule) continue;
    for (const std::string& key : own_keys(other))
      if (j.contains(key))
        rd.fail(p + "." + key, fmt::format("belongs to the rule \"{}\", not \"{}\"",
                                           liveness_rule_name(other), liveness_rule_name(d.rule)));
  }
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
  whole("lag", d.lag, 1, 1'000);
  whole("flips", d.flips, 0, 1'000);
  share("yield", d.yield, true);
  share("noise", d.noise, false);
  return d;
}

void check_liveness_needs(const JsonReader<json>& rd, const ControlDef& c) {
  if (c.liveness.rule == LivenessRule::none) return;
  if (c.liveness.rule == LivenessRule::field && c.guidance.field != Guidance::harmonic)
    rd.fail("control.liveness.rule",
            "\"field\" needs the navigation field (control.guidance {\"field\": \"harmonic\"})");
}

}  // namespace polywall
