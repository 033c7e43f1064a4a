#include "report/html_tables.h"

#include <fmt/format.h>

#include <algorithm>

#include <cmath>
#include <span>

#include "report/contender_style.h"
#include "report/html_text.h"
#include "scenario/names.h"
#include "sim/metrics_table.h"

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
  // What every method of the scenario uses: "both" for the paper's two.
  const std::string all = sc.methods().size() == 2 ? "both" : "every method";
  std::string out =
      "<table class=\"params\">\n<thead><tr><th scope=\"col\">parameter</th><th scope=\"col\">value</th>"
      "<th scope=\"col\">used by</th></tr></thead>\n<tbody>\n";
  row(out, "N, m, n", fmt::format("{}, {}, {}", s.count(), s.rows, s.cols), all);
  row(out, "d*", num(s.spacing), all);
  row(out, "ε, α, S", fmt::format("{}, {}, {}", num(c.epsilon), num(c.alpha), num(c.sensor_range)), all);
  row(out, "x<sub>g</sub>", num(c.x_goal), all);
  if (c.collision.law == CollisionLaw::gaussian) {
    row(out, "k<sub>g</sub>, k<sub>c</sub>, σ<sub>c</sub>",
        fmt::format("{}, {}, {}", num(c.k_g), num(c.k_c), num(c.sigma_c)), all);
  } else {  // docs/model.md's extension: the pressure replaces u_c, whose gains are not used
    const CollisionDef& m = c.collision;
    row(out, "k<sub>g</sub>", num(c.k_g), all);
    row(out, "robot–robot collision law", html_escape(collision_label(m)), all);
    row(out, "r<sub>e</sub>, β, γ (relaxation)",
        fmt::format("{}, {}, {}", num(m.r_e), num(m.beta), num(m.relaxation)), all);
  }
  if (c.safety.filter != SafetyFilter::none) {  // docs/model.md's extension, after every other term
    const SafetyDef& f = c.safety;
    row(out, "safety filter", safety_filter_name(f.filter), all);
    row(out, "γ, pair and wall margins, pair and wall ranges, max step",
        fmt::format("{}, {}, {}, {}, {}, {}", num(f.gamma), num(f.pair_margin), num(f.wall_margin),
                    num(f.pair_range), num(f.wall_range), num(f.max_step)),
        all);
  }
  row(out, "a<sub>ij</sub> weights", c.weights == Weights::exponential ? "exponential" : "binary", all);
  row(out, "start (front x, bottom y)", fmt::format("{}, {}", num(s.front_x), num(s.bottom_y)), all);
  row(out, "steps K", fmt::format("{}", sc.steps), all);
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
    row(out, "obstacles", join(names), all);
    row(out, syms, join(centres), "potential");
    row(out, radii, join(sizes), "R: potential; r: " + all);
  } else {
    row(out, "r", num(s.robot_radius), all);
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
  if (sc.orca) {  // docs/model.md, "Extension: ORCA", "Parameters"
    const OrcaDef& o = *sc.orca;
    row(out, "τ, τ<sub>o</sub>, neighbour distance, most neighbours, max speed, ORCA radius",
        fmt::format("{}, {}, {}, {}, {}, {}", num(o.time_horizon), num(o.time_horizon_obst),
                    num(o.neighbor_dist), o.max_neighbors, num(o.max_speed), num(o.radius)),
        "orca");
  }
  out += "</tbody>\n</table>\n";
  return out;
}

namespace {

using Runs = std::vector<const RunResult*>;

// A metric applies to a run when it does to the run's own scenario (a contender may run the filter or the
// pressure where the scenario's control does not); a row is shown when it applies to any run.
bool applies_to_run(const MetricDef& def, const Scenario& sc, const RunResult& r) {
  if (!sc.named_contenders) return metric_applies(def, sc);
  const Contender* c = find_contender(sc, r.contender);
  return c && metric_applies(def, contender_scenario(sc, *c));
}

bool applies_to_any(const MetricDef& def, const Scenario& sc, const Runs& runs) {
  return std::any_of(runs.begin(), runs.end(),
                     [&](const RunResult* r) { return applies_to_run(def, sc, *r); });
}

// "pw-safe (polygon_wall)": a contender's name with its method where they differ.
std::string run_label(const Scenario& sc, const RunResult& r) {
  const std::string name = run_name(r);
  if (const Contender* c = find_contender(sc, r.contender); c && !c->simulated())
    return fmt::format("{} (your own)", name);
  return name == method_name(r.method) ? name : fmt::format("{} ({})", name, method_name(r.method));
}

}  // namespace

