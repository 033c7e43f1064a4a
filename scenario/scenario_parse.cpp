// The scenario boundary: JSON text in, a trusted Scenario out, or one ScenarioError that names the file,
// the JSON path and what was expected.
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenario/contenders.h"
#include "scenario/field_box.h"
#include "scenario/geometry.h"
#include "scenario/json_reader.h"
#include "scenario/json_text.h"
#include "scenario/names.h"
#include "scenario/obstacle_transform.h"
#include "scenario/scenario.h"
#include "scenario/scenario_liveness.h"
#include "scenario/scenario_safety.h"
#include "scenario/stage_reader.h"
#include "scenario/text.h"

namespace polywall {

namespace {

using nlohmann::json;

// Robots beyond this make even one state (positions, inputs, grid) outgrow a 32-bit index.
constexpr long long kMaxRobots = 100'000'000;
// A navigation field beyond this many grid nodes (about 1 GB of solver memory) is refused.
constexpr double kMaxFieldNodes = 20'000'000;

// The shared checks (sim/json_reader.h), and those only a scenario needs.
class Reader : public JsonReader<json> {
 public:
  using JsonReader::JsonReader;
  using JsonReader::number;

  const json& object(const json& parent, const std::string& path, const std::string& key) const {
    const json& v = required(parent, path, key);
    if (!v.is_object()) fail(join(path, key), "expected an object");
    return v;
  }

  double number(const json& parent, const std::string& path, const std::string& key) const {
    return number(required(parent, path, key), join(path, key));
  }
  double positive(const json& parent, const std::string& path, const std::string& key) const {
    double x = number(parent, path, key);
    if (!(x > 0)) fail(join(path, key), fmt::format("expected a positive number, got {}", x));
    return x;
  }
  // Gains: a negative one would turn a push into a pull.
  double non_negative(const json& parent, const std::string& path, const std::string& key) const {
    double x = number(parent, path, key);
    if (x < 0) fail(join(path, key), fmt::format("expected a number >= 0, got {}", x));
    return x;
  }
  long long integer(const json& v, const std::string& path, long long lo, long long hi) const {
    bool whole = v.is_number_integer() || (v.is_number_float() && std::isfinite(v.get<double>()) &&
                                           std::floor(v.get<double>()) == v.get<double>());
    if (!whole) fail(path, "expected an integer");
    double x = v.get<double>();
    if (x < static_cast<double>(lo) || x > static_cast<double>(hi))
      fail(path, fmt::format("expected an integer in {}..{}, got {}", lo, hi, x));
    return static_cast<long long>(x);
  }
  Eigen::Vector2d point(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2) fail(path, "expected a point [x, y]");
    return {number(v[0], path + "[0]"), number(v[1], path + "[1]")};
  }
  const json& array(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "expected an array");
    return v;
  }
};

void read_swarm(const Reader& rd, const json& j, SwarmDef& s) {
  const std::string p = "swarm";
  rd.check_keys(j, p, {"rows", "cols", "spacing", "front_x", "bottom_y", "robot_radius"});
  s.rows = static_cast<int>(rd.integer(rd.required(j, p, "rows"), "swarm.rows", 1, kMaxRobots));
  s.cols = static_cast<int>(rd.integer(rd.required(j, p, "cols"), "swarm.cols", 1, kMaxRobots));
  if (static_cast<long long>(s.rows) * s.cols > kMaxRobots)
    rd.fail(p, fmt::format("rows x cols = {} robots; at most {} fit in one simulation",
                           static_cast<long long>(s.rows) * s.cols, kMaxRobots));
  s.spacing = rd.positive(j, p, "spacing");
  s.front_x = rd.number(j, p, "front_x");
  s.bottom_y = rd.number(j, p, "bottom_y");
  s.robot_radius = rd.positive(j, p, "robot_radius");
}

// ---- control.collision (docs/model.md, "Extension: MPS pressure instead of the Gaussian repulsion") ----

