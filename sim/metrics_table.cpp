#include "sim/metrics_table.h"

#include <fmt/format.h>

#include <cmath>

#include "sim/text.h"

namespace polywall {
namespace {

using M = const Metrics&;

MetricValue real(double x) { return std::isfinite(x) ? MetricValue(x) : MetricValue(); }
MetricValue count(long long x) { return x; }

constexpr Better hi = Better::higher, lo = Better::lower, no = Better::none;
constexpr MetricRole measure = MetricRole::measure, collision = MetricRole::collision,
                     detail = MetricRole::detail;
constexpr bool walls = true, any = false;

// key, label (HTML), text, unit, better, role, obstacles, digits, missing, reading, value; in table order.
const MetricDef kMetrics[] = {
    {"robot_robot.min_distance", "closest robot pair, min ‖p<sub>i</sub> − p<sub>j</sub>‖",
     "min robot-robot distance", "length", hi, measure, any, 4, "",
     "the smallest distance between two robot centres over the run; below 2r they overlap",
     [](M m) { return real(m.min_pair_distance); }},
    {"robot_robot.min_step", "step", "at step", "step", no, detail, any, 0, "",
     "the step of that closest pair", [](M m) { return count(m.min_pair_step); }},
    {"robot_robot.min_pair", "robots", "robots", "", no, detail, any, 0, "", "the ids of that closest pair",
     [](M m) {
       return MetricValue(std::array<int, 2>{m.min_pair_ids[0], m.min_pair_ids[1]});
     }},
    {"robot_robot.collision_pair_steps", "robot–robot collision steps (pair-steps closer than 2r)",
     "robot-robot collisions (pair-steps)", "", lo, collision, any, 0, "",
     "pairs closer than 2r, counted once per step they stay so; 0 is collision-free",
     [](M m) { return count(m.pair_collision_steps); }},
    {"robot_robot.collision_robots", "robots ever in a robot–robot collision",
     "robots in robot-robot collisions", "", lo, collision, any, 0, "",
     "distinct robots that were ever closer than 2r to another",
     [](M m) { return count(m.pair_collision_robots); }},
    {"robot_obstacle.min_distance", "closest approach to a wall, min s<sub>i</sub>",
     "min robot-wall distance", "length", hi, measure, walls, 4, "",
     "the smallest signed distance from a robot centre to an obstacle; below r it touches, below 0 it is "
     "inside",
     [](M m) { return real(m.min_wall_distance); }},
    {"robot_obstacle.min_step", "step", "at step", "step", no, detail, walls, 0, "",
     "the step of that closest approach", [](M m) { return count(m.min_wall_step); }},
    {"robot_obstacle.min_robot", "robot", "robot", "", no, detail, walls, 0, "",
     "the id of the robot that came closest", [](M m) { return count(m.min_wall_id); }},
    {"robot_obstacle.min_obstacle", "", "obstacle", "", no, detail, walls, 0, "",
     "the name of the obstacle it came closest to", [](M m) { return MetricValue(m.min_wall_obstacle); }},
    {"robot_obstacle.collision_robot_steps",
     "robot–wall collision steps (robot-steps with s<sub>i</sub> &lt; r)",
     "robot-wall collisions (robot-steps)", "", lo, collision, walls, 0, "",
     "robots closer than r to a wall, counted once per step they stay so; 0 is collision-free",
     [](M m) { return count(m.wall_collision_steps); }},
    {"robot_obstacle.collision_robots", "robots ever in a robot–wall collision",
     "robots in robot-wall collisions", "", lo, collision, walls, 0, "",
     "distinct robots that were ever closer than r to a wall",
     [](M m) { return count(m.wall_collision_robots); }},
    {"detour.mean", "mean detour (path length / straight distance)", "mean detour", "", lo, measure, any, 5,
     "", "path length over the straight start-to-end distance, averaged over robots; 1 is a straight line",
     [](M m) { return real(m.detour_mean); }},
    {"detour.max", "largest detour", "largest detour", "", lo, measure, any, 5, "",
     "the largest path length over straight distance of any robot", [](M m) { return real(m.detour_max); }},
    {"formation_rms.final", "formation RMS error, final", "formation RMS error, final", "length", lo, measure,
     any, 4, "",
     "RMS over formation edges of ||p_i - p_j - d_j|| after the last step; 0 is the exact lattice",
     [](M m) { return real(m.formation_rms_final); }},
    {"formation_rms.max", "formation RMS error, largest", "formation RMS error, largest", "length", lo,
     measure, any, 4, "", "the largest formation RMS error of any step",
     [](M m) { return real(m.formation_rms_max); }},
    {"cleared_step", "step when every robot is past the obstacles", "cleared at step", "step", lo, measure,
     walls, 0, "not within the run", "the first step with every robot past max x + H of the obstacles",
     [](M m) { return m.cleared_step ? count(*m.cleared_step) : MetricValue(); }},
    {"tunable_parameters", "tunable parameters", "tunable parameters", "", lo, measure, any, 0, "",
     "the method's own parameters a user must choose (potential: k_o, sigma_o, k_sigma, k_theta and each "
     "obstacle's centre and size; polygon_wall: k_w and H)",
     [](M m) { return count(m.tunable_parameters); }},
};

}  // namespace

std::span<const MetricDef> metric_defs() { return kMetrics; }

MetricValue metric_value(const MetricDef& def, const Metrics& m) {
  if (def.obstacles && !m.has_obstacles) return {};
  return def.value(m);
}

const MetricDef* find_metric(std::string_view key) {
  for (const MetricDef& d : kMetrics)
    if (d.key == key) return &d;
  return nullptr;
}

std::optional<double> metric_number(const MetricValue& v) {
  if (const double* x = std::get_if<double>(&v)) return *x;
  if (const long long* n = std::get_if<long long>(&v)) return static_cast<double>(*n);
  return std::nullopt;
}

std::string format_metric(const MetricDef& def, const MetricValue& v) {
  struct Text {
    const MetricDef& def;
    std::string operator()(std::monostate) const { return std::string(def.missing); }
    std::string operator()(double x) const { return format_number(x, def.digits > 0 ? def.digits : 4); }
    std::string operator()(long long n) const { return fmt::format("{}", n); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::array<int, 2>& ids) const {
      return fmt::format("{}-{}", ids[0], ids[1]);
    }
  };
  return std::visit(Text{def}, v);
}

}  // namespace polywall
