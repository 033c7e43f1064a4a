// The navigation field (sim/navigation_field.h): its one solve per run on the shipped scenarios with the
// largest grids, and what it adds to a step: the guided goal term against the straight one, for the swarm
// as it meets the obstacles, next to the whole step it is part of.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "scenario/formation.h"
#include "scenario/scenario.h"
#include "sim/forces.h"
#include "sim/navigation_field.h"
#include "sim/simulation.h"

namespace {

using namespace polywall;

// A shipped scenario with control.guidance = harmonic (the defaults), parsed as a file would be.
Scenario guided(const std::string& file) {
  nlohmann::json j = nlohmann::json::parse(read_scenario_text(POLYWALL_SOURCE_DIR "/scenarios/" + file));
  j["control"]["guidance"] = {{"field", "harmonic"}};
  return parse_scenario(j.dump(), file);
}

const Scenario& scenario_named(int which) {
  static const Scenario big = guided("suite/big-swarm.json"), field12 = guided("suite/field-12.json"),
                        three = guided("paper-three-obstacles.json");
  return which == 0 ? big : which == 1 ? field12 : three;
}

void BM_FieldSolve(benchmark::State& state) {
  const Scenario& sc = scenario_named(static_cast<int>(state.range(0)));
  long long nodes = 0;
  for (auto _ : state) {
    NavigationField f = solve_navigation_field(sc);
    nodes = f.nodes();
    benchmark::DoNotOptimize(f.phi.data());
  }
  state.SetLabel(sc.name);
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_FieldSolve)->ArgName("scenario")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The paper's three obstacles after 600 steps, when the front columns are among the obstacles.
struct Meeting {
  Scenario sc = guided("paper-three-obstacles.json");
  Lattice lattice = make_lattice(sc.swarm, sc.control);
  NavigationField field = solve_navigation_field(sc);
  Eigen::Matrix2Xd p;
  Meeting() {
    Simulation sim(sc, Method::polygon_wall, 600, 600);
    while (sim.step()) {
    }
    p = sim.positions();
  }
};
const Meeting& meeting() {
  static const Meeting m;
  return m;
}

void BM_GoalStraight(benchmark::State& state) {
  const Meeting& m = meeting();
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, m.p.cols());
  for (auto _ : state) {
    add_goal_input(m.p, m.lattice, m.sc.control, u, {0, static_cast<int>(m.p.cols())});
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK(BM_GoalStraight)->Unit(benchmark::kMicrosecond);

void BM_GoalGuided(benchmark::State& state) {
  const Meeting& m = meeting();
  Eigen::Matrix2Xd u = Eigen::Matrix2Xd::Zero(2, m.p.cols());
  for (auto _ : state) {
    add_guided_goal_input(m.p, m.lattice.x_goal, m.sc.control, m.field, u, {0, static_cast<int>(m.p.cols())});
    benchmark::DoNotOptimize(u.data());
  }
}
BENCHMARK(BM_GoalGuided)->Unit(benchmark::kMicrosecond);

// The paper's whole guided run (3000 steps, one thread, the field given), for the cost of a step that the
// goal term's figures above are a part of.
void BM_GuidedRun(benchmark::State& state) {
  const Meeting& m = meeting();
  auto field = std::make_shared<const NavigationField>(m.field);
  long long steps = 0;
  for (auto _ : state) {
    Simulation sim(m.sc, Method::polygon_wall, m.sc.steps, m.sc.steps, 1, nullptr, field);
    while (sim.step()) {
    }
    steps += m.sc.steps;
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GuidedRun)->Iterations(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