// "gaussian" (the paper's u_c), or {"law": "mps", ...} with docs/model.md's keys and defaults.
CollisionDef read_collision(const Reader& rd, const json& j, double spacing) {
  const std::string p = "control.collision";
  CollisionDef c;
  c.r_e = 2.1 * spacing;
  const StageShape shape{p,
                         "law",
                         "gaussian",
                         {"mps"},
                         {"law", "solver", "rounds", "r_e", "beta", "relaxation"},
                         "an object for mps: {\"law\": \"mps\", \"solver\": \"central\"}",
                         "the gaussian law takes no other keys (they belong to mps)",
                         ""};
  if (read_stage_law(rd, j, shape) == shape.off) return c;
  c.law = CollisionLaw::mps;
  if (j.contains("solver")) {
    const std::string s = rd.string(j["solver"], p + ".solver");
    if (s == "distributed")
      c.solver = PressureSolver::distributed;
    else if (s != "central")
      rd.fail(p + ".solver", fmt::format("expected \"central\" or \"distributed\", got \"{}\"", s));
  }
  if (j.contains("rounds")) c.rounds = static_cast<int>(rd.integer(j["rounds"], p + ".rounds", 1, 1'000'000));
  if (j.contains("r_e")) c.r_e = rd.positive(j, p, "r_e");
  const auto fraction = [&](const char* key, double& out) {  // 0 < x <= 1
    if (!j.contains(key)) return;
    out = rd.number(j, p, key);
    if (!(out > 0 && out <= 1))
      rd.fail(p + "." + key, fmt::format("expected a number in (0, 1], got {}", out));
  };
  fraction("beta", c.beta);
  fraction("relaxation", c.relaxation);
  return c;
}

// ---- end of control.collision ----

// ---- control.guidance (docs/model.md, "Extension: guidance round obstacles") ----

// "straight" (the paper's goal term), or {"field": "harmonic", ...}, every other key optional.
GuidanceDef read_guidance(const Reader& rd, const json& j) {
  const std::string p = "control.guidance";
  GuidanceDef g;
  const StageShape shape{
      p,
      "field",
      "straight",
      {"harmonic"},
      {"field", "walls", "spacing", "inflation", "upstream", "downstream", "side", "stuck_angle", "blend"},
      "an object for the field: {\"field\": \"harmonic\"}",
      "the straight goal term takes no other keys (they belong to the field)",
      ""};
  if (read_stage_law(rd, j, shape) == shape.off) return g;
  g.field = Guidance::harmonic;
  if (j.contains("walls")) {
    const std::string w = rd.string(j["walls"], p + ".walls");
    if (w == "no_flux")
      g.walls = FieldWalls::no_flux;
    else if (w != "dirichlet")
      rd.fail(p + ".walls", fmt::format("expected \"dirichlet\" or \"no_flux\", got \"{}\"", w));
  }
  if (j.contains("spacing")) g.spacing = rd.positive(j, p, "spacing");
  if (j.contains("inflation")) g.inflation = rd.non_negative(j, p, "inflation");
  if (j.contains("upstream")) g.upstream = rd.positive(j, p, "upstream");
  if (j.contains("downstream")) g.downstream = rd.positive(j, p, "downstream");
  if (j.contains("side")) g.side = rd.positive(j, p, "side");
  if (j.contains("stuck_angle")) {
    g.stuck_angle = rd.number(j, p, "stuck_angle");
    if (!(g.stuck_angle >= 0 && g.stuck_angle < 1.5707963267948966))
      rd.fail(p + ".stuck_angle",
              fmt::format("expected an angle in radians in [0, pi/2), got {}", g.stuck_angle));
  }
  if (j.contains("blend")) g.blend = rd.non_negative(j, p, "blend");
  return g;
}

// The field's grid must stay a size one solve can hold: its nodes, counted before any is made.
void check_field_grid(const Reader& rd, const Scenario& sc) {
  if (sc.control.guidance.field != Guidance::harmonic || sc.obstacles.empty()) return;
  const FieldBox box = field_box(sc);
  const double nodes = box.nx * box.ny;
  if (nodes > kMaxFieldNodes)
    rd.fail("control.guidance.spacing",
            fmt::format("the field's grid would have {:.3g} nodes (at most {:g}): use a coarser spacing or "
                        "smaller margins",
                        nodes, kMaxFieldNodes));
}