std::string method_parameter_table(const Scenario& sc, const std::vector<const RunResult*>& runs) {
  std::string out =
      "<table class=\"counts\">\n<thead><tr><th scope=\"col\">method</th><th scope=\"col\">its own "
      "parameters</th><th scope=\"col\">tunable parameters</th></tr></thead>\n<tbody>\n";
  for (const RunResult* const& r : runs) {
    std::string own;
    const Contender* contender = find_contender(sc, r->contender);
    if (r->method == Method::potential && sc.potential && !(contender && !contender->simulated())) {
      const PotentialDef& p = *sc.potential;
      own = fmt::format(
          "k<sub>o</sub> = {}, σ<sub>o</sub> = {}, k<sub>σ</sub> = {}, k<sub>θ</sub> = {}, "
          "θ<sub>s</sub> = {}; per obstacle p<sub>o</sub> and R",
          num(p.k_o), num(p.sigma_o), num(p.k_sigma), num(p.k_theta), num(p.theta_s));
    } else if (const Contender* c = find_contender(sc, r->contender); c && !c->simulated()) {
      own = "your own method: polywall does not count its parameters";
    } else if (r->method == Method::polygon_wall && sc.polygon_wall) {
      own = fmt::format("k<sub>w</sub> = {}, H = {}; obstacles by their vertices", num(sc.polygon_wall->k_w),
                        num(sc.polygon_wall->H));
    } else if (r->method == Method::orca && sc.orca) {
      const OrcaDef& o = *sc.orca;
      own = fmt::format(
          "τ = {}, τ<sub>o</sub> = {}, neighbour distance {}, at most {} neighbours, max speed {}, "
          "radius {}; obstacles by their vertices",
          num(o.time_horizon), num(o.time_horizon_obst), num(o.neighbor_dist), o.max_neighbors,
          num(o.max_speed), num(o.radius));
    }
    out += fmt::format(
        "<tr><th scope=\"row\" class=\"{0}\">{1}</th><td>{2}</td><td class=\"num\">{3}</td></tr>\n",
        run_class(sc, *r, static_cast<size_t>(&r - runs.data())), html_escape(run_label(sc, *r)), own,
        r->metrics.tunable_parameters > 0 ? std::to_string(r->metrics.tunable_parameters) : "—");
  }
  out += "</tbody>\n</table>\n";
  return out;
}

std::optional<double> best_value(const MetricDef& def, const std::vector<const RunResult*>& runs) {
  std::optional<double> best;
  bool differ = false;
  for (const RunResult* r : runs) {
    const std::optional<double> v = metric_number(metric_value(def, r->metrics));
    if (!v) continue;
    if (best && *v != *best) differ = true;
    if (!best || (def.better == Better::higher ? *v > *best : *v < *best)) best = v;
  }
  return differ && def.better != Better::none ? best : std::nullopt;
}

namespace {

using Runs = std::vector<const RunResult*>;

// A value as a table cell shows it: ids with an en dash, text escaped.
std::string cell_text(const MetricDef& def, const MetricValue& v) {
  if (const auto* ids = std::get_if<std::array<int, 2>>(&v))
    return fmt::format("{}–{}", (*ids)[0], (*ids)[1]);
  return html_escape(format_metric(def, v));
}

// The details that follow `measure` in the table (where and when it happened), as "(step 12, robots 3–4)".
std::string details_text(std::span<const MetricDef> table, size_t measure, const Metrics& m) {
  std::string parts;
  for (size_t i = measure + 1; i < table.size() && table[i].role == MetricRole::detail; ++i) {
    const MetricValue v = metric_value(table[i], m);
    if (std::holds_alternative<std::monostate>(v)) continue;
    // No robot behind: an empty list of ids says nothing.
    if (const auto* ids = std::get_if<std::vector<int>>(&v); ids && ids->empty()) continue;
    const std::string text = cell_text(table[i], v);
    parts += (parts.empty() ? "" : ", ") +
             (table[i].label.empty() ? text : fmt::format("{} {}", table[i].label, text));
  }
  return parts.empty() ? "" : fmt::format(" <span class=\"at\">({})</span>", parts);
}

std::string metric_row(const Scenario& sc, std::span<const MetricDef> table, size_t i, const Runs& runs) {
  const MetricDef& def = table[i];
  const std::optional<double> best = best_value(def, runs);
  std::string out = fmt::format("<tr><th scope=\"row\">{}</th>", def.label);
  for (const RunResult* r : runs) {
    if (!applies_to_run(def, sc, *r)) {  // a stage this contender does not run: nothing to say
      out += "<td class=\"num\"></td>";
      continue;
    }
    const MetricValue value = metric_value(def, r->metrics);
    const std::optional<double> v = metric_number(value);
    const bool is_best = best && v && *v == *best;
    const bool bad = def.role == MetricRole::collision && v && *v > 0;
    std::string cls = "num";
    if (is_best) cls += " better";
    if (bad) cls += " bad";
    out += fmt::format("<td class=\"{}\">{}{}{}</td>", cls, cell_text(def, value),
                       details_text(table, i, r->metrics),
                       is_best ? " <span class=\"mark\" title=\"better\">✓ better</span>" : "");
  }
  return out + "</tr>\n";
}

std::string wall_time_row(const Runs& runs) {
  std::string out = "<tr><th scope=\"row\">simulation wall time (this machine)</th>";
  for (const RunResult* r : runs)
    out += fmt::format("<td class=\"num\">{} s</td>", format_number(r->seconds, 3));
  return out + "</tr>\n";
}

}  // namespace

std::string metrics_table(const Scenario& sc, const Runs& runs) {
  // Past two columns a cell's details wrap, so six contenders still fit the page.
  std::string out = fmt::format("<table class=\"metrics{}\">\n<thead><tr><th scope=\"col\">metric</th>",
                                runs.size() > 2 ? " many" : "");
  for (size_t k = 0; k < runs.size(); ++k)
    out += fmt::format("<th scope=\"col\" class=\"{}\">{}</th>", run_class(sc, *runs[k], k),
                       html_escape(run_name(*runs[k])));
  out += "</tr></thead>\n<tbody>\n";
  const std::span<const MetricDef> table = metric_defs();
  for (size_t i = 0; i < table.size(); ++i)
    if (table[i].role != MetricRole::detail && applies_to_any(table[i], sc, runs))
      out += metric_row(sc, table, i, runs);
  return out + wall_time_row(runs) + "</tbody>\n</table>\n";
}

}  // namespace polywall::report
