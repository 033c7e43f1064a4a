// Scenario: the plain, validated description of one experiment (docs/model.md, "The paper's scenarios").
// It is parsed and checked once, at the boundary (load_scenario); everything downstream trusts it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scenario/error.h"

namespace polywall {

// The two obstacle laws compared by the paper, and ORCA, the field's standard baseline (docs/model.md,
// "Extension: ORCA"). The same tokens are used in JSON, the CLI and folders.
enum class Method { potential, polygon_wall, orca };
inline constexpr std::array<Method, 3> kAllMethods = {Method::potential, Method::polygon_wall, Method::orca};
const char* method_name(Method m);  // "potential", "polygon_wall" or "orca"
std::optional<Method> parse_method(const std::string& s);

// Adjacency weights a_ij of eq. 24 (docs/model.md, "Formation").
enum class Weights { exponential, binary };

struct SwarmDef {
  int rows = 40;              // m: robots per column (along y)
  int cols = 40;              // n: columns across the direction of travel (along x)
  double spacing = 1.0;       // d*: lattice spacing of the formation
  double front_x = 40.0;      // x of column 1, the front
  double bottom_y = 150.5;    // y of row 1, the lowest
  double robot_radius = 0.1;  // r: robots collide below 2r, hit walls below r
  int count() const { return rows * cols; }
};

// Robot-robot collision avoidance (docs/model.md, "Extension: MPS pressure instead of the Gaussian
// repulsion"): the paper's Gaussian u_c, or the MPS pressure, solved centrally or by Jacobi sweeps.
enum class CollisionLaw { gaussian, mps };
enum class PressureSolver { central, distributed };

struct CollisionDef {
  CollisionLaw law = CollisionLaw::gaussian;
  PressureSolver solver = PressureSolver::central;
  int rounds = 5;           // distributed: Jacobi sweeps (message exchanges) a step
  double r_e = 2.1;         // the weight's reach, eq. 6; the file's default is 2.1 d*
  double beta = 0.97;       // free surface below beta n0
  double relaxation = 0.3;  // gamma: the share of the pressure correction applied a step
};

// "gaussian", "mps central" or "mps distributed, 5 rounds": the law in the words of tables and captions.
std::string collision_label(const CollisionDef& collision);

// The goal term's direction (docs/model.md, "Extension: guidance round obstacles"): the paper's straight +x
// pull, or the direction of a harmonic navigation field solved once per run (sim/navigation_field.h),
// used only where the straight pull is blocked.
enum class Guidance { straight, harmonic };
// What the field's obstacles are in the Laplace problem: phi = 1 on them (Dirichlet: the field points
// away from every wall), or no flux through them (an ideal flow: the field runs along the walls).
enum class FieldWalls { dirichlet, no_flux };

struct GuidanceDef {
  Guidance field = Guidance::straight;
  FieldWalls walls = FieldWalls::dirichlet;
  double spacing = 0.25;  // h: the grid's spacing; finer resolves narrower passages, costs h^-2
  double inflation =
      0.3;  // nodes within this of an obstacle are walls: passages narrower than twice it close
  double upstream = 16.0;   // the grid reaches this far before the obstacles (-x)...
  double downstream = 8.0;  // ...this far past them (+x)...
  double side = 8.0;        // ...and this far beyond them and the swarm's rows (y)
  // A wall whose outward normal is within this angle (radians) of -x holds the straight pull: the pull's
  // share along the wall, sin(angle), is too small to slide the swarm off. 0.35 rad is 20 degrees.
  double stuck_angle = 0.35;
  double blend = 2.0;  // the field's weight fades from 1 to 0 over this distance from where the pull is held
};

// The safety filter over the step's input (docs/model.md, "Extension: a safety filter"): none (the paper's
// step, bit for bit) or decentralised barrier certificates, each robot solving a two-variable QP of its own.
enum class SafetyFilter { none, barrier };

// The filter's keys. The defaults here are docs/model.md's for r = 0.1, d* = 1; the parser sets them from the
// scenario's r and d* (2.2 r, 1.2 r, d*, d*, (pair_range - pair_margin) / 2).
struct SafetyDef {
  SafetyFilter filter = SafetyFilter::none;
  double gamma = 0.3;         // share of a margin's slack a step may use: h[k+1] >= (1 - gamma) h[k]
  double pair_margin = 0.22;  // no two robots closer than this (at least 2r, the collision distance)
  double wall_margin = 0.12;  // no robot closer than this to a wall (at least r)
  double pair_range = 1.0;    // robots farther apart give no row: they cannot reach the margin in one step
  double wall_range = 1.0;    // edges and circles farther give no row
  double max_step = 0.39;     // |u| <= max_step, as an octagon of rows inside that circle
};

// The liveness stage between the nominal input and the safety filter (docs/model.md, "Extension: liveness"):
// none (the step as without it, bit for bit) or a rule that turns a deadlocked robot's nominal input. With
// the filter it also reads the filter's active rows; without it only the window's lag finds a deadlock.
enum class LivenessRule { none, field, tangent, yield, noise };

// The stage's keys; every rule shares the detection's, and each rule reads only its own of the rest.
struct LivenessDef {
  LivenessRule rule = LivenessRule::none;
  int window = 50;        // K: the steps over which a robot measures its progress
  double progress = 0.1;  // deadlocked when it moved forward less than this share of what it asked for...
  double removed = 0.5;   // ...and the filter removed more than this share of its nominal input
  int hold = 100;         // steps an escape is held before its progress is judged again
  int lag = 5;            // windows running without progress down the field before a robot is lagging
  int flips = 3;          // tangent: how often a robot flips its side before it gives the escape up
  double yield = 0.2;     // yield: the share of its forward part a yielding robot keeps
  double noise = 0.05;    // noise: its size, as a share of |u_nom|
};

struct ControlDef {
  double alpha = 0.005;        // gain shared by the potential-gradient inputs (goal, repulsion, potential)
  double epsilon = 0.2;        // eps of the consensus formation input, eq. 24
  double sensor_range = 50.0;  // S: robots farther apart than S neither weigh nor repel each other
  Weights weights = Weights::exponential;
  double x_goal = 500.0;  // target x of column 1; column c aims at x_goal - (c-1) d*
  double k_g = 0.01;      // goal potential gain
  double k_c = 1.0;       // robot-robot repulsion gain
  double sigma_c = 0.5;   // robot-robot repulsion width