// ---- end of control.guidance ----

void read_control(const Reader& rd, const json& j, ControlDef& c, double spacing, double robot_radius) {
  const std::string p = "control";
  rd.check_keys(j, p,
                {"alpha", "epsilon", "sensor_range", "weights", "x_goal", "k_g", "k_c", "sigma_c",
                 "collision", "safety", "guidance", "liveness"});
  if (j.contains("guidance")) c.guidance = read_guidance(rd, j["guidance"]);
  c.safety = j.contains("safety") ? read_safety(rd, j["safety"], robot_radius, spacing)
                                  : default_safety(robot_radius, spacing);
  if (j.contains("liveness")) c.liveness = read_liveness(rd, j["liveness"]);
  check_liveness_needs(rd, c);
  if (j.contains("collision"))
    c.collision = read_collision(rd, j["collision"], spacing);
  else
    c.collision.r_e = 2.1 * spacing;
  // With mps the Gaussian's gains are not used (docs/model.md), so a file may leave them out.
  const bool gaussian = c.collision.law == CollisionLaw::gaussian;
  c.alpha = rd.positive(j, p, "alpha");
  // Section 2.1: the Perron matrix needs 0 < eps < 1; beyond it the consensus step is unstable.
  c.epsilon = rd.number(j, p, "epsilon");
  if (!(c.epsilon > 0 && c.epsilon < 1))
    rd.fail("control.epsilon",
            fmt::format("expected a number in (0, 1) (the paper's 0 < eps < 1), got {}", c.epsilon));
  c.sensor_range = rd.positive(j, p, "sensor_range");
  c.x_goal = rd.number(j, p, "x_goal");
  c.k_g = rd.non_negative(j, p, "k_g");
  if (gaussian || j.contains("k_c")) c.k_c = rd.non_negative(j, p, "k_c");
  if (gaussian || j.contains("sigma_c")) c.sigma_c = rd.positive(j, p, "sigma_c");
  if (j.contains("weights")) {
    std::string w = rd.string(j["weights"], "control.weights");
    if (w == "exponential")
      c.weights = Weights::exponential;
    else if (w == "binary")
      c.weights = Weights::binary;
    else
      rd.fail("control.weights", fmt::format("expected \"exponential\" or \"binary\", got \"{}\"", w));
  }
}

// docs/model.md, "Extension: ORCA", "Parameters": every key optional, each default the product written,
// evaluated left to right, from the swarm and control already read.
OrcaDef read_orca(const Reader& rd, const json& m, const Scenario& sc) {
  const std::string p = "methods.orca";
  rd.check_keys(
      m, p, {"time_horizon", "time_horizon_obst", "neighbor_dist", "max_neighbors", "max_speed", "radius"});
  const ControlDef& c = sc.control;
  OrcaDef d;
  d.time_horizon = m.contains("time_horizon") ? rd.positive(m, p, "time_horizon") : 20.0;
  d.time_horizon_obst = m.contains("time_horizon_obst") ? rd.positive(m, p, "time_horizon_obst") : 20.0;
  d.neighbor_dist = m.contains("neighbor_dist") ? rd.positive(m, p, "neighbor_dist") : 2 * sc.swarm.spacing;
  d.max_neighbors = m.contains("max_neighbors")
                        ? static_cast<int>(rd.integer(m["max_neighbors"], p + ".max_neighbors", 1, 1000))
                        : 10;
  d.max_speed = m.contains("max_speed") ? rd.positive(m, p, "max_speed")
                                        : 2 * c.alpha * 2 * c.k_g * std::abs(c.x_goal - sc.swarm.front_x);
  if (!(d.max_speed > 0) || !std::isfinite(d.max_speed))
    rd.fail(p + ".max_speed",
            fmt::format("expected a positive number; its default 2 alpha 2 k_g |x_goal - front_x| is {}",
                        d.max_speed));
  d.radius = m.contains("radius") ? rd.positive(m, p, "radius") : 1.1 * sc.swarm.robot_radius;
  return d;
}

