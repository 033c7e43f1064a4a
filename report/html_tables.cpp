#include "report/html_tables.h"

#include <fmt/format.h>

#include <cmath>
#include <functional>

#include "report/html_text.h"

namespace polywall::report {
namespace {

std::string num(double v) { return format_number(v); }

std::string point(const Eigen::Vector2d& p) { return fmt::format("[{} {}]ᵀ", num(p.x()), num(p.y())); }

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + parts[i];
  return s;
}

void row(std::string& out, const std::string& symbols, const std::string& value, const std::string& used_by) {
  out += fmt::format("<tr><th scope=\"row\">{}</th><td>{}</td><td>{}</td></tr>\n", symbols,
                     html_escape(value), used_by);
}

}  // namespace

std::string parameter_table(const Scenario& sc) {
  const SwarmDef& s = sc.swarm;
  const ControlDef& c = sc.control;
  std::string out =
      "<table class=\"params\">\n<thead><tr><th scope=\"col\">parameter</th><th scope=\"col\">value</th>"
      "<th scope=\"col\">used by</th></tr></thead>\n<tbody>\n";
  row(out, "N, m, n", fmt::format("{}, {}, {}", s.count(), s.rows, s.cols), "both");
  row(out, "d*", num(s.spacing), "both");
  row(out, "ε, α, S", fmt::format("{}, {}, {}", num(c.epsilon), num(c.alpha), num(c.sensor_range)), "both");
  row(out, "x<sub>g</sub>", num(c.x_goal), "both");
  row(out, "k<sub>g</sub>, k<sub>c</sub>, σ<sub>c</sub>",
      fmt::format("{}, {}, {}", num(c.k_g), num(c.k_c), num(c.sigma_c)), "both");
  row(out, "a<sub>ij</sub> weights", c.weights == Weights::exponential ? "exponential" : "binary", "both");
  row(out, "start (front x, bottom y)", fmt::format("{}, {}", num(s.front_x), num(s.bottom_y)), "both");
  row(out, "steps K", fmt::format("{}", sc.steps), "both");
  if (!sc.obstacles.empty()) {
    std::string syms, radii = "r";
    std::vector<std::string> centres, sizes = {num(s.robot_radius)}, names;
    for (size_t i = 0; i < sc.obstacles.size(); ++i) {
      const std::string k = sc.obstacles.size() > 1 ? fmt::format("{}", i + 1) : "";
      syms += fmt::format("{}p<sub>o{}</sub>", i ? ", " : "", k);
      radii += k.empty() ? ", R" : fmt::format(", R<sub>{}</sub>", k);
      centres.push_back(point(sc.obstacles[i].center));
      sizes.push_back(num(sc.obstacles[i].size));
      names.push_back(fmt::format("{} ({})", sc.obstacles[i].name,
                                  sc.obstacles[i].type == ObstacleType::circle ? "circle" : "polygon"));
    }
    row(out, "obstacles", join(names), "both");
    row(out, syms, join(centres), "potential");
    row(out, radii, join(sizes), "R: potential; r: both");
  } else {
    row(out, "r", num(s.robot_radius), "both");
  }
  if (sc.potential) {
    const PotentialDef& p = *sc.potential;
    row(out, "k<sub>o</sub>, σ<sub>o</sub>, k<sub>σ</sub>, k<sub>θ</sub>",
        fmt::format("{}, {}, {}, {}", num(p.k_o), num(p.sigma_o), num(p.k_sigma), num(p.k_theta)),
        "potential");
    row(out, "θ<sub>s</sub>", num(p.theta_s), "potential");
  }
  if (sc.polygon_wall) {
    const PolygonWallDef& w = *sc.polygon_wall;
    row(out, "k<sub>w</sub>, H", fmt::format("{}, {}", num(w.k_w), num(w.H)), "polygon_wall");
  }
  out += "</tbody>\n</table>\n";
  return out;
}

std::string method_parameter_table(const Scenario& sc, const std::vector<const RunResult*>& runs) {
  std::string out =
      "<table class=\"counts\">\n<thead><tr><th scope=\"col\">method</th><th scope=\"col\">its own "
      "parameters</th><th scope=\"col\">tunable parameters</th></tr></thead>\n<tbody>\n";
  for (const RunResult* r : runs) {
    std::string own;
    if (r->method == Method::potential && sc.potential) {
      const PotentialDef& p = *sc.potential;
      own = fmt::format(
          "k<sub>o</sub> = {}, σ<sub>o</sub> = {}, k<sub>σ</sub> = {}, k<sub>θ</sub> = {}, "
          "θ<sub>s</sub> = {}; per obstacle p<sub>o</sub> and R",
          num(p.k_o), num(p.sigma_o), num(p.k_sigma), num(p.k_theta), num(p.theta_s));
    } else if (r->method == Method::polygon_wall && sc.polygon_wall) {
      own = fmt::format("k<sub>w</sub> = {}, H = {}; obstacles by their vertices", num(sc.polygon_wall->k_w),
                        num(sc.polygon_wall->H));
    }
    out += fmt::format(
        "<tr><th scope=\"row\" class=\"m-{0}\">{0}</th><td>{1}</td><td class=\"num\">{2}</td></tr>\n",
        method_name(r->method), own, r->metrics.tunable_parameters);
  }
  out += "</tbody>\n</table>\n";
  return out;
}

