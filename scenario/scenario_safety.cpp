#include "scenario/scenario_safety.h"

#include <fmt/format.h>

#include "scenario/formation.h"
#include "scenario/geometry.h"
#include "scenario/names.h"
#include "scenario/stage_reader.h"

namespace polywall {

using nlohmann::json;

SafetyDef default_safety(double r, double spacing) {
  SafetyDef d;
  d.pair_margin = 2.2 * r;
  d.wall_margin = 1.2 * r;
  d.pair_range = d.wall_range = spacing;
  d.max_step = (d.pair_range - d.pair_margin) / 2;
  return d;
}

SafetyDef read_safety(const JsonReader<json>& rd, const json& j, double r, double spacing) {
  const std::string p = "control.safety";
  SafetyDef d = default_safety(r, spacing);
  const StageShape shape{
      p,
      "filter",
      safety_filter_name(SafetyFilter::none),
      {safety_filter_name(SafetyFilter::barrier)},
      {"filter", "gamma", "pair_margin", "wall_margin", "pair_range", "wall_range", "max_step"},
      "an object for the barrier filter: {\"filter\": \"barrier\"}",
      "the filter \"none\" takes no other keys (they belong to \"barrier\")",
      ""};
  if (read_stage_law(rd, j, shape) == shape.off) return d;
  d.filter = SafetyFilter::barrier;
  const auto read = [&](const char* key, double& out) {
    if (j.contains(key)) out = rd.number(j[key], p + "." + key);
  };
  const auto at_least = [&](const char* key, double value, double least, const std::string& why) {
    if (!(value >= least))
      rd.fail(p + "." + key, fmt::format("expected at least {:g} ({}), got {:g}", least, why, value));
  };
  read("gamma", d.gamma);
  if (!(d.gamma > 0 && d.gamma <= 1))
    rd.fail(p + ".gamma", fmt::format("expected a number in (0, 1], got {:g}", d.gamma));
  read("pair_margin", d.pair_margin);
  at_least("pair_margin", d.pair_margin, 2 * r, "2 robot_radius, the collision distance");
  read("wall_margin", d.wall_margin);
  at_least("wall_margin", d.wall_margin, r, "robot_radius, the wall collision distance");
  read("pair_range", d.pair_range);
  if (!(d.pair_range > d.pair_margin))
    rd.fail(p + ".pair_range",
            fmt::format("expected more than pair_margin ({:g}), got {:g}", d.pair_margin, d.pair_range));
  read("wall_range", d.wall_range);
  if (!(d.wall_range > d.wall_margin))
    rd.fail(p + ".wall_range",
            fmt::format("expected more than wall_margin ({:g}), got {:g}", d.wall_margin, d.wall_range));
  // A step longer than this could carry a pair or an edge from beyond its range to below its margin, and
  // the guarantee would be lost (docs/model.md, "Why it holds"). The default is the longest such step.
  const double pair_reach = (d.pair_range - d.pair_margin) / 2, wall_reach = d.wall_range - d.wall_margin;
  d.max_step = std::min(pair_reach, wall_reach);
  read("max_step", d.max_step);
  if (!(d.max_step > 0))
    rd.fail(p + ".max_step", fmt::format("expected a positive number, got {:g}", d.max_step));
  const auto at_most = [&](double reach, const char* limit, const char* what) {
    if (d.max_step > reach)
      rd.fail(
          p + ".max_step",
          fmt::format("expected at most {} = {:g}, got {:g}: a longer step could bring {} below its margin",
                      limit, reach, d.max_step, what));
  };
  at_most(pair_reach, "(pair_range - pair_margin) / 2", "a pair from beyond pair_range");
  at_most(wall_reach, "wall_range - wall_margin", "a robot from beyond wall_range");
  return d;
}

void check_safety_start(const JsonReader<json>& rd, const Scenario& sc) {
  const SafetyDef& d = sc.control.safety;
  if (d.filter == SafetyFilter::none) return;
  const SwarmDef& s = sc.swarm;
  // The start is a lattice of spacing d*: its closest pairs are grid neighbours, d* apart.
  if (s.count() > 1 && s.spacing < d.pair_margin) {
    const int a = 1, b = s.rows > 1 ? 2 : 1 + s.rows;
    rd.fail(
        "control.safety.pair_margin",
        fmt::format("robots {} and {} start {:g} apart (swarm.spacing), closer than pair_margin = {:g}: the "
                    "filter keeps pairs at the margin only from a start that holds it",
                    a, b, s.spacing, d.pair_margin));
  }
  // Robot by robot, without the start's array (a scenario may hold 1e8 robots), and a polygon's exact
  // distance only where its bound does not already clear the margin.
  for (size_t k = 0; k < sc.obstacles.size(); ++k) {
    const Obstacle& o = sc.obstacles[k];
    const ObstacleBounds bounds = obstacle_bounds(o);
    for (int c = 1; c <= s.cols; ++c)
      for (int r = 1; r <= s.rows; ++r) {
        const Eigen::Vector2d q(s.front_x - (c - 1) * s.spacing, s.bottom_y + (r - 1) * s.spacing);
        if (distance_lower_bound(bounds, q) >= d.wall_margin) continue;
        const double dist = signed_distance(o, q).s;
        if (dist < d.wall_margin)
          rd.fail(
              "control.safety.wall_margin",
              fmt::format("robot {} starts at ({:g}, {:g}), {:g} from obstacle {} (\"{}\"), closer than "
                          "wall_margin = {:g}: the filter keeps robots at the margin only from a start that "
                          "holds it",
                          robot_id(c, r, s.rows), q.x(), q.y(), dist, k, o.name, d.wall_margin));
      }
  }
}

}  // namespace polywall
