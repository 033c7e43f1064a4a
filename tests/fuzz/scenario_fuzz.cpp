// Fuzz target: scenario parsing and validation, then a few steps of every method the scenario defines.
// Any input must give either a ScenarioError or a Scenario that keeps the promises downstream code trusts;
// a few steps then reach the numeric core with whatever the validation let through.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "scenario/scenario.h"
#include "sim/run.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

using polywall::Scenario;

// Small enough that one input stays well under a millisecond of stepping.
constexpr int kMaxFuzzRobots = 64;
constexpr int kFuzzSteps = 3;

void check_promises(const Scenario& sc) {
  FUZZ_CHECK(!sc.name.empty() && sc.hash.size() == 16);
  FUZZ_CHECK(sc.steps >= 0 && sc.swarm.rows >= 1 && sc.swarm.cols >= 1);
  FUZZ_CHECK(sc.swarm.spacing > 0 && sc.swarm.robot_radius > 0 && sc.control.sigma_c > 0);
  FUZZ_CHECK(std::isfinite(sc.swarm.front_x) && std::isfinite(sc.swarm.bottom_y));
  FUZZ_CHECK(sc.potential || sc.polygon_wall);
  for (const auto& o : sc.obstacles) {
    FUZZ_CHECK(o.size > 0 && std::isfinite(o.size) && o.center.allFinite());
    if (o.type == polywall::ObstacleType::polygon) FUZZ_CHECK(o.vertices.size() >= 3);
  }
  for (int id : sc.tracked) FUZZ_CHECK(id >= 1 && id <= sc.swarm.count());
  for (size_t i = 0; i < sc.snapshots.size(); ++i) {
    FUZZ_CHECK(sc.snapshots[i] >= 0 && sc.snapshots[i] <= sc.steps);
    if (i) FUZZ_CHECK(sc.snapshots[i - 1] < sc.snapshots[i]);
  }
}

void step_a_little(const Scenario& sc) {
  if (sc.swarm.count() > kMaxFuzzRobots) return;
  polywall::RunOptions opt;
  opt.steps = std::min(sc.steps, kFuzzSteps);
  for (polywall::Method m : sc.methods()) {
    try {
      polywall::RunResult run = polywall::simulate(sc, m, opt);
      FUZZ_CHECK(run.frames() == *opt.steps + 1 && run.robots() == sc.swarm.count());
    } catch (const polywall::SimulationError&) {
      // A divergence is an answer, not a failure.
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario sc;
  try {
    sc = polywall::parse_scenario(text, "fuzz.json");
  } catch (const polywall::ScenarioError&) {
    return 0;  // rejected with a message: what bad input should get
  }
  check_promises(sc);
  // The hash recognises earlier outputs: the same text must always give the same one.
  FUZZ_CHECK(polywall::parse_scenario(text, "fuzz.json").hash == sc.hash);
  step_a_little(sc);
  return 0;
}