  // Which law keeps robots apart; k_c and sigma_c serve the Gaussian only.
  CollisionDef collision;
  // Which way the goal term pulls.
  GuidanceDef guidance;
  // Applied after every other term, the MPS correction included.
  SafetyDef safety;
  // Between the nominal input and the filter.
  LivenessDef liveness;
};

// Eq. 25: the time-varying potential of the authors' earlier method.
struct PotentialDef {
  double k_o = 800.0;
  double sigma_o = 2.0;
  double k_sigma = 0.025;
  double k_theta = 0.001;
  double theta_s = 1.5707963267948966;  // docs/model.md: pi/2, with an unsigned theta_go
};

// Eq. 26: the polygon-wall repulsion.
struct PolygonWallDef {
  double k_w = 0.4;  // wall push gain
  double H = 1.0;    // wall influence distance
};

// ORCA's parameters (docs/model.md, "Extension: ORCA", "Parameters"). The defaults here are docs/model.md's
// for the paper's scenarios; the parser sets them from the scenario's d*, r, alpha, k_g, x_goal and front_x.
struct OrcaDef {
  double time_horizon = 20;       // tau: steps within which robot pairs must not collide
  double time_horizon_obst = 20;  // tau_o: the same for walls and circles
  double neighbor_dist = 2.0;     // robots closer than this are candidates (2 d*)
  int max_neighbors = 10;         // at most this many robot lines
  double max_speed = 0.092;       // |v| <= max_speed (2 alpha 2 k_g |x_goal - front_x|)
  double radius = 0.11;           // ORCA's disc (1.1 r): the collision distances keep a 10% margin
};

enum class ObstacleType { polygon, circle };

struct Obstacle {
  std::string name;
  ObstacleType type = ObstacleType::polygon;
  std::vector<Eigen::Vector2d> vertices;  // polygon only, in the file's order (either orientation)
  Eigen::Vector2d center{0, 0};           // p_o of eq. 25 (polygon default: area centroid)
  double radius = 0;                      // circle only
  double size = 0;                        // R of eq. 25 (polygon default: mean centre-vertex distance)
};

// One variant a scenario compares (docs/scenarios.md, "Contenders"): a method and the scenario's `control`
// with the contender's patch applied, resolved and validated like the base. Its run is the run of the
// scenario written with that control and only that method (contender_scenario).
enum class ContenderSource { simulated, run, trajectory };

struct Contender {
  std::string name;  // 1 to 40 of [a-z0-9_-]: the run's folder, column and caption
  Method method = Method::polygon_wall;
  ControlDef control;  // the whole control block this contender runs with
  // Hex digest of the scenario this contender alone amounts to; the scenario's own hash when the file
  // names no contenders, so that a run is matched to it as before.
  std::string hash;
  // Where its run comes from (docs/scenarios.md, "Your own method"): polywall simulates it, or it is a
  // run folder (polywall.save_run's, a `polywall run`'s) or a trajectory file of the user's own method.
  ContenderSource source = ContenderSource::simulated;
  std::string path{};       // the folder or file, resolved against the scenario file's folder
  int save_every = 1;       // a trajectory's steps from one frame to the next
  bool check_start = true;  // a trajectory's first frame must be the scenario's start within 1e-6
  bool simulated() const { return source == ContenderSource::simulated; }
};

// Optional camera window in world units, for the renderer.
struct ViewDef {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

struct Scenario {
  std::string name;         // defaults to the file's stem
  std::string description;  // free text, may be empty
  std::string source;       // the file it came from, for messages
  std::string hash;         // hex digest of the canonical scenario, to recognise earlier outputs
  int steps = 3000;
  SwarmDef swarm;
  ControlDef control;
  std::optional<PotentialDef> potential;
  std::optional<PolygonWallDef> polygon_wall;
  std::optional<OrcaDef> orca;
  std::vector<Obstacle> obstacles;
  // How far past the obstacles' largest x a robot must be to count as past them (docs/model.md, "Past the
  // obstacles"): the file's clear_margin, else methods.polygon_wall.H, else 0. Resolved once here, so every
  // method's run measures against the same line, in a report or alone in a sweep.
  double clear_margin = 0;
  bool clear_margin_given = false;  // the file gave clear_margin: written back only then
  std::vector<int> tracked;         // 1-based robot ids
  std::vector<int> snapshots;       // steps in 0..steps, ascending
  std::optional<ViewDef> view;
  // What the scenario compares, in order: its `contenders`, or else one per method it defines, in
  // kAllMethods order, named after the method and running the scenario's control.
  std::vector<Contender> contenders;
  bool named_contenders = false;  // the file has a `contenders` key

