#include "scenario/scenario_json.h"

#include "scenario/names.h"

namespace polywall {

using nlohmann::ordered_json;

namespace {

ordered_json point(const Eigen::Vector2d& p) { return ordered_json::array({p.x(), p.y()}); }

bool all_scalars(const ordered_json& a) {
  for (const auto& e : a)
    if (e.is_structured()) return false;
  return true;
}

void pretty(const ordered_json& j, int indent, std::string& out) {
  const std::string pad(indent + 2, ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    size_t i = 0;
    for (const auto& [key, value] : j.items()) {
      out += pad + ordered_json(key).dump() + ": ";
      pretty(value, indent + 2, out);
      out += ++i < j.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "}";
  } else if (j.is_array() && !j.empty() && !all_scalars(j)) {
    // Arrays of points ([[x, y], ...]) stay one point a line.
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out += pad;
      pretty(j[i], indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "]";
  } else if (j.is_array()) {
    out += "[";
    for (size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
    out += "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

ordered_json obstacle_to_json(const Obstacle& o) {
  ordered_json j;
  j["name"] = o.name;
  j["type"] = o.type == ObstacleType::polygon ? "polygon" : "circle";
  if (o.type == ObstacleType::polygon) {
    j["vertices"] = ordered_json::array();
    for (const auto& v : o.vertices) j["vertices"].push_back(point(v));
    j["center"] = point(o.center);
  } else {
    j["center"] = point(o.center);
    j["radius"] = o.radius;
  }
  j["size"] = o.size;
  return j;
}

namespace {

// Every key of `control`, resolved. With `every_stage`, a stage that is off is written too ("gaussian",
// "straight", "none"), so that the block, as a contender's patch, replaces whatever the base has.
ordered_json control_to_json(const ControlDef& c, bool every_stage) {
  ordered_json j;
  j = {{"alpha", c.alpha},
       {"epsilon", c.epsilon},
       {"sensor_range", c.sensor_range},
       {"weights", c.weights == Weights::exponential ? "exponential" : "binary"},
       {"x_goal", c.x_goal},
       {"k_g", c.k_g},
       {"k_c", c.k_c},
       {"sigma_c", c.sigma_c}};
  if (c.collision.law == CollisionLaw::mps) {
    const CollisionDef& m = c.collision;
    j["collision"] = {
        {"law", "mps"},       {"solver", m.solver == PressureSolver::central ? "central" : "distributed"},
        {"rounds", m.rounds}, {"r_e", m.r_e},
        {"beta", m.beta},     {"relaxation", m.relaxation}};
  }
  if (c.guidance.field == Guidance::harmonic) {
    const GuidanceDef& g = c.guidance;
    j["guidance"] = {
        {"field", "harmonic"},    {"walls", g.walls == FieldWalls::dirichlet ? "dirichlet" : "no_flux"},
        {"spacing", g.spacing},   {"inflation", g.inflation},
        {"upstream", g.upstream}, {"downstream", g.downstream},
        {"side", g.side},         {"stuck_angle", g.stuck_angle},
        {"blend", g.blend}};
  }
  if (c.safety.filter == SafetyFilter::barrier) {
    const SafetyDef& f = c.safety;
    j["safety"] = {{"filter", "barrier"},          {"gamma", f.gamma},
                   {"pair_margin", f.pair_margin}, {"wall_margin", f.wall_margin},
                   {"pair_range", f.pair_range},   {"wall_range", f.wall_range},
                   {"max_step", f.max_step}};
  }
  if (c.liveness.rule != LivenessRule::none) {  // every key, so the file reads back to the same rule
    const LivenessDef& l = c.liveness;
    ordered_json& o = j["liveness"];
    o = {{"rule", liveness_rule_name(l.rule)},
         {"window", l.window},
         {"progress", l.progress},
         {"removed", l.removed},
         {"hold", l.hold},
         {"lag", l.lag}};
    if (l.rule == LivenessRule::tangent) o["flips"] = l.flips;
    if (l.rule == LivenessRule::yield) o["yield"] = l.yield;
    if (l.rule == LivenessRule::noise) o["noise"] = l.noise;
  }
  if (every_stage && c.collision.law == CollisionLaw::gaussian) j["collision"] = "gaussian";
  if (every_stage && c.guidance.field == Guidance::straight) j["guidance"] = "straight";
  if (every_stage && c.safety.filter == SafetyFilter::none) j["safety"] = "none";
  if (every_stage && c.liveness.rule == LivenessRule::none) j["liveness"] = "none";
  return j;
}

}  // namespace

ordered_json scenario_to_json(const Scenario& sc) {
  ordered_json j;
  j["name"] = sc.name;
  j["description"] = sc.description;
  j["steps"] = sc.steps;
  const SwarmDef& s = sc.swarm;
  j["swarm"] = {{"rows", s.rows},       {"cols", s.cols},         {"spacing", s.spacing},
                {"front_x", s.front_x}, {"bottom_y", s.bottom_y}, {"robot_radius", s.robot_radius}};
  j["control"] = control_to_json(sc.control, false);
  j["methods"] = ordered_json::object();
  if (sc.potential) {
    const PotentialDef& p = *sc.potential;
    j["methods"]["potential"] = {{"k_o", p.k_o},
                                 {"sigma_o", p.sigma_o},
                                 {"k_sigma", p.k_sigma},
                                 {"k_theta", p.k_theta},
                                 {"theta_s", p.theta_s}};
  }
  if (sc.polygon_wall)
    j["methods"]["polygon_wall"] = {{"k_w", sc.polygon_wall->k_w}, {"H", sc.polygon_wall->H}};
  if (sc.orca) {
    const OrcaDef& o = *sc.orca;
    j["methods"]["orca"] = {{"time_horizon", o.time_horizon},   {"time_horizon_obst", o.time_horizon_obst},
                            {"neighbor_dist", o.neighbor_dist}, {"max_neighbors", o.max_neighbors},
                            {"max_speed", o.max_speed},         {"radius", o.radius}};
  }
  if (sc.clear_margin_given) j["clear_margin"] = sc.clear_margin;
  j["obstacles"] = ordered_json::array();
  for (const auto& o : sc.obstacles) j["obstacles"].push_back(obstacle_to_json(o));
  j["tracked"] = sc.tracked;
  j["snapshots"] = sc.snapshots;
  if (sc.view) j["view"] = {{"x", {sc.view->x0, sc.view->x1}}, {"y", {sc.view->y0, sc.view->y1}}};
  // Each contender's whole control: a patch that replaces every key reads back to the same contender.
  if (sc.named_contenders) {
    j["contenders"] = ordered_json::array();
    for (const Contender& c : sc.contenders)
      if (c.source == ContenderSource::run)
        j["contenders"].push_back({{"name", c.name}, {"run", c.path}});
      else if (c.source == ContenderSource::trajectory)
        j["contenders"].push_back({{"name", c.name},
                                   {"trajectory", c.path},
                                   {"save_every", c.save_every},
                                   {"check_start", c.check_start}});
      else
        j["contenders"].push_back({{"name", c.name},
                                   {"method", method_name(c.method)},
                                   {"control", control_to_json(c.control, true)}});
  }
  return j;
}

std::string pretty_json(const ordered_json& j) {
  std::string out;
  pretty(j, 0, out);
  return out + "\n";
}

}  // namespace polywall
