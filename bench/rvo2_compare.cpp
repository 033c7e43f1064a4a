// polywall's ORCA beside RVO2 itself (`make bench-rvo2 RVO2_DIR=...`): the same scenario, parameters and
// preferred velocities (docs/model.md, "Extension: ORCA"), one thread each; prints the time a step and the
// metrics of both. RVO2 (Apache-2.0, not a Debian package) is built from the folder the user gives and is
// never part of polywall. RVO2 has no circles: each circle is a 64-gon round it (its edges touch the circle).
// RVO2 computes in float: the sanity check is the same collision and behind counts, the closest pair within
// 0.01 and the mean detour within 1%.
//
// usage: polywall_rvo2_compare --circle (RVO2's Circle example beside polywall's ORCA, see print_circle), or
// polywall_rvo2_compare [--rounds R] SCENARIO... (each with methods.orca at its defaults). Each side
// runs R times (default 3), alternating, and the fastest round's CPU time is printed: on a shared machine the
// fastest is the one least slowed by others.
#include <RVOSimulator.h>
#include <Vector2.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/formation.h"
#include "scenario/geometry.h"
#include "scenario/scenario.h"
#include "sim/forces.h"
#include "sim/metrics.h"
#include "sim/orca.h"
#include "sim/simulation.h"

namespace {

using namespace polywall;
// CPU time of this thread: both sides run on it alone, and on a shared machine its CPU time is far less
// disturbed by other processes than the wall clock (which counts the time others hold the core).
struct Clock {
  using duration = std::chrono::duration<double>;
  static duration now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return duration(static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec));
  }
};

constexpr int kCircleSides = 64;

struct Side {
  double ms_per_step = 0;
  Metrics m;
};

Side run_polywall(const Scenario& sc) {
  Simulation sim(sc, Method::orca, sc.steps, sc.steps, 1);
  const auto t0 = Clock::now();
  while (sim.step()) {
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  RunResult out = sim.finish();
  return {1e3 * s / sc.steps, out.metrics};
}

// The obstacle's outline counter-clockwise, as RVO2 requires; a circle as a 64-gon whose edges touch it.
std::vector<RVO::Vector2> outline(const Obstacle& o) {
  std::vector<RVO::Vector2> v;
  if (o.type == ObstacleType::circle) {
    const double R = o.radius / std::cos(M_PI / kCircleSides);
    for (int k = 0; k < kCircleSides; ++k) {
      const double a = 2 * M_PI * k / kCircleSides;
      v.emplace_back(static_cast<float>(o.center.x() + R * std::cos(a)),
                     static_cast<float>(o.center.y() + R * std::sin(a)));
    }
    return v;
  }
  std::vector<Eigen::Vector2d> w = o.vertices;
  if (polygon_signed_area(w) < 0) std::reverse(w.begin(), w.end());
  for (const auto& x : w) v.emplace_back(static_cast<float>(x.x()), static_cast<float>(x.y()));
  return v;
}

Side run_rvo2(const Scenario& sc) {
  const OrcaDef& d = *sc.orca;
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  const Eigen::Matrix2Xd start = start_positions(sc.swarm);
  const int n = static_cast<int>(start.cols());
  RVO::RVOSimulator rvo;
  rvo.setTimeStep(1.0F);
  rvo.setAgentDefaults(static_cast<float>(d.neighbor_dist), static_cast<std::size_t>(d.max_neighbors),
                       static_cast<float>(d.time_horizon), static_cast<float>(d.time_horizon_obst),
                       static_cast<float>(d.radius), static_cast<float>(d.max_speed));
  for (int i = 0; i < n; ++i)
    rvo.addAgent(RVO::Vector2(static_cast<float>(start(0, i)), static_cast<float>(start(1, i))));
  for (const Obstacle& o : sc.obstacles) rvo.addObstacle(outline(o));
  rvo.processObstacles();
  MetricsRecorder recorder(sc, lattice, sc.steps, start, nullptr);
  Eigen::Matrix2Xd p = start, u(2, n), before(2, n);
  OrcaNeighbourList list;
  NeighbourGrid grid;
  ObstacleDistances od;
  const double collision = 2 * sc.swarm.robot_radius;
  double stepping = 0;
  for (int k = 0; k <= sc.steps; ++k) {
    // The metrics of step k, measured as polywall measures its own runs.
    update_orca_list(p, *sc.orca, collision, list, grid);
    PairStats pairs;
    pairs.min_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) measure_orca_pairs(i, p, list, collision, pairs, recorder.pair_collided());
    compute_obstacle_distances(p, sc.obstacles, od, sc.swarm.robot_radius);
    recorder.record(k, p, pairs, od, nullptr);
    if (k == sc.steps) break;
    u.setZero();
    add_formation_input(p, lattice, sc.swarm.spacing, sc.control, u);
    add_goal_input(p, lattice, sc.control, u);
    for (int i = 0; i < n; ++i)
      rvo.setAgentPrefVelocity(i, RVO::Vector2(static_cast<float>(u(0, i)), static_cast<float>(u(1, i))));
    const auto t0 = Clock::now();
    rvo.doStep();
    stepping += std::chrono::duration<double>(Clock::now() - t0).count();
    before = p;
    for (int i = 0; i < n; ++i) {
      const RVO::Vector2& q = rvo.getAgentPosition(i);
      p(0, i) = q.x();
      p(1, i) = q.y();
    }
    recorder.add_displacement(p - before, nullptr);
  }
  RunResult out;
  recorder.finish(p, Method::orca, out);
  return {1e3 * stepping / sc.steps, out.metrics};
}

