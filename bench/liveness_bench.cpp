// What the liveness stage (sim/liveness.h) costs a filtered step, 1600 robots, one thread: the suite's
// u-trap with the filter, where hundreds of robots stall against the cup (the stage has work) and the
// paper's diamond (it has almost none). The target is at most 5% of a filtered step.
// - BM_LivenessStep: 40 states of the filtered run from step 1500 in turn (as BM_SafetyStep, for the same
//   reasons), each timed in four parts: the step's terms, the filter as it runs without the stage, the
//   filter keeping each robot's active rows for the stage, and the stage. Counters: `filtered` (terms plus
//   the plain filter, seconds a step), `stage` (the stage plus what keeping the rows adds to the filter),
//   `own` (the stage alone) and `share` = stage / filtered. Parts are timed in this thread's CPU time.
#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>
#include <memory>
#include <vector>

#include "bench/paper_nominal.h"
#include "scenario/formation.h"
#include "scenario/geometry.h"
#include "scenario/scenario.h"
#include "scenario/scenario_safety.h"
#include "sim/forces.h"
#include "sim/liveness.h"
#include "sim/metrics.h"
#include "sim/safety.h"
#include "sim/simulation.h"

namespace {

using namespace polywall;

struct LiveState {
  Eigen::Matrix2Xd p;
  PairList list;
  ObstacleDistances od;
};

constexpr int kStates = 40;

// This thread's CPU time: on a machine shared with other jobs, wall time counts their turns too, which
// swamps a part of a few microseconds.
struct ThreadClock {
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<ThreadClock>;
  static time_point now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return time_point(duration(static_cast<long long>(t.tv_sec) * 1'000'000'000 + t.tv_nsec));
  }
};

void BM_LivenessStep(benchmark::State& state) {
  Scenario sc = load_scenario(state.range(0) == 0 ? POLYWALL_SOURCE_DIR "/scenarios/paper-diamond.json"
                                                  : POLYWALL_SOURCE_DIR "/scenarios/suite/u-trap.json");
  sc.control.safety = default_safety(sc.swarm.robot_radius, sc.swarm.spacing);
  sc.control.safety.filter = SafetyFilter::barrier;
  const Method method = state.range(1) == 0 ? Method::potential : Method::polygon_wall;
  std::vector<std::unique_ptr<LiveState>> states;
  {
    Simulation sim(sc, method, sc.steps, sc.steps, 1);  // the filtered run, without the stage
    while (sim.steps_done() < 1500 && sim.step()) {
    }
    for (int k = 0; k < kStates; ++k) {
      states.push_back(std::make_unique<LiveState>());
      states.back()->p = sim.positions();
      sim.step();
    }
  }
  sc.control.liveness.rule = LivenessRule::tangent;
  const int n = static_cast<int>(states[0]->p.cols());
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  const SafetyDef& def = sc.control.safety;
  PairStats stats;
  std::vector<char> collided(n, 0);
  SafetyState plain, kept;
  init_safety_state(n, plain);
  init_safety_state(n, kept, true);
  LivenessState live;
  init_liveness_state(states[0]->p, live);
  Eigen::Matrix2Xd u(2, n), u_plain(2, n);
  using Clock = ThreadClock;
  Clock::duration terms_time{}, plain_time{}, kept_time{}, stage_time{};
  int next = 0, step = 1500;
  for (auto _ : state) {
    LiveState& at = *states[next];
    next = (next + 1) % kStates;
    const Eigen::Matrix2Xd& p = at.p;
    const LivenessContext ctx{&sc.control, &lattice.x_goal, nullptr, clear_line_x(sc), &at.od};
    const auto t0 = Clock::now();
    paper_nominal_input(p, sc, lattice, method, at.list, def.wall_range, stats, collided, at.od, u);
    benchmark::DoNotOptimize(u.data());
    u_plain = u;
    const auto pairs = [&](int i, RowBuffer& rows, int from, int before) {
      return pair_list_rows(at.list, i, def, rows, from, before);
    };
    const auto t1 = Clock::now();
    apply_safety_filter(p, sc.obstacles, at.od, def, pairs, u_plain, plain, RobotRange{0, n});
    benchmark::DoNotOptimize(u_plain.data());
    const auto t2 = Clock::now();
    apply_liveness(ctx, p, step++, kept, u, live, RobotRange{0, n});
    benchmark::DoNotOptimize(u.data());
    const auto t3 = Clock::now();
    apply_safety_filter(p, sc.obstacles, at.od, def, pairs, u, kept, RobotRange{0, n});
    benchmark::DoNotOptimize(u.data());
    const auto t4 = Clock::now();
    terms_time += t1 - t0;
    plain_time += t2 - t1;
    stage_time += t3 - t2;
    kept_time += t4 - t3;
  }
  const double steps = static_cast<double>(state.iterations());
  const auto per_step = [&](Clock::duration d) { return std::chrono::duration<double>(d).count() / steps; };
  const double filtered = per_step(terms_time) + per_step(plain_time);
  const double stage = per_step(stage_time) + (per_step(kept_time) - per_step(plain_time));
  state.counters["filtered"] = filtered;
  state.counters["stage"] = stage;
  state.counters["share"] = stage / filtered;
  state.counters["own"] = per_step(stage_time);
  state.counters["deadlocked"] = static_cast<double>(std::count(live.ever.begin(), live.ever.end(), 1));
  state.SetLabel(std::string(state.range(0) == 0 ? "paper-diamond " : "u-trap ") + method_name(method));
}
BENCHMARK(BM_LivenessStep)
    ->ArgNames({"scenario", "method"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->MinTime(2.0)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
