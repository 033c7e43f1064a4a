#include "report/plot_compare.h"

#include <fmt/format.h>

#include <algorithm>

#include "report/contender_style.h"

namespace polywall::report {
namespace {

PlotSpec compare(const Scenario& sc, const std::vector<const RunResult*>& runs,
                 Eigen::VectorXd StepSeries::*member) {
  PlotSpec p;
  p.x_label = "step k";
  for (size_t k = 0; k < runs.size(); ++k) {
    const RunResult* run = runs[k];
    const Eigen::VectorXd& v = run->series.*member;
    Series s;
    s.label = run_name(*run);
    s.colour = run_plot_colour(sc, *run, k);
    // All solid: a dash pattern breaks up on series that oscillate step to step. Orange and blue differ
    // in lightness too, so they stay apart in grey print; the ones drawn first are wider, so they show
    // around the later where they coincide.
    s.width = sc.named_contenders ? 1.4 + 1.2 * static_cast<double>(runs.size() - 1 - k) /
                                              static_cast<double>(std::max<size_t>(runs.size() - 1, 1))
              : run->method == Method::potential ? 2.6
                                                 : 1.6;
    s.x.resize(static_cast<size_t>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) s.x[static_cast<size_t>(i)] = static_cast<double>(i);
    s.y.assign(v.data(), v.data() + v.size());
    p.series.push_back(std::move(s));
  }
  return p;
}

}  // namespace

PlotSpec min_pair_plot(const Scenario& scenario, const std::vector<const RunResult*>& runs) {
  PlotSpec p = compare(scenario, runs, &StepSeries::min_pair_distance);
  const double r = scenario.swarm.robot_radius;
  p.title = "Closest robot pair at each step";
  p.y_label = "min ||p_i - p_j|| (length units)";
  p.refs.push_back(
      {fmt::format("2r = {:g}: robots touch", 2 * r), 2 * r, okabe_ito::vermillion, Dash::dashed});
  return p;
}

PlotSpec min_wall_plot(const Scenario& scenario, const std::vector<const RunResult*>& runs) {
  PlotSpec p = compare(scenario, runs, &StepSeries::min_wall_distance);
  const double r = scenario.swarm.robot_radius;
  p.title = "Closest robot to a wall at each step";
  p.y_label = "min s_i, signed (length units)";
  p.refs.push_back({fmt::format("r = {:g}: wall touched", r), r, Rgb{0.3, 0.3, 0.3}, Dash::dashed});
  return p;
}

PlotSpec formation_plot(const Scenario& scenario, const std::vector<const RunResult*>& runs) {
  PlotSpec p = compare(scenario, runs, &StepSeries::formation_rms);
  p.title = "Formation error at each step";
  p.y_label = "RMS of ||p_i - p_j - d_j|| (length units)";
  // The error starts at 0 (a perfect lattice), so a log axis would stretch rounding noise.
  p.y_scale = YScale::linear;
  p.y_from_zero = true;
  return p;
}

}  // namespace polywall::report