namespace {

enum class Better { higher, lower, none };

struct MetricRow {
  std::string label;
  Better better;
  bool collision;                                              // non-zero is shown in red
  std::function<std::optional<double>(const Metrics&)> value;  // nullopt: not applicable
  std::function<std::string(const Metrics&)> text;             // the cell's text
};

std::string ids(const int (&p)[2]) { return fmt::format("robots {}–{}", p[0], p[1]); }

}  // namespace

std::string metrics_table(const Scenario& sc, const std::vector<const RunResult*>& runs) {
  const bool walls = !sc.obstacles.empty();
  std::vector<MetricRow> rows = {
      {"closest robot pair, min ‖p<sub>i</sub> − p<sub>j</sub>‖", Better::higher, false,
       [](const Metrics& m) { return m.min_pair_distance; },
       [](const Metrics& m) {
         return fmt::format("{} <span class=\"at\">(step {}, {})</span>", num(m.min_pair_distance),
                            m.min_pair_step, ids(m.min_pair_ids));
       }},
      {"robot–robot collision steps (pair-steps closer than 2r)", Better::lower, true,
       [](const Metrics& m) { return static_cast<double>(m.pair_collision_steps); },
       [](const Metrics& m) { return fmt::format("{}", m.pair_collision_steps); }},
      {"robots ever in a robot–robot collision", Better::lower, true,
       [](const Metrics& m) { return static_cast<double>(m.pair_collision_robots); },
       [](const Metrics& m) { return fmt::format("{}", m.pair_collision_robots); }},
  };
  if (walls) {
    rows.push_back({"closest approach to a wall, min s<sub>i</sub>", Better::higher, false,
                    [](const Metrics& m) { return m.min_wall_distance; },
                    [](const Metrics& m) {
                      return fmt::format("{} <span class=\"at\">(step {}, robot {}, {})</span>",
                                         num(m.min_wall_distance), m.min_wall_step, m.min_wall_id,
                                         html_escape(m.min_wall_obstacle));
                    }});
    rows.push_back({"robot–wall collision steps (robot-steps with s<sub>i</sub> &lt; r)", Better::lower, true,
                    [](const Metrics& m) { return static_cast<double>(m.wall_collision_steps); },
                    [](const Metrics& m) { return fmt::format("{}", m.wall_collision_steps); }});
    rows.push_back({"robots ever in a robot–wall collision", Better::lower, true,
                    [](const Metrics& m) { return static_cast<double>(m.wall_collision_robots); },
                    [](const Metrics& m) { return fmt::format("{}", m.wall_collision_robots); }});
  }
  rows.push_back({"mean detour (path length / straight distance)", Better::lower, false,
                  [](const Metrics& m) { return m.detour_mean; },
                  [](const Metrics& m) { return format_number(m.detour_mean, 5); }});
  rows.push_back({"largest detour", Better::lower, false, [](const Metrics& m) { return m.detour_max; },
                  [](const Metrics& m) { return format_number(m.detour_max, 5); }});
  rows.push_back({"formation RMS error, final", Better::lower, false,
                  [](const Metrics& m) { return m.formation_rms_final; },
                  [](const Metrics& m) { return num(m.formation_rms_final); }});
  rows.push_back({"formation RMS error, largest", Better::lower, false,
                  [](const Metrics& m) { return m.formation_rms_max; },
                  [](const Metrics& m) { return num(m.formation_rms_max); }});
  if (walls)
    rows.push_back({"step when every robot is past the obstacles", Better::lower, false,
                    [](const Metrics& m) -> std::optional<double> {
                      if (!m.cleared_step) return std::nullopt;
                      return static_cast<double>(*m.cleared_step);
                    },
                    [](const Metrics& m) {
                      return m.cleared_step ? fmt::format("{}", *m.cleared_step)
                                            : std::string("not within the run");
                    }});
  rows.push_back({"tunable parameters", Better::lower, false,
                  [](const Metrics& m) { return static_cast<double>(m.tunable_parameters); },
                  [](const Metrics& m) { return fmt::format("{}", m.tunable_parameters); }});

  std::string out = "<table class=\"metrics\">\n<thead><tr><th scope=\"col\">metric</th>";
  for (const RunResult* r : runs)
    out += fmt::format("<th scope=\"col\" class=\"m-{0}\">{0}</th>", method_name(r->method));
  out += "</tr></thead>\n<tbody>\n";
  for (const MetricRow& row : rows) {
    // The best value, when the runs differ in this row; a tie marks nobody.
    std::optional<double> best;
    bool differ = false;
    for (const RunResult* r : runs) {
      const std::optional<double> v = row.value(r->metrics);
      if (!v) continue;
      if (best && *v != *best) differ = true;
      if (!best || (row.better == Better::higher ? *v > *best : *v < *best)) best = v;
    }
    out += fmt::format("<tr><th scope=\"row\">{}</th>", row.label);
    for (const RunResult* r : runs) {
      const std::optional<double> v = row.value(r->metrics);
      const bool is_best = row.better != Better::none && differ && v && *v == *best;
      const bool bad = row.collision && v && *v > 0;
      std::string cls = "num";
      if (is_best) cls += " better";
      if (bad) cls += " bad";
      out += fmt::format("<td class=\"{}\">{}{}</td>", cls, row.text(r->metrics),
                         is_best ? " <span class=\"mark\" title=\"better\">✓ better</span>" : "");
    }
    out += "</tr>\n";
  }
  out += "<tr><th scope=\"row\">simulation wall time (this machine)</th>";
  for (const RunResult* r : runs)
    out += fmt::format("<td class=\"num\">{} s</td>", format_number(r->seconds, 3));
  out += "</tr>\n</tbody>\n</table>\n";
  return out;
}

}  // namespace polywall::report