// ORCA is itself the collision law: u_c is not added, so another law has nothing to replace. The rule is a
// contender's: an ORCA contender whose control names another law is refused at its own path (the file's
// `control` for the contenders a file without `contenders` compares), and other contenders keep theirs.
void check_orca_collision(const Scenario& sc) {
  for (size_t i = 0; i < sc.contenders.size(); ++i) {
    const Contender& c = sc.contenders[i];
    if (c.method != Method::orca || !c.simulated() || c.control.collision.law == CollisionLaw::gaussian)
      continue;
    if (sc.named_contenders)
      Reader(sc.source, fmt::format("contenders[{}]", i))
          .fail("control.collision.law",
                fmt::format("expected the Gaussian default for the ORCA contender \"{}\" (ORCA is itself the "
                            "collision law)",
                            c.name));
    Reader(sc.source).fail(
        "control.collision.law",
        "expected the Gaussian default beside methods.orca, whose contender runs with the file's control "
        "(ORCA is itself the collision law): list `contenders` and give ORCA's the patch "
        "{\"collision\": \"gaussian\"} (with k_c and sigma_c when the file's control has none)");
  }
}

void read_methods(const Reader& rd, const json& j, Scenario& sc) {
  rd.check_keys(j, "methods", {"potential", "polygon_wall", "orca"});
  if (j.contains("potential")) {
    const std::string p = "methods.potential";
    const json& m = rd.object(j, "methods", "potential");
    rd.check_keys(m, p, {"k_o", "sigma_o", "k_sigma", "k_theta", "theta_s"});
    PotentialDef d;
    d.k_o = rd.non_negative(m, p, "k_o");
    d.sigma_o = rd.positive(m, p, "sigma_o");
    // docs/model.md: the gains of sigma's width and w's weight. A negative k_sigma can make a = sigma_o +
    // sigma zero, which eq. 25 divides by.
    d.k_sigma = rd.positive(m, p, "k_sigma");
    d.k_theta = rd.positive(m, p, "k_theta");
    if (m.contains("theta_s")) d.theta_s = rd.number(m, p, "theta_s");
    sc.potential = d;
  }
  if (j.contains("polygon_wall")) {
    const std::string p = "methods.polygon_wall";
    const json& m = rd.object(j, "methods", "polygon_wall");
    rd.check_keys(m, p, {"k_w", "H"});
    sc.polygon_wall = PolygonWallDef{rd.non_negative(m, p, "k_w"), rd.positive(m, p, "H")};
  }
  if (j.contains("orca")) sc.orca = read_orca(rd, rd.object(j, "methods", "orca"), sc);
  if (!sc.potential && !sc.polygon_wall && !sc.orca)
    rd.fail("methods", "expected at least one of potential, polygon_wall and orca");
}

// docs/model.md, "Past the obstacles": one margin for every method's run, taken from the scenario as given.
void read_clear_margin(const Reader& rd, const json& j, Scenario& sc) {
  sc.clear_margin_given = j.contains("clear_margin");
  if (sc.clear_margin_given)
    sc.clear_margin = rd.non_negative(j, "", "clear_margin");
  else
    sc.clear_margin = sc.polygon_wall ? sc.polygon_wall->H : 0.0;
}

