#include "sim/runaway.h"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <vector>

#include "sim/forces.h"
#include "sim/mps.h"
#include "sim/navigation_field.h"

namespace polywall {

namespace {

// NaN outranks infinity, which outranks any finite size.
bool larger(double a, double b) {
  auto rank = [](double x) { return std::isnan(x) ? 2 : std::isinf(x) ? 1 : 0; };
  if (rank(a) != rank(b)) return rank(a) > rank(b);
  return a > b;
}

}  // namespace

Runaway find_runaway(const Scenario& sc, Method method, const Lattice& lattice, const Eigen::Matrix2Xd& p,
                     int step, const MpsState* mps, const Eigen::Matrix2Xd* filter_term,
                     const NavigationField* field) {
  const int n = static_cast<int>(p.cols());
  const double collision = 2 * sc.swarm.robot_radius;
  using Term = std::function<void(Eigen::Matrix2Xd&)>;
  std::vector<std::pair<const char*, Term>> terms = {
      {"formation input (eq. 24)",
       [&](auto& u) { add_formation_input(p, lattice, sc.swarm.spacing, sc.control, u); }},
  };
  if (field)
    terms.emplace_back("goal input along the navigation field (the guidance extension)", [&](auto& u) {
      add_guided_goal_input(p, lattice.x_goal, sc.control, *field, u, RobotRange{0, n});
    });
  else
    terms.emplace_back("goal input (section 3.2)",
                       [&](auto& u) { add_goal_input(p, lattice, sc.control, u); });
  // ORCA adds neither u_c nor u_o, and its velocity is capped at max_speed: only the preferred velocity
  // (formation and goal) or the filter can run away under it.
  const bool orca = method == Method::orca;
  if (!mps && !orca)
    terms.emplace_back("robot-robot repulsion (section 4.2)", [&](auto& u) {
      PairStats stats;
      PairList list;
      std::vector<char> collided(n, 0);
      add_repulsion_input(p, sc.control, collision, u, stats, collided, list);
    });
  if (!orca)
    terms.emplace_back(
        method == Method::polygon_wall ? "polygon wall input (eq. 26)" : "potential input (eq. 25)",
        [&](auto& u) {
          if (method == Method::polygon_wall) {
            ObstacleDistances od;
            compute_obstacle_distances(p, sc.obstacles, od);
            add_polygon_wall_input(od, *sc.polygon_wall, u);
          } else {
            add_potential_input(p, sc.obstacles, *sc.potential, sc.control.alpha, sc.swarm.robot_radius, u);
          }
        });
  // The correction the step applied (relax: u -= gamma g), last: it is computed from p* = p + the terms
  // above, so when one of them is not finite, that one is the cause.
  if (mps)
    terms.emplace_back("pressure input (the MPS extension)",
                       [&](auto& u) { u = -mps->def.relaxation * mps->g; });
  Runaway worst;
  worst.step = step;
  worst.size = -1;
  Eigen::Matrix2Xd u(2, n);
  for (size_t t = 0; t < terms.size(); ++t) {
    const auto& [name, add] = terms[t];
    if (mps && t + 1 == terms.size() && !std::isfinite(worst.size)) break;
    u.setZero();
    add(u);
    for (int i = 0; i < n; ++i) {
      const double size = u.col(i).norm();
      if (larger(size, worst.size)) worst = {step, i + 1, name, size, p.col(i)};
    }
  }
  // The nominal terms stayed in bounds, so the filter made the input run away.
  if (filter_term && !larger(worst.size, kRunawayDistance) && std::isfinite(worst.size)) {
    worst.size = -1;
    for (int i = 0; i < n; ++i)
      if (const double size = filter_term->col(i).norm(); larger(size, worst.size))
        worst = {step, i + 1, "safety filter's correction (the safety extension)", size, p.col(i)};
  }
  return worst;
}

std::string describe_runaway(const Scenario& sc, Method method, const Runaway& r) {
  const std::string size = std::isfinite(r.size) ? fmt::format("{:.3g}", r.size)
                           : std::isnan(r.size)  ? "nan"
                                                 : "inf";
  return fmt::format(
      "{}: the {} run diverged at step {}: robot {} at ({:.6g}, {:.6g}) got a {} of size {}, "
      "past the largest step polywall accepts ({:g}); are the gains too large for a stable step?",
      sc.name, method_name(method), r.step, r.robot, r.position.x(), r.position.y(), r.input, size,
      kRunawayDistance);
}

}  // namespace polywall