  bool has_method(Method m) const {
    switch (m) {
      case Method::potential:
        return potential.has_value();
      case Method::polygon_wall:
        return polygon_wall.has_value();
      case Method::orca:
        return orca.has_value();
    }
    return false;
  }
  // The methods this scenario defines, in kAllMethods order.
  std::vector<Method> methods() const {
    std::vector<Method> out;
    for (Method m : kAllMethods)
      if (has_method(m)) out.push_back(m);
    return out;
  }
};

// The scenario a contender alone amounts to: its control and hash, only it as a contender, and every
// method's parameters still (the metrics' "past the obstacles" line takes polygon_wall's H whichever
// method runs). Runs, stores and draws of one contender use it: the layers below see a plain scenario.
Scenario contender_scenario(const Scenario& scenario, const Contender& contender);

// The contender named `name`, or null.
const Contender* find_contender(const Scenario& scenario, const std::string& name);

// A scenario that can't be used. what() reads "FILE: JSON.PATH: what was expected".
class ScenarioError : public InputError {
 public:
  using InputError::InputError;
};

// Reads, parses and validates a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::string& path);
// The file's text, unparsed, for callers that edit it before parsing. Throws ScenarioError.
std::string read_scenario_text(const std::string& path);
// Same, from text already in memory; `source` names it in messages.
Scenario parse_scenario(const std::string& text, const std::string& source);

}  // namespace polywall