void check_polygon(const Reader& rd, const std::vector<Eigen::Vector2d>& v, const std::string& path) {
  if (v.size() < 3) rd.fail(path, fmt::format("a polygon needs at least 3 vertices, got {}", v.size()));
  double area = polygon_signed_area(v);
  double scale = 0;
  for (const auto& q : v) scale = std::max(scale, (q - v[0]).squaredNorm());
  if (std::abs(area) <= 1e-12 * scale) rd.fail(path, "the polygon has zero area");
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t k = i + 1; k < n; ++k) {
      bool adjacent = k == i + 1 || (i == 0 && k == n - 1);
      const auto &a = v[i], &b = v[(i + 1) % n], &c = v[k], &d = v[(k + 1) % n];
      if (adjacent) {
        // Neighbouring edges share a vertex; they may not fold back onto each other.
        const auto& far = (k == i + 1) ? d : c;
        const auto& shared = (k == i + 1) ? b : a;
        const auto& other = (k == i + 1) ? a : b;
        Eigen::Vector2d e1 = other - shared, e2 = far - shared;
        if (std::abs(e1.x() * e2.y() - e1.y() * e2.x()) <= 1e-12 * e1.norm() * e2.norm() && e1.dot(e2) > 0)
          rd.fail(path, fmt::format("edges {} and {} overlap", i, k));
        if (e1.squaredNorm() == 0 || e2.squaredNorm() == 0)
          rd.fail(path, fmt::format("edges {} and {} have a repeated vertex", i, k));
        continue;
      }
      if (segments_intersect(a, b, c, d))
        rd.fail(path,
                fmt::format("the polygon is self-intersecting: edge {} (vertices {}-{}) crosses edge {} "
                            "(vertices {}-{})",
                            i, i, (i + 1) % n, k, k, (k + 1) % n));
    }
}

ObstacleTransform read_transform(const Reader& rd, const json& j, const std::string& p) {
  if (!j.is_object())
    rd.fail(p, "expected an object {\"scale\": s, \"rotate_deg\": a, \"translate\": [dx, dy]}");
  rd.check_keys(j, p, {"scale", "rotate_deg", "translate"});
  ObstacleTransform t;
  if (j.contains("scale")) t.scale = rd.positive(j, p, "scale");
  if (j.contains("rotate_deg")) t.rotate_deg = rd.number(j, p, "rotate_deg");
  if (j.contains("translate")) t.translate = rd.point(j["translate"], p + ".translate");
  return t;
}

// The transform, applied once the centre and size are resolved; the result must be a valid obstacle too.
void transform_obstacle(const Reader& rd, const json& j, const std::string& p, Obstacle& o) {
  if (!j.contains("transform")) return;
  const std::string tp = p + ".transform";
  apply_transform(read_transform(rd, j["transform"], tp), o);
  bool finite = std::isfinite(o.center.x()) && std::isfinite(o.center.y()) && std::isfinite(o.radius) &&
                std::isfinite(o.size) && o.radius >= 0 && o.size > 0;
  for (const auto& v : o.vertices) finite = finite && v.allFinite();
  if (!finite) rd.fail(tp, "the transformed obstacle has non-finite or zero coordinates or sizes");
  if (o.type == ObstacleType::polygon) check_polygon(rd, o.vertices, tp);
  if (o.type == ObstacleType::circle && !(o.radius > 0))
    rd.fail(tp, "the transformed circle has zero radius");
}

Obstacle read_obstacle(const Reader& rd, const json& j, size_t index) {
  const std::string p = fmt::format("obstacles[{}]", index);
  if (!j.is_object()) rd.fail(p, "expected an object");
  Obstacle o;
  o.name = j.contains("name") ? rd.string(j["name"], p + ".name") : fmt::format("obstacle-{}", index);
  std::string type = rd.string(rd.required(j, p, "type"), p + ".type");
  if (type == "polygon") {
    rd.check_keys(j, p, {"name", "type", "vertices", "center", "size", "transform"});
    o.type = ObstacleType::polygon;
    const json& vs = rd.array(rd.required(j, p, "vertices"), p + ".vertices");
    for (size_t i = 0; i < vs.size(); ++i)
      o.vertices.push_back(rd.point(vs[i], fmt::format("{}.vertices[{}]", p, i)));
    check_polygon(rd, o.vertices, p + ".vertices");
    o.center =
        j.contains("center") ? rd.point(j["center"], p + ".center") : polygon_area_centroid(o.vertices);
    if (j.contains("size")) {
      o.size = rd.positive(j, p, "size");
    } else {
      for (const auto& v : o.vertices) o.size += (v - o.center).norm();
      o.size /= static_cast<double>(o.vertices.size());
    }
  } else if (type == "circle") {
    rd.check_keys(j, p, {"name", "type", "center", "radius", "size", "transform"});
    o.type = ObstacleType::circle;
    o.center = rd.point(rd.required(j, p, "center"), p + ".center");
    o.radius = rd.positive(j, p, "radius");
    o.size = j.contains("size") ? rd.positive(j, p, "size") : o.radius;
  } else {
    rd.fail(p + ".type", fmt::format("expected \"polygon\" or \"circle\", got \"{}\"", type));
  }
  transform_obstacle(rd, j, p, o);
  return o;
}

