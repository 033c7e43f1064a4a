#include "report/html_page.h"

#include <fmt/format.h>

#include <filesystem>

#include "report/contender_style.h"
#include "report/html_summary.h"
#include "report/html_tables.h"
#include "report/html_text.h"
#include "report/html_verdict.h"
#include "scenario/names.h"

namespace polywall::report {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: #222; line-height: 1.45;
       max-width: 1340px; margin: 0 auto; padding: 16px 24px 40px; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.35em; border-bottom: 2px solid #ddd; padding-bottom: 4px; margin-top: 2.2em; }
h3 { font-size: 1.1em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 8px 0 16px; }
th, td { border: 1px solid #ccc; padding: 4px 10px; text-align: left; vertical-align: top; }
thead th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.better { font-weight: bold; background: #e7f3ee; }
.mark { font-size: 0.85em; color: #00664a; }
td.bad, td.bad .mark { color: #c04a00; }
td.bad { font-weight: bold; background: #fdece3; }
.at { color: #666; font-weight: normal; font-size: 0.9em; }
.m-potential { color: #9a6400; }
.m-polygon_wall { color: #0072b2; }
.m-orca { color: #009e73; }
table.many td.num { white-space: normal; min-width: 7em; }
table.many tbody th { min-width: 13em; }
.c-0 { color: #0072b2; } .c-1 { color: #d55e00; } .c-2 { color: #009e73; } .c-3 { color: #cc79a7; }
.c-4 { color: #b07a00; } .c-5 { color: #3b8fc0; } .c-6 { color: #000; }
.tables { display: flex; flex-wrap: wrap; gap: 24px; align-items: flex-start; }
.verdict { border-left: 5px solid #0072b2; background: #f1f6fa; padding: 10px 14px; font-size: 1.05em; }
.pair { display: grid; grid-template-columns: repeat(2, minmax(0, 1fr)); gap: 16px; }
figure { margin: 0 0 14px; }
figure img, video { display: block; max-width: 100%; height: auto; border: 1px solid #e4e4e4; }
figcaption { font-size: 0.9em; color: #444; margin-top: 4px; }
.note { color: #c04a00; font-weight: bold; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 2px 12px; }
dl.facts dt { color: #555; } dl.facts dd { margin: 0; }
table.summary { font-size: 0.74em; }
table.summary th, table.summary td { padding: 2px 2px; }
table.summary tbody th { font-weight: normal; white-space: nowrap; }
table.summary tr.family > * { border-top: 3px solid #888; }
table.by-run tbody { border-top: 2px solid #888; } table.by-run tbody.family { border-top-width: 4px; }
table.by-run th[scope=rowgroup] { white-space: normal; } table.by-run a.thumbs { flex-wrap: wrap; width: 210px; }
a.thumbs { display: flex; gap: 3px; margin-top: 3px; }
a.thumbs img { border: 1px solid #e4e4e4; }
h2 .filter { font-size: 0.7em; font-weight: normal; color: #fff; background: #0072b2; padding: 1px 8px;
             border-radius: 3px; vertical-align: middle; }
.mx-wrap { overflow-x: auto; }
table.matrix { font-size: 0.78em; }
table.matrix th, table.matrix td { padding: 3px 6px; }
table.matrix thead th { text-align: center; }
table.matrix th.mx-level { text-align: right; font-weight: normal; color: #555; background: #fafafa; }
table.matrix tbody th, table.matrix tfoot th { white-space: nowrap; }
table.matrix .mx-edge { border-left: 3px solid #777; }
table.matrix td { min-width: 9em; }
.mx-free { background: #e3f4e9; color: #00603f; }
.mx-collided { background: #fde3d6; color: #a33a00; }
.mx-stalled { background: #fff1c9; color: #6e4d00; }
td.mx-collided.mx-stalled { background: linear-gradient(#fde3d6 60%, #fff1c9 60%); }
.mx-diverged, .mx-none { background: #eee; color: #666; }
.mx-closest { color: #555; font-size: 0.92em; }
.mx-behind { color: #6e4d00; }
.mx-legend span { padding: 0 4px; font-weight: bold; }
span.linked { position: relative; display: inline-block; max-width: 100%; } span.linked a { position: absolute; }
span.linked a:hover, span.linked a:focus { outline: 2px solid #e6007e; }
footer { margin-top: 3em; border-top: 1px solid #ddd; padding-top: 8px; color: #555; font-size: 0.9em; }
)";

std::string figures(const std::vector<Figure>& figs, bool side_by_side) {
  std::string out = side_by_side ? "<div class=\"pair\">\n" : "<div>\n";
  for (const Figure& f : figs) out += figure_html(f);
  return out + "</div>\n";
}

// Each method's strip stays beside the grid, folded away.
std::string folded_strips(const std::vector<Figure>& strips, const char* each) {
  if (strips.empty()) return "";
  return fmt::format("<details><summary>Each {}'s snapshots as one strip</summary>\n", each) +
         figures(strips, false) + "</details>\n";
}

// A scenario's contenders: each one's method and the stages it runs, and the ones the section leaves out.
std::string contenders_html(const ScenarioSection& s) {
  const Scenario& sc = *s.scenario;
  std::string out =
      "<h3>Contenders</h3>\n<table class=\"counts\">\n<thead><tr><th scope=\"col\">contender</th><th "
      "scope=\"col\">method</th><th scope=\"col\">collision law</th><th scope=\"col\">goal term</th><th "
      "scope=\"col\">safety filter</th></tr></thead>\n<tbody>\n";
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const RunResult& r = *s.runs[i];
    const Contender* c = find_contender(sc, r.contender);
    const ControlDef& control = c ? c->control : sc.control;
    if (c && !c->simulated()) {  // the user's own method: what polywall knows of it is its file
      const bool folder = c->source == ContenderSource::run;
      out += fmt::format(
          "<tr><th scope=\"row\" class=\"{}\">{}</th><td>your own: {} <code>{}</code></td><td "
          "colspan=\"2\">its own</td><td>{}</td></tr>\n",
          run_class(sc, r, i), html_escape(run_name(r)), folder ? "run folder" : "trajectory",
          html_escape(fs::path(c->path).filename().string()),
          r.metrics.has_safety ? "barrier (in the run)"
          : folder             ? "none"
                               : "not known");
      continue;
    }
    out += fmt::format(
        "<tr><th scope=\"row\" class=\"{}\">{}</th><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        run_class(sc, r, i), html_escape(run_name(r)), method_name(r.method),
        html_escape(collision_label(control.collision)),
        control.guidance.field == Guidance::harmonic ? "harmonic field" : "straight",
        safety_filter_name(control.safety.filter));
  }
  out += "</tbody>\n</table>\n";
  std::string own, traced, sampled;
  for (const RunResult* r : s.runs)
    if (const Contender* c = find_contender(sc, r->contender); c && !c->simulated()) {
      own += (own.empty() ? "" : ", ") + html_escape(run_name(*r));
      if (c->source == ContenderSource::trajectory)
        traced += (traced.empty() ? "" : ", ") + html_escape(run_name(*r));
      if (const int every = r->metrics.sampled_every; every > 1)
        sampled += fmt::format(
            " {}'s frames are {} steps apart: its closest pair and wall, collisions, formation error, "
            "detour (along straight segments), stuck and behind are measured at those frames only, and its "
            "curves hold each value for {} steps (docs/scenarios.md, \"Frames every S steps\").",
            html_escape(run_name(*r)), every, every);
    }
  if (!own.empty())
    out += fmt::format(
        "<p class=\"note\">Methods of your own, read from their files rather than simulated: {}. Their "
        "metrics, series and distances are measured as every run's are.{}{}</p>\n",
        own,
        traced.empty()
            ? ""
            : fmt::format(" A trajectory holds positions only, so for {} the filter's correction, "
                          "the pressure and the tunable parameters are absent: they need the run's "
                          "inputs.",
                          traced),
        sampled);
  if (!s.hidden.empty()) {
    std::string hidden, shown;
    for (const std::string& h : s.hidden) hidden += (hidden.empty() ? "" : ", ") + h;
    for (const RunResult* r : s.runs) shown += (shown.empty() ? "" : ",") + run_name(*r);
    out += fmt::format(
        "<p class=\"note\">Showing {} of the scenario's {} contenders; not shown: {}. Pick the ones to show "
        "with <code>polywall report --contenders {}</code> (names separated by commas, at most {}).</p>\n",
        s.runs.size(), s.runs.size() + s.hidden.size(), html_escape(hidden), html_escape(shown),
        kMaxContendersShown);
  }
  return out;
}

std::string section(const ScenarioSection& s, size_t index) {
  const Scenario& sc = *s.scenario;
  // A filtered scenario says so where a reader lands: its runs are not the paper's step.
  const std::string filter = sc.control.safety.filter == SafetyFilter::none
                                 ? ""
                                 : fmt::format(" <span class=\"filter\">with the {} safety filter</span>",
                                               safety_filter_name(sc.control.safety.filter));
  std::string out = fmt::format("<section id=\"{}\">\n<h2>{}{}</h2>\n", section_anchor(index),
                                html_escape(sc.name), filter);
  if (!sc.description.empty())
    out += fmt::format("<p class=\"description\">{}</p>\n", html_escape(sc.description));
  out += "<dl class=\"facts\">\n";
  out +=
      fmt::format("<dt>robots N</dt><dd>{} ({} × {})</dd>\n", sc.swarm.count(), sc.swarm.rows, sc.swarm.cols);
  const int steps = s.runs.empty() ? sc.steps : s.runs.front()->steps;
  out += fmt::format("<dt>steps</dt><dd>{}</dd>\n", steps);
  std::string times;
  for (const RunResult* r : s.runs)
    times += fmt::format("{}{} {} s", times.empty() ? "" : ", ", html_escape(run_name(*r)),
                         format_number(r->seconds, 3));
  const bool named = sc.named_contenders;
  const bool pair = paper_pair(s.runs);
  out += fmt::format("<dt>run time</dt><dd>{}</dd>\n", times);
  out += fmt::format("<dt>scenario file</dt><dd>{}</dd>\n", html_escape(sc.source));
  if (!sc.hash.empty())
    out += fmt::format("<dt>scenario hash</dt><dd><code>{}</code></dd>\n", html_escape(sc.hash));
  out += "</dl>\n";

  out += fmt::format("<p class=\"verdict\"><strong>Verdict.</strong> {}</p>\n",
                     html_escape(verdict(s.runs, !sc.obstacles.empty())));
  for (const std::string& n : s.notes) out += fmt::format("<p class=\"note\">{}</p>\n", html_escape(n));

  out += "<div class=\"tables\">\n<div>\n<h3>Metrics</h3>\n" + metrics_table(sc, s.runs) + "</div>\n";
  out += "<div>\n<h3>Parameters (the paper's Tables 1 and 2)</h3>\n" + parameter_table(sc);
  out += "<h3>Method-specific parameters</h3>\n" + method_parameter_table(sc, s.runs) + "</div>\n</div>\n";
  if (named) out += contenders_html(s);

  if (!s.grid.empty()) {
    out += "<h3>Snapshots (Fig. 6)</h3>\n" + figures(s.grid, false) +
           folded_strips(s.strips, named ? "contender" : "method");
  } else if (!s.strips.empty()) {
    out += "<h3>Snapshots (Fig. 6)</h3>\n" + figures(s.strips, false);
  }
  if (!s.pressure_strips.empty())
    out += "<h3>Pressure between robots (MPS)</h3>\n" + figures(s.pressure_strips, false);
  if (!s.correction_strips.empty())
    out += "<h3>What the safety filter corrected</h3>\n" + figures(s.correction_strips, false);
  if (!s.overlays.empty()) out += "<h3>Trajectories</h3>\n" + figures(s.overlays, true);
  if (!s.overlay_zoom.empty()) out += figures(s.overlay_zoom, false);
  if (!s.player_html.empty()) out += "<h3>Player</h3>\n" + s.player_html;
  if (!s.distances.empty()) {
    out += "<h3>Relative distances of the tracked robots (Figs. 7, 9, 10)</h3>\n";
    for (const std::vector<Figure>& row : s.distances) out += figures(row, true);
  }
  if (!s.comparisons.empty())
    out += fmt::format("<h3>{} compared</h3>\n", named  ? "The contenders"
                                                 : pair ? "Both methods"
                                                        : "The methods") +
           figures(s.comparisons, true);
  if (!s.video_href.empty())
    out += fmt::format(
        "<h3>Video, {} side by side</h3>\n<video controls preload=\"metadata\" "
        "width=\"{}\" height=\"{}\" src=\"{}\"></video>\n",
        named  ? "the contenders"
        : pair ? "both methods"
               : "the methods",
        s.video_width, s.video_height, html_escape(s.video_href));
  return out + "</section>\n";
}

}  // namespace

std::string figure_html(const Figure& f) {
  std::string svg =
      f.svg_href.empty() ? "" : fmt::format(" (<a href=\"{}\">SVG</a>)", html_escape(f.svg_href));
  std::string img = fmt::format("<img src=\"{}\" alt=\"{}\" width=\"{}\" height=\"{}\">", html_escape(f.src),
                                html_escape(f.alt), f.width, f.height);
  // A file image opens full size on a click, for figures shown shrunk side by side. (Browsers refuse to
  // open data: URLs as pages, so inlined images get no link.)
  if (!f.links.empty()) {
    std::string cells;
    for (const FigureLink& l : f.links)
      cells += fmt::format(
          "<a href=\"{}\" title=\"{}\" style=\"left:{:.3f}%;top:{:.3f}%;width:{:.3f}%;height:{:.3f}%\"></a>",
          html_escape(l.href), html_escape(l.title), 100 * l.x, 100 * l.y, 100 * l.w, 100 * l.h);
    img = fmt::format("<span class=\"linked\">{}{}</span>", img, cells);
  } else if (f.src.rfind("data:", 0) != 0) {
    img = fmt::format("<a href=\"{}\">{}</a>", html_escape(f.src), img);
  }
  return fmt::format("<figure>{}<figcaption>{}{}</figcaption></figure>\n", img, html_escape(f.caption), svg);
}

std::string html_page(const std::vector<ScenarioSection>& sections, const PhaseTimes& t,
                      const std::vector<RawSection>& more, const std::string& scripts) {
  bool named = false, pairs = true;
  for (const ScenarioSection& s : sections) {
    named = named || s.scenario->named_contenders;
    pairs = pairs && paper_pair(s.runs);
  }
  const char* title = named   ? "polywall report: contenders compared"
                      : pairs ? "polywall report: potential vs polygon_wall"
                              : "polywall report: the methods compared";
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>{}</title>\n<style>",
      title);
  out += kStyle;
  out += fmt::format("</style>\n</head>\n<body>\n<header>\n<h1>{}</h1>\n", title);
  out += fmt::format(
      "<p>Shibahara &amp; Sawada, “Polygonal Obstacle Avoidance Method for Swarm Robots via Fluid Dynamics”: "
      "the potential method (eq. 25) and the polygon-wall method (eq. 26){} run on the same scenarios.</p>\n",
      pairs ? "" : ", with what each scenario sets beside them (ORCA, contenders),");
  out += "<nav><ul>\n";
  for (size_t i = 0; i < sections.size(); ++i)
    out += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", section_anchor(i),
                       html_escape(sections[i].scenario->name));
  for (const RawSection& m : more)
    out += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", html_escape(m.id), html_escape(m.title));
  out += "</ul></nav>\n</header>\n<main>\n";
  if (sections.size() > 1)
    // Scrolled on its own when wider than the page (the filter's columns on a narrow window).
    out += "<section id=\"summary\">\n<h2>Summary across scenarios</h2>\n<div class=\"mx-wrap\">" +
           summary_table(sections) + "</div>\n<p>" +
           std::string(named   ? "Each contender in its own row"
                       : pairs ? "Each method in its own column"
                               : "Each method in its own row") +
           "; red: collisions, stuck robots or robots behind; ✓: the "
           "better value. "
           "\"never\": some robot was not past the obstacles by the last step. A row's pictures lead to its "
           "section. The same figures are in <a href=\"report.json\">report.json</a>.</p>\n</section>\n";
  for (size_t i = 0; i < sections.size(); ++i) out += section(sections[i], i);
  for (const RawSection& m : more) out += m.html;
  out += "</main>\n<footer>\n";
  out += fmt::format(
      "<p>Phase times: simulate {} s, render {} s, plot {} s, encode {} s, write {} s "
      "(writing this page itself not included).</p>\n",
      format_number(t.simulate, 3), format_number(t.render, 3), format_number(t.plot, 3),
      format_number(t.encode, 3), format_number(t.write, 3));
  out += "<p>Made by polywall report; every number above comes from the simulation's metrics.</p>\n";
  out += "</footer>\n" + scripts + "</body>\n</html>\n";
  return out;
}

}  // namespace polywall::report