void print(const std::string& name, const Side& pw, const Side& rvo) {
  const auto row = [](const char* what, const std::string& a, const std::string& b) {
    std::printf("  %-34s %16s %16s\n", what, a.c_str(), b.c_str());
  };
  std::printf("%s\n", name.c_str());
  row("", "polywall orca", "RVO2 2.0.3");
  row("CPU time a step (ms)", fmt::format("{:.4f}", pw.ms_per_step), fmt::format("{:.4f}", rvo.ms_per_step));
  row("robot-robot collision pair-steps", fmt::format("{}", pw.m.pair_collision_steps),
      fmt::format("{}", rvo.m.pair_collision_steps));
  row("closest pair", fmt::format("{:.4f}", pw.m.min_pair_distance),
      fmt::format("{:.4f}", rvo.m.min_pair_distance));
  row("wall collision robot-steps", fmt::format("{}", pw.m.wall_collision_steps),
      fmt::format("{}", rvo.m.wall_collision_steps));
  row("closest wall", fmt::format("{:.4f}", pw.m.min_wall_distance),
      fmt::format("{:.4f}", rvo.m.min_wall_distance));
  row("behind", fmt::format("{}", pw.m.behind_robots), fmt::format("{}", rvo.m.behind_robots));
  row("mean detour", fmt::format("{:.4f}", pw.m.detour_mean), fmt::format("{:.4f}", rvo.m.detour_mean));
  row("ORCA fallback robot-steps", fmt::format("{}", pw.m.orca_fallback_steps), "-");
  const bool same = pw.m.pair_collision_steps == rvo.m.pair_collision_steps &&
                    pw.m.behind_robots == rvo.m.behind_robots &&
                    std::abs(pw.m.min_pair_distance - rvo.m.min_pair_distance) <= 0.01 &&
                    std::abs(pw.m.detour_mean / rvo.m.detour_mean - 1) <= 0.01;
  std::printf("  speed-up %.2fx; float against double: %s\n\n", rvo.ms_per_step / pw.ms_per_step,
              same ? "the same collisions and behind, closest pair within 0.01, detour within 1%"
                   : "DIFFERENT beyond the tolerances");
}

// RVO2's own example Circle (its examples/Circle.cc) in polywall's units, one step its 0.25 s: 250 agents on
// a circle of radius 200 heading for their antipodes at 1 a second (0.25 a step), radius 1.5, neighbour
// distance 15, 10 neighbours, horizons of 10 s (40 steps), top speed 2 a second (0.5 a step); until every
// agent is within its radius of its goal (RVO2's own end). polywall's side is its ORCA core driven with the
// same preferred velocities (tests/sim/orca_test.cpp runs the same). Prints the steps, the closest pair
// over every step against the combined radius 3, and the CPU time a step.
constexpr int kCircleAgents = 250, kCircleStepLimit = 10000;

struct CircleSide {
  int steps = 0;
  double closest = std::numeric_limits<double>::infinity(), ms_per_step = 0;
};

double closest_pair(const Eigen::Matrix2Xd& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.cols(); ++i)
    for (int j = i + 1; j < p.cols(); ++j) best = std::min(best, (p.col(i) - p.col(j)).norm());
  return best;
}

// RVO2's preferred velocity: the unit vector to the goal a second, the goal vector itself within 1.
Eigen::Vector2d circle_preferred(const Eigen::Vector2d& p, const Eigen::Vector2d& goal) {
  const Eigen::Vector2d to = goal - p;
  return 0.25 * (to.squaredNorm() > 1 ? Eigen::Vector2d(to / to.norm()) : to);
}