std::vector<int> read_int_list(const Reader& rd, const json& j, const std::string& path, long long lo,
                               long long hi) {
  std::vector<int> out;
  const json& a = rd.array(j, path);
  for (size_t i = 0; i < a.size(); ++i)
    out.push_back(static_cast<int>(rd.integer(a[i], fmt::format("{}[{}]", path, i), lo, hi)));
  return out;
}

ViewDef read_view(const Reader& rd, const json& j) {
  if (!j.is_object()) rd.fail("view", "expected an object {\"x\": [x0, x1], \"y\": [y0, y1]}");
  rd.check_keys(j, "view", {"x", "y"});
  Eigen::Vector2d x = rd.point(rd.required(j, "view", "x"), "view.x");
  Eigen::Vector2d y = rd.point(rd.required(j, "view", "y"), "view.y");
  if (!(x[0] < x[1])) rd.fail("view.x", "expected [x0, x1] with x0 < x1");
  if (!(y[0] < y[1])) rd.fail("view.y", "expected [y0, y1] with y0 < y1");
  return {x[0], x[1], y[0], y[1]};
}

// The largest magnitude of any number in a scenario. A double keeps about 16 digits: at 1e12 a position
// still resolves 1e-4, a thousandth of the paper's robot radius, and no gain of the model comes near it.
constexpr double kMaxMagnitude = 1e12;

// Every number of the file, wherever it is, within kMaxMagnitude: beyond it a step is meaningless, and
// what would fail later (a divergence at step 0, a grid of absurd size) is named here with its path.
void check_magnitudes(const Reader& rd, const json& j, const std::string& path) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) check_magnitudes(rd, value, Reader::join(path, key));
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) check_magnitudes(rd, j[i], fmt::format("{}[{}]", path, i));
  } else if (j.is_number() && !(std::abs(j.get<double>()) <= kMaxMagnitude)) {
    rd.fail(path, fmt::format("expected a number of magnitude at most {:g}, got {:g} (beyond it a double "
                              "no longer holds the digits a step needs)",
                              kMaxMagnitude, j.get<double>()));
  }
}

// Each number may be in range while the formation's far corner or its goal is not.
void check_swarm_extent(const Reader& rd, const Scenario& sc) {
  const SwarmDef& s = sc.swarm;
  const double back_x = s.front_x - (s.cols - 1) * s.spacing, top_y = s.bottom_y + (s.rows - 1) * s.spacing;
  const double back_goal = sc.control.x_goal - (s.cols - 1) * s.spacing;
  for (double v : {back_x, top_y, back_goal})
    if (!(std::abs(v) <= kMaxMagnitude))
      rd.fail("swarm", fmt::format("the formation reaches x = {:g}..{:g} (goal {:g}), y = {:g}..{:g}: beyond "
                                   "the largest magnitude, {:g}; use a smaller spacing or fewer robots",
                                   back_x, s.front_x, back_goal, s.bottom_y, top_y, kMaxMagnitude));
}

// FNV-1a over the canonical dump: key order and whitespace of the file do not change the hash.
std::string hash_of(const json& j) {
  std::string canon = j.dump();
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : canon) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

