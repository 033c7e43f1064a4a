#include "report/plot_distance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace polywall::report {
namespace {

std::vector<double> steps_axis(Eigen::Index n) {
  std::vector<double> x(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) x[static_cast<size_t>(i)] = static_cast<double>(i);
  return x;
}

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

// Smallest positive and largest finite value of a series, which is all another plot needs to share axes.
void extremes(const Eigen::VectorXd& v, std::vector<double>& out) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : v)
    if (std::isfinite(x)) {
      if (x > 0) lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (std::isfinite(lo)) out.push_back(lo);
  if (std::isfinite(hi)) out.push_back(hi);
}

}  // namespace

PlotSpec distance_plot(const Scenario& scenario, const std::string& name, const TrackedSeries& tracked,
                       const std::vector<const TrackedSeries*>& share) {
  const double r = scenario.swarm.robot_radius;
  const bool walls = !scenario.obstacles.empty();
  PlotSpec p;
  p.title = fmt::format("Robot {}, {}: distance to neighbours and nearest wall", tracked.id, name);
  p.x_label = "step k";
  p.y_label = "distance (length units, d* = 1)";
  p.y_scale = YScale::automatic;
  const Eigen::Index rows = tracked.neighbour_distance.rows();
  const std::vector<double> x = steps_axis(rows);
  for (size_t j = 0; j < tracked.neighbours.size(); ++j) {
    Series s;
    s.label = fmt::format("to robot {}", tracked.neighbours[j]);
    s.colour = kNeighbourColours[j % std::size(kNeighbourColours)];
    // Each line a little thinner than the one before, so lines that coincide (a symmetric pair of
    // neighbours) show as a core inside a rim instead of one hiding the other.
    s.width = std::max(3.0 - 0.55 * static_cast<double>(j), 1.0);
    s.x = x;
    s.y = to_vector(tracked.neighbour_distance.col(static_cast<Eigen::Index>(j)));
    p.series.push_back(std::move(s));
  }
  if (walls && tracked.wall_distance.size() > 0) {
    Series s;
    s.label = "to nearest wall (signed)";
    s.colour = okabe_ito::black;
    s.width = 2.0;
    s.x = steps_axis(tracked.wall_distance.size());
    s.y = to_vector(tracked.wall_distance);
    p.series.push_back(std::move(s));
  }
  p.refs.push_back(
      {fmt::format("2r = {:g}: robots touch", 2 * r), 2 * r, okabe_ito::vermillion, Dash::dashed});
  if (walls)
    p.refs.push_back({fmt::format("r = {:g}: wall touched", r), r, Rgb{0.3, 0.3, 0.3}, Dash::dashed});
  for (const TrackedSeries* o : share) {
    for (Eigen::Index j = 0; j < o->neighbour_distance.cols(); ++j)
      extremes(o->neighbour_distance.col(j), p.y_include);
    if (walls) extremes(o->wall_distance, p.y_include);
  }
  return p;
}

}  // namespace polywall::report
