#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "render/render.h"
#include "render/style.h"

namespace polywall::render {

namespace {

// A box holding nothing yet: the first point added is all of it.
constexpr WorldBox kEmptyBox{
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

void add_point(WorldBox& b, double x, double y) {
  b.x0 = std::min(b.x0, x);
  b.x1 = std::max(b.x1, x);
  b.y0 = std::min(b.y0, y);
  b.y1 = std::max(b.y1, y);
}

void add_obstacles(WorldBox& b, const Scenario& scenario) {
  for (const Obstacle& o : scenario.obstacles) {
    if (o.type == ObstacleType::circle) {
      add_point(b, o.center.x() - o.radius, o.center.y() - o.radius);
      add_point(b, o.center.x() + o.radius, o.center.y() + o.radius);
    } else {
      for (const auto& v : o.vertices) add_point(b, v.x(), v.y());
    }
  }
}

}  // namespace

WorldBox default_view(const Scenario& scenario, const std::vector<const RunResult*>& runs) {
  if (scenario.view) return {scenario.view->x0, scenario.view->x1, scenario.view->y0, scenario.view->y1};
  WorldBox b = kEmptyBox;
  auto add = [&b](double x, double y) { add_point(b, x, y); };
  for (const RunResult* run : runs) {
    // Frame by frame, so a trajectory mapped from its file is read once, in order.
    for (int f = 0; f < run->frames(); ++f) {
      auto p = run->trajectory.frame(f);
      if (p.cols() == 0) continue;
      add(p.row(0).minCoeff(), p.row(1).minCoeff());
      add(p.row(0).maxCoeff(), p.row(1).maxCoeff());
    }
  }
  add_obstacles(b, scenario);
  if (!(b.x0 <= b.x1)) {
    // Nothing to frame: the swarm's start area, from the scenario alone.
    const SwarmDef& s = scenario.swarm;
    add(s.front_x - (s.cols - 1) * s.spacing, s.bottom_y);
    add(s.front_x, s.bottom_y + (s.rows - 1) * s.spacing);
  }
  double margin = std::max(kViewMarginMin, kViewMargin * std::max(b.width(), b.height()));
  return {b.x0 - margin, b.x1 + margin, b.y0 - margin, b.y1 + margin};
}

std::optional<WorldBox> obstacle_region(const Scenario& scenario) {
  if (scenario.obstacles.empty()) return std::nullopt;
  WorldBox b = kEmptyBox;
  add_obstacles(b, scenario);
  const double margin = (scenario.polygon_wall ? scenario.polygon_wall->H : 0.0) + 2 * scenario.swarm.spacing;
  return WorldBox{b.x0 - margin, b.x1 + margin, b.y0 - margin, b.y1 + margin};
}

Scene make_scene(const Scenario& scenario, std::vector<const RunResult*> runs) {
  Scene s;
  s.scenario = &scenario;
  s.view = default_view(scenario, runs);
  s.zoom = obstacle_region(scenario);
  s.runs = std::move(runs);
  return s;
}

namespace {

// One colour scale for every run's `values` (N x frames each); `missing` says why a run has none.
void colour_by(Scene& scene, RobotColour colour, const Eigen::MatrixXd RunResult::*values,
               const char* missing) {
  scene.colour = colour;
  scene.colour_max = 0;
  for (const RunResult* run : scene.runs) {
    const Eigen::MatrixXd& v = run->*values;
    if (v.cols() != run->frames() || v.rows() != run->robots())
      throw RenderError(fmt::format("the {} run of {} holds no {}", method_name(run->method),
                                    scene.scenario->name, missing));
    if (v.size()) scene.colour_max = std::max(scene.colour_max, v.maxCoeff());
  }
}

}  // namespace

void colour_by_pressure(Scene& scene) {
  colour_by(scene, RobotColour::pressure, &RunResult::pressure, "pressure (its collision law is not mps)");
}

void colour_by_correction(Scene& scene) {
  colour_by(scene, RobotColour::safety, &RunResult::correction,
            "safety-filter correction (its control.safety is none)");
}

void colour_by_deadlock(Scene& scene) {
  colour_by(scene, RobotColour::deadlock, &RunResult::deadlock,
            "deadlock frames (its control.liveness is none)");
  scene.colour_max = 1;  // one scale, deadlocked or not, even in a run where nobody deadlocks
}

}  // namespace polywall::render