// Each contender's control is the base's with its patch merged in, read by read_control as the base is,
// its errors under the contender's path; its hash is that of the file it amounts to (`control` merged,
// no `contenders`), so a run is matched to exactly the control it ran with.
void read_contenders(const Reader& rd, const json& j, Scenario& sc) {
  const std::vector<ContenderEntry> entries = read_contender_entries(rd, j["contenders"], j["control"], sc);
  sc.named_contenders = true;
  for (size_t i = 0; i < entries.size(); ++i) {
    const Reader at(rd.source(), fmt::format("contenders[{}]", i));
    const ContenderEntry& e = entries[i];
    if (!e.control.is_object()) at.fail("control", "expected an object");
    Contender c{e.name, e.method, {}, {}};
    c.source = e.source;
    c.save_every = e.save_every;
    c.check_start = e.check_start;
    if (!e.path.empty()) {
      const std::filesystem::path given(e.path);
      c.path = (given.is_absolute() ? given : std::filesystem::path(rd.source()).parent_path() / given)
                   .lexically_normal()
                   .string();
    }
    read_control(at, e.control, c.control, sc.swarm.spacing, sc.swarm.robot_radius);
    json alone = j;
    alone.erase("contenders");
    alone["control"] = e.control;
    c.hash = hash_of(alone);
    const Scenario view = contender_scenario(sc, c);
    check_field_grid(at, view);
    check_safety_start(at, view);
    sc.contenders.push_back(std::move(c));
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& source) {
  Reader rd(source);
  const json j = parse_json_text(text, source);
  if (!j.is_object()) rd.fail("", "expected a JSON object");
  check_magnitudes(rd, j, "");  // first: a huge vertex would otherwise fail as a polygon of zero area
  rd.check_keys(j, "",
                {"name", "description", "steps", "swarm", "control", "methods", "clear_margin", "obstacles",
                 "tracked", "snapshots", "view", "contenders"});
  Scenario sc;
  sc.source = source;
  // The name becomes the output folder: a file's own name must keep to the rule, a stem is made to.
  if (j.contains("name")) {
    sc.name = rd.string(j["name"], "name");
    if (std::string problem = path_name_problem(sc.name); !problem.empty()) rd.fail("name", problem);
  } else {
    sc.name = sanitized_path_name(std::filesystem::path(source).stem().string());
  }
  if (j.contains("description")) sc.description = rd.string(j["description"], "description");
  sc.steps = static_cast<int>(
      rd.integer(rd.required(j, "", "steps"), "steps", 0, std::numeric_limits<int>::max() - 1));
  read_swarm(rd, rd.object(j, "", "swarm"), sc.swarm);
  read_control(rd, rd.object(j, "", "control"), sc.control, sc.swarm.spacing, sc.swarm.robot_radius);
  read_methods(rd, rd.object(j, "", "methods"), sc);
  read_clear_margin(rd, j, sc);
  const json& obs = rd.array(rd.required(j, "", "obstacles"), "obstacles");
  for (size_t i = 0; i < obs.size(); ++i) sc.obstacles.push_back(read_obstacle(rd, obs[i], i));
  if (j.contains("tracked")) sc.tracked = read_int_list(rd, j["tracked"], "tracked", 1, sc.swarm.count());
  sc.snapshots = j.contains("snapshots") ? read_int_list(rd, j["snapshots"], "snapshots", 0, sc.steps)
                                         : std::vector<int>{0, sc.steps};
  std::sort(sc.snapshots.begin(), sc.snapshots.end());
  sc.snapshots.erase(std::unique(sc.snapshots.begin(), sc.snapshots.end()), sc.snapshots.end());
  if (j.contains("view")) sc.view = read_view(rd, j["view"]);
  check_swarm_extent(rd, sc);
  check_field_grid(rd, sc);
  check_safety_start(rd, sc);
  sc.hash = hash_of(j);
  if (!j.contains("contenders"))
    sc.contenders = default_contenders(sc);
  else
    read_contenders(rd, j, sc);
  check_orca_collision(sc);
  return sc;
}

}  // namespace polywall