CircleSide circle_polywall() {
  OrcaDef def;
  def.neighbor_dist = 15;
  def.max_neighbors = 10;
  def.time_horizon = 40;
  def.time_horizon_obst = 40;
  def.radius = 1.5;
  def.max_speed = 0.5;
  Eigen::Matrix2Xd p(2, kCircleAgents), v = Eigen::Matrix2Xd::Zero(2, kCircleAgents), next(2, kCircleAgents);
  for (int i = 0; i < kCircleAgents; ++i)
    p.col(i) << 200 * std::cos(i * 2 * M_PI * 0.004), 200 * std::sin(i * 2 * M_PI * 0.004);
  const Eigen::Matrix2Xd goal = -p;
  const OrcaObstacles none = prepare_orca_obstacles({});
  OrcaNeighbourList list;
  NeighbourGrid grid;
  OrcaScratch scratch;
  OrcaCounts counts;
  CircleSide out;
  double cpu = 0;
  const auto arrived = [&] {
    for (int i = 0; i < kCircleAgents; ++i)
      if ((p.col(i) - goal.col(i)).squaredNorm() > def.radius * def.radius) return false;
    return true;
  };
  for (; out.steps < kCircleStepLimit && !arrived(); ++out.steps) {
    const auto t0 = Clock::now();
    update_orca_list(p, def, 0.0, list, grid);
    for (int i = 0; i < kCircleAgents; ++i)
      next.col(i) =
          orca_velocity(i, p, v, circle_preferred(p.col(i), goal.col(i)), none, def, list, scratch, counts);
    v = next;
    p += v;
    cpu += std::chrono::duration<double>(Clock::now() - t0).count();
    out.closest = std::min(out.closest, closest_pair(p));
  }
  out.ms_per_step = 1e3 * cpu / std::max(out.steps, 1);
  return out;
}

CircleSide circle_rvo2() {
  RVO::RVOSimulator rvo;
  rvo.setTimeStep(0.25F);
  rvo.setAgentDefaults(15.0F, 10U, 10.0F, 10.0F, 1.5F, 2.0F);
  std::vector<RVO::Vector2> goals;
  for (int i = 0; i < kCircleAgents; ++i) {
    const float a = static_cast<float>(i) * 2 * static_cast<float>(M_PI) * 0.004F;
    rvo.addAgent(200.0F * RVO::Vector2(std::cos(a), std::sin(a)));
    goals.push_back(-rvo.getAgentPosition(i));
  }
  CircleSide out;
  double cpu = 0;
  Eigen::Matrix2Xd p(2, kCircleAgents);
  const auto arrived = [&] {
    for (int i = 0; i < kCircleAgents; ++i)
      if (RVO::absSq(rvo.getAgentPosition(i) - goals[i]) > 1.5F * 1.5F) return false;
    return true;
  };
  for (; out.steps < kCircleStepLimit && !arrived(); ++out.steps) {
    for (int i = 0; i < kCircleAgents; ++i) {
      RVO::Vector2 g = goals[i] - rvo.getAgentPosition(i);
      if (RVO::absSq(g) > 1.0F) g = RVO::normalize(g);
      rvo.setAgentPrefVelocity(i, g);
    }
    const auto t0 = Clock::now();
    rvo.doStep();
    cpu += std::chrono::duration<double>(Clock::now() - t0).count();
    for (int i = 0; i < kCircleAgents; ++i)
      p.col(i) << rvo.getAgentPosition(i).x(), rvo.getAgentPosition(i).y();
    out.closest = std::min(out.closest, closest_pair(p));
  }
  out.ms_per_step = 1e3 * cpu / std::max(out.steps, 1);
  return out;
}

void print_circle() {
  const CircleSide pw = circle_polywall(), rvo = circle_rvo2();
  std::printf("RVO2's Circle (250 agents to their antipodes, one step = 0.25 s)\n");
  std::printf("  %-34s %16s %16s\n", "", "polywall orca", "RVO2 2.0.3");
  std::printf("  %-34s %16d %16d\n", "steps until every agent arrived", pw.steps, rvo.steps);
  std::printf("  %-34s %16.4f %16.4f\n", "closest pair (combined radius 3)", pw.closest, rvo.closest);
  std::printf("  %-34s %16.4f %16.4f\n\n", "CPU time a step (ms)", pw.ms_per_step, rvo.ms_per_step);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--circle") {
    print_circle();
    return 0;
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s [--rounds R] SCENARIO... | --circle\n", argv[0]);
    return 2;
  }
  int rounds = 3, first = 1;
  if (argc > 3 && std::string(argv[1]) == "--rounds") rounds = std::max(1, std::atoi(argv[2])), first = 3;
  try {
    for (int a = first; a < argc; ++a) {
      nlohmann::json j = nlohmann::json::parse(read_scenario_text(argv[a]));
      if (!j["methods"].contains("orca")) j["methods"]["orca"] = nlohmann::json::object();
      const Scenario sc = parse_scenario(j.dump(), argv[a]);
      Side pw = run_polywall(sc), rvo = run_rvo2(sc);
      for (int r = 1; r < rounds; ++r) {
        pw.ms_per_step = std::min(pw.ms_per_step, run_polywall(sc).ms_per_step);
        rvo.ms_per_step = std::min(rvo.ms_per_step, run_rvo2(sc).ms_per_step);
      }
      print(sc.name, pw, rvo);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
