#include "sim/metrics_table.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "scenario/text.h"

namespace polywall {
namespace {

constexpr Better hi = Better::higher, lo = Better::lower, no = Better::none;
constexpr MetricRole measure = MetricRole::measure, collision = MetricRole::collision,
                     detail = MetricRole::detail;
constexpr MetricScope walls = MetricScope::obstacles, any = MetricScope::any, mps = MetricScope::pressure,
                      field = MetricScope::field, safety = MetricScope::safety, orca = MetricScope::orca,
                      liveness = MetricScope::liveness;

// key, label (HTML), text, unit, better, role, obstacles, digits, missing, reading, field; in table order.
const MetricDef kMetrics[] = {
    {"robot_robot.min_distance", "closest robot pair, min ‖p<sub>i</sub> − p<sub>j</sub>‖",
     "min robot-robot distance", "length", hi, measure, any, 4, "",
     "the smallest distance between two robot centres over the run; below 2r they overlap",
     &Metrics::min_pair_distance},
    {"robot_robot.min_step", "step", "at step", "step", no, detail, any, 0, "",
     "the step of that closest pair", &Metrics::min_pair_step},
    {"robot_robot.min_pair", "robots", "robots", "", no, detail, any, 0, "", "the ids of that closest pair",
     &Metrics::min_pair_ids},
    {"robot_robot.collision_pair_steps", "robot–robot collision steps (pair-steps closer than 2r)",
     "robot-robot collisions (pair-steps)", "", lo, collision, any, 0, "",
     "pairs closer than 2r, counted once per step they stay so; 0 is collision-free",
     &Metrics::pair_collision_steps},
    {"robot_robot.collision_robots", "robots ever in a robot–robot collision",
     "robots in robot-robot collisions", "", lo, collision, any, 0, "",
     "distinct robots that were ever closer than 2r to another", &Metrics::pair_collision_robots},
    {"robot_obstacle.min_distance", "closest approach to a wall, min s<sub>i</sub>",
     "min robot-wall distance", "length", hi, measure, walls, 4, "",
     "the smallest signed distance from a robot centre to an obstacle; below r it touches, below 0 it is "
     "inside",
     &Metrics::min_wall_distance},
    {"robot_obstacle.min_step", "step", "at step", "step", no, detail, walls, 0, "",
     "the step of that closest approach", &Metrics::min_wall_step},
    {"robot_obstacle.min_robot", "robot", "robot", "", no, detail, walls, 0, "",
     "the id of the robot that came closest", &Metrics::min_wall_id},
    {"robot_obstacle.min_obstacle", "", "obstacle", "", no, detail, walls, 0, "",
     "the name of the obstacle it came closest to", &Metrics::min_wall_obstacle},
    {"robot_obstacle.collision_robot_steps",
     "robot–wall collision steps (robot-steps with s<sub>i</sub> &lt; r)",
     "robot-wall collisions (robot-steps)", "", lo, collision, walls, 0, "",
     "robots closer than r to a wall, counted once per step they stay so; 0 is collision-free",
     &Metrics::wall_collision_steps},
    {"robot_obstacle.collision_robots", "robots ever in a robot–wall collision",
     "robots in robot-wall collisions", "", lo, collision, walls, 0, "",
     "distinct robots that were ever closer than r to a wall", &Metrics::wall_collision_robots},
    {"detour.mean", "mean detour (path length / straight distance)", "mean detour", "", lo, measure, any, 5,
     "", "path length over the straight start-to-end distance, averaged over robots; 1 is a straight line",
     &Metrics::detour_mean},
    {"detour.max", "largest detour", "largest detour", "", lo, measure, any, 5, "",
     "the largest path length over straight distance of any robot", &Metrics::detour_max},
    {"formation_rms.final", "formation RMS error, final", "formation RMS error, final", "length", lo, measure,
     any, 4, "",
     "RMS over formation edges of ||p_i - p_j - d_j|| after the last step; 0 is the exact lattice",
     &Metrics::formation_rms_final},
    {"formation_rms.max", "formation RMS error, largest", "formation RMS error, largest", "length", lo,
     measure, any, 4, "", "the largest formation RMS error of any step", &Metrics::formation_rms_max},
    {"cleared_step", "step when every robot is past the obstacles", "cleared at step", "step", lo, measure,
     walls, 0, "not within the run",
     "the first step with every robot past the obstacles (x >= x_clear: their largest x + clear_margin)",
     &Metrics::cleared_step},
    {"stuck.robots", "robots stuck before the obstacles", "stuck robots", "", lo, collision, walls, 0, "",
     "robots that end behind the obstacles (x < x_clear) and moved less than 1% of their start-to-goal "
     "distance over the last 10% of the steps; 0 is every robot through or on its way",
     &Metrics::stuck_robots},
    {"stuck.first_robot", "first", "first stuck robot", "", no, detail, walls, 0, "",
     "the lowest id of a stuck robot", &Metrics::stuck_first_id},
    {"behind.robots", "robots left behind the obstacles", "robots behind", "", lo, collision, walls, 0, "",
     "robots behind the obstacles (x < x_clear) at the last step, moving or not: a swarm that stalls "
     "rather than collides shows here; 0 is every robot through",
     &Metrics::behind_robots},
    {"behind.first_ids", "first", "first robots behind", "", no, detail, walls, 0, "",
     "the lowest ids of the robots behind, at most five", &Metrics::behind_first_ids},
    {"tunable_parameters", "tunable parameters", "tunable parameters", "", lo, measure, any, 0, "",
     "the method's own parameters a user must choose (potential: k_o, sigma_o, k_sigma, k_theta and each "
     "obstacle's centre and size; polygon_wall: k_w and H)",
     &Metrics::tunable_parameters},
    // docs/model.md, "Extension: MPS pressure instead of the Gaussian repulsion".
    {"pressure.residual_mean", "pressure solve, mean relative residual ‖AP − b‖ / ‖b‖",
     "pressure solve, mean residual", "", lo, measure, mps, 3, "",
     "the PPE's relative residual before clamping, averaged over steps: ~1e-13 for the central solve, the "
     "error left by the Jacobi rounds for the distributed one",
     &Metrics::pressure_residual_mean},
    {"pressure.residual_max", "largest", "largest residual", "", no, detail, mps, 3, "",
     "the largest relative residual of any step", &Metrics::pressure_residual_max},
    {"pressure.free_surface_mean", "free-surface robots (P = 0), mean a step", "free-surface robots, mean",
     "", no, measure, mps, 4, "", "robots with n_i < beta n0, which hold P = 0, averaged over steps",
     &Metrics::free_surface_mean},
    {"pressure.iterations_mean", "pressure solve: CG iterations or Jacobi rounds a step",
     "CG iterations or Jacobi rounds a step", "", no, measure, mps, 4, "",
     "conjugate-gradient iterations refining the central solve's direct (LDLT) answer, 0 when its "
     "residual is already below 1e-13, or the Jacobi rounds of the distributed one, averaged over steps",
     &Metrics::solver_iterations_mean},
    {"pressure.messages_per_robot", "messages a robot sends a step", "messages a robot sends a step", "", lo,
     measure, mps, 4, "central solve",
     "distributed: rounds times the mean number of neighbours within r_e; the central solve gathers every "
     "robot in one place instead",
     &Metrics::messages_per_robot},
    // docs/model.md, "Extension: guidance round obstacles".
    {"field.nodes", "navigation field: grid nodes", "navigation field, grid nodes", "", no, measure, field, 0,
     "", "nodes of the grid the harmonic field is solved on (walls included)", &Metrics::field_nodes},
    {"field.unknowns", "free nodes (unknowns of the solve)", "navigation field, unknowns", "", no, detail,
     field, 0, "", "free nodes: the size of the one sparse Laplace solve", &Metrics::field_unknowns},
    {"field.solve_seconds", "navigation field: solve time", "navigation field, solve time", "s", lo, measure,
     field, 3, "",
     "wall time of building and solving the field, once per scenario (a stored field is not solved again)",
     &Metrics::field_solve_seconds},
    // docs/model.md, "Extension: a safety filter".
    {"safety.changed_steps", "safety filter: robot-steps it changed the input",
     "filter changed (robot-steps)", "", no, measure, safety, 0, "",
     "robot-steps where the filter's input differs from the method's, |u - u_nom| > 0",
     &Metrics::safety_changed_steps},
    {"safety.correction_mean", "safety filter: mean correction |u − u<sub>nom</sub>|",
     "filter mean correction", "length", lo, measure, safety, 4, "no change",
     "the mean of |u - u_nom| over the robot-steps the filter changed", &Metrics::safety_correction_mean},
    {"safety.correction_max", "largest", "largest correction", "length", no, detail, safety, 4, "",
     "the largest |u - u_nom| of any robot-step", &Metrics::safety_correction_max},
    {"safety.zeroed_steps", "safety filter: robot-steps stopped by rounding (u = 0)",
     "filter zeroed (robot-steps)", "", lo, measure, safety, 0, "",
     "robot-steps where rounding left the filter's rows no point and the robot stood still (u = 0)",
     &Metrics::safety_zeroed_steps},
    {"behind.late", "of the robots behind: late (moved ≥ d*/2 in the last 300 steps)", "behind, late", "", no,
     measure, safety, 0, "",
     "robots behind at the last step that moved at least half a spacing over the last 300 steps: on their "
     "way",
     &Metrics::behind_late},
    {"behind.stalled", "of the robots behind: stalled (moved &lt; d*/2 in the last 300 steps)",
     "behind, stalled", "", lo, measure, safety, 0, "",
     "robots behind at the last step that moved less than half a spacing over the last 300 steps: held",
     &Metrics::behind_stalled},
    // docs/model.md, "Extension: liveness".
    {"liveness.deadlock_steps", "liveness: robot-steps in deadlock", "robot-steps in deadlock", "", lo,
     measure, liveness, 0, "", "robot-steps a robot spent in an escape, found deadlocked by the stage",
     &Metrics::liveness_deadlock_steps},
    {"liveness.deadlocked_robots", "liveness: robots ever deadlocked", "robots ever deadlocked", "", lo,
     measure, liveness, 0, "", "distinct robots the stage ever found deadlocked",
     &Metrics::liveness_deadlocked_robots},
    {"liveness.escaped_robots", "of those, past the obstacles at the end", "deadlocked robots that got out",
     "", hi, measure, liveness, 0, "",
     "robots ever found deadlocked that are past the obstacles at the last step",
     &Metrics::liveness_escaped_robots},
    // docs/model.md, "Extension: ORCA", "Solving".
    {"orca.fallback_steps", "ORCA: robot-steps its program was infeasible (LP3 ran)",
     "ORCA fallback (robot-steps)", "", lo, measure, orca, 0, "",
     "robot-steps where no velocity met every line and LP3 gave up some of the robot lines",
     &Metrics::orca_fallback_steps},
    {"orca.obstacle_infeasible_steps", "of them, the walls' lines alone", "walls alone infeasible", "", lo,
     detail, orca, 0, "", "robot-steps where even the obstacle lines had no common velocity",
     &Metrics::orca_obstacle_infeasible},
    {"orca.max_penetration", "ORCA: largest violation the fallback accepted", "ORCA largest violation",
     "length", lo, measure, orca, 4, "",
     "how far, per step, the chosen velocity lay outside the robot half-plane it broke most",
     &Metrics::orca_max_penetration},
};

}  // namespace

std::span<const MetricDef> metric_defs() { return kMetrics; }

bool metric_applies(const MetricDef& def, const Scenario& sc) {
  switch (def.scope) {
    case MetricScope::obstacles:
      return !sc.obstacles.empty();
    case MetricScope::pressure:
      return sc.control.collision.law == CollisionLaw::mps;
    case MetricScope::field:
      return sc.control.guidance.field == Guidance::harmonic && !sc.obstacles.empty();
    case MetricScope::safety:
      return sc.control.safety.filter != SafetyFilter::none;
    case MetricScope::liveness:
      return sc.control.liveness.rule != LivenessRule::none;
    case MetricScope::orca:
      return sc.orca.has_value();
    case MetricScope::any:
      break;
  }
  return true;
}

MetricValue metric_value(const MetricDef& def, const Metrics& m) {
  if (def.scope == MetricScope::obstacles && !m.has_obstacles) return {};
  if (def.scope == MetricScope::pressure && !m.has_pressure) return {};
  if (def.scope == MetricScope::field && !m.has_field) return {};
  if (def.scope == MetricScope::safety && !m.has_safety) return {};
  if (def.scope == MetricScope::liveness && !m.has_liveness) return {};
  if (def.scope == MetricScope::orca && !m.has_orca) return {};
  struct Read {
    const Metrics& m;
    MetricValue operator()(double Metrics::*f) const {
      return std::isfinite(m.*f) ? MetricValue(m.*f) : MetricValue();
    }
    MetricValue operator()(int Metrics::*f) const {
      // No method of polywall's has none: 0 is a method of the user's own, whose parameters it can't count.
      if (f == &Metrics::tunable_parameters && m.*f <= 0) return {};
      return static_cast<long long>(m.*f);
    }
    MetricValue operator()(long long Metrics::*f) const { return m.*f; }
    MetricValue operator()(std::string Metrics::*f) const { return m.*f; }
    MetricValue operator()(int (Metrics::*f)[2]) const { return std::array<int, 2>{(m.*f)[0], (m.*f)[1]}; }
    MetricValue operator()(std::optional<int> Metrics::*f) const {
      return (m.*f) ? MetricValue(static_cast<long long>(*(m.*f))) : MetricValue();
    }
    MetricValue operator()(std::vector<int> Metrics::*f) const { return m.*f; }
  };
  return std::visit(Read{m}, def.field);
}

void set_metric(const MetricDef& def, Metrics& m, const MetricValue& v) {
  struct Write {
    Metrics& m;
    const MetricValue& v;
    long long whole() const { return std::holds_alternative<long long>(v) ? std::get<long long>(v) : 0; }
    void operator()(double Metrics::*f) const { m.*f = metric_number(v).value_or(std::nan("")); }
    void operator()(int Metrics::*f) const { m.*f = static_cast<int>(whole()); }
    void operator()(long long Metrics::*f) const { m.*f = whole(); }
    void operator()(std::string Metrics::*f) const {
      m.*f = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : std::string();
    }
    void operator()(int (Metrics::*f)[2]) const {
      const auto* ids = std::get_if<std::array<int, 2>>(&v);
      (m.*f)[0] = ids ? (*ids)[0] : 0;
      (m.*f)[1] = ids ? (*ids)[1] : 0;
    }
    void operator()(std::optional<int> Metrics::*f) const {
      m.*f =
          std::holds_alternative<long long>(v) ? std::optional<int>(static_cast<int>(whole())) : std::nullopt;
    }
    // Two ids read back from JSON look like a pair.
    void operator()(std::vector<int> Metrics::*f) const {
      if (const auto* ids = std::get_if<std::vector<int>>(&v))
        m.*f = *ids;
      else if (const auto* pair = std::get_if<std::array<int, 2>>(&v))
        m.*f = {(*pair)[0], (*pair)[1]};
      else
        m.*f = {};
    }
  };
  std::visit(Write{m, v}, def.field);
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
    std::string operator()(const std::vector<int>& ids) const {
      return fmt::format("{}", fmt::join(ids, ", "));
    }
  };
  return std::visit(Text{def}, v);
}

}  // namespace polywall
