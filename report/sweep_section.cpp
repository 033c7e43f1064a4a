#include "report/sweep_section.h"

#include <fmt/format.h>

#include <cmath>

#include "report/html_text.h"
#include "report/plot_draw.h"
#include "report/sweep_figures.h"
#include "report/sweep_matrix.h"
#include "report/sweep_players.h"
#include "report/sweep_summary.h"

namespace polywall::report {
namespace {

std::string percent(double f) { return format_number(100 * f, 3) + "%"; }

std::string axes_list(const SweepStudy& s) {
  std::string out;
  for (const SweepAxis& a : s.axes)
    out +=
        fmt::format("{}<code>{}</code> ({})", out.empty() ? "" : ", ", html_escape(a.path), a.values.size());
  return out;
}

std::string headline_row(const StudySummary& s) {
  const SweepStudy& st = *s.study;
  std::string best = "none collision-free";
  if (s.best)
    best = fmt::format("{}; mean detour {}", html_escape(cell_text(st, *s.best)),
                       format_number(s.best->get(kColDetourMean), 5));
  const char* m = method_name(st.method);
  return fmt::format(
      "<tr><th scope=\"row\">{}</th><td class=\"m-{}\">{}</td><td>{}</td><td>{}</td><td class=\"num\">{}</td>"
      "<td class=\"num\">{}</td><td class=\"num\">{} ({})</td><td class=\"num\">{} "
      "({})</td><td>{}</td></tr>\n",
      html_escape(st.name), m, html_escape(st.label()), html_escape(st.scenario), axes_list(st),
      s.rows.size(), s.diverged, percent(s.free_fraction()), s.collision_free,
      percent(s.near_best_fraction()), s.near_best, best);
}

// What a study with more than two varying axes needs before it can be drawn.
std::string fix_axes_note(const SweepStudy& s, const std::vector<size_t>& varying) {
  std::string rest;
  for (size_t i = 2; i < varying.size(); ++i)
    rest += fmt::format("{}<code>{}</code>", rest.empty() ? "" : ", ", html_escape(s.axes[varying[i]].path));
  return fmt::format(
      "<p class=\"note\">Study {} varies {} axes; a map shows two. Fix {} (give it a single value in the "
      "sweep "
      "file, or split the study into one per value) to get its heat maps; its runs are in the headline table "
      "above and in results.csv.</p>\n",
      html_escape(s.name), varying.size(), rest);
}

using RunPlayers = std::map<std::string, std::string>;  // run id -> its player page (sweep_players.h)

// Each cell of a heat map whose run kept its trajectory leads to that run's player.
std::vector<FigureLink> cell_links(const StudySummary& s, const HeatmapSpec& spec,
                                   const RunPlayers& players) {
  std::vector<FigureLink> out;
  const std::vector<size_t> axes = varying_axes(*s.study);
  const HeatmapCells cells = heatmap_cells(spec);
  const double nx = double(spec.x.labels.size()), ny = double(spec.y.labels.size());
  for (const SweepRow* r : s.rows) {
    auto it = players.find(r->run_id);
    if (it == players.end()) continue;
    const double ix = double(r->cell[axes[0]]), iy = double(r->cell[axes[1]]);
    out.push_back({(cells.x + ix * cells.w / nx) / spec.width,
                   (cells.y + (ny - 1 - iy) * cells.h / ny) / spec.height, cells.w / nx / spec.width,
                   cells.h / ny / spec.height, it->second,
                   fmt::format("run {}: open its player", r->run_id)});
  }
  return out;
}

Figure draw_figure(const StudySummary& s, const SweepMetric& metric, double lo, double hi, AssetStore& store,
                   const std::string& stem, PhaseTimes& t, const std::vector<StudySummary>& all,
                   const RunPlayers& players) {
  std::vector<FigureLink> links;
  const std::vector<size_t> varying = varying_axes(*s.study);
  const std::string base = stem + "-" + safe_file_name(s.study->name);
  auto t0 = Clock::now();
  std::string png, svg, name, title;
  double w = 0, h = 0;
  if (varying.size() == 2) {
    const HeatmapSpec spec = study_heatmap(s, metric, lo, hi);
    png = heatmap_png(spec);
    svg = heatmap_svg(spec);
    name = base + "-heatmap-" + metric.file;
    title = spec.title, w = spec.width, h = spec.height;
    links = cell_links(s, spec, players);
  } else {
    const PlotSpec spec = study_line_plot(s, metric, lo, hi, reference_lines(s, all, metric));
    png = plot_png(spec);
    svg = plot_svg(spec);
    name = base + "-line-" + metric.file;
    title = spec.title, w = spec.width, h = spec.height;
  }
  t.plot += since(t0);
  const double written = store.write_seconds();
  Figure f = add_figure(store, name, png, svg, w, h);
  t.write += store.write_seconds() - written;
  f.alt = title;
  f.links = std::move(links);
  // The axes show the parameters' symbols; the caption names the sweep file's paths they stand for.
  const std::vector<SweepAxis>& axes = s.study->axes;
  f.caption = varying.size() == 2
                  ? fmt::format(
                        "Each cell is one run. Crossed: a collision (robot-robot or robot-wall); grey: "
                        "diverged; ringed: the base scenario's values. Across: {}; up: {}.",
                        axes[varying[0]].path, axes[varying[1]].path)
                  : fmt::format(
                        "Each dot is one run; a cross marks a collision (robot-robot or robot-wall), a "
                        "gap a diverged run. Along x: {}.",
                        axes[varying[0]].path);
  return f;
}

// A categorical study is a cell of the matrix, not a figure of its own.
bool drawable(const SweepStudy& s) {
  const size_t n = varying_axes(s).size();
  return (n == 1 || n == 2) && !categorical(s);
}

// Figures drawn so far of how many, for the progress callback.
struct FigureCount {
  long long done = 0, total = 0;
  const SweepProgress& report;
  void add(long long n) {
    done += n;
    if (report) report(done, total);
  }
};

// The figures of one or two compared studies, a row per metric, and the notes of studies that get none.
std::string compared_figures(const std::vector<const StudySummary*>& group, AssetStore& store,
                             const std::string& stem, PhaseTimes& t, FigureCount& count,
                             const std::vector<StudySummary>& all, const RunPlayers& players) {
  std::string out;
  std::vector<const StudySummary*> drawn;
  for (const StudySummary* s : group) {
    const std::vector<size_t> v = varying_axes(*s->study);
    if (drawable(*s->study))
      drawn.push_back(s);
    else if (v.size() > 2)
      out += fix_axes_note(*s->study, v);
    else
      out += fmt::format(
          "<p class=\"note\">Study {} has a single run: nothing to map (the line plots of its scenario's "
          "other studies draw it as a dashed reference line).</p>\n",
          html_escape(s->study->name));
  }
  if (drawn.empty()) return out;
  for (const SweepMetric& m : kSweepMetrics) {
    const auto [lo, hi] = metric_range(drawn, m);
    bool any = false;
    for (const StudySummary* s : drawn)
      for (const SweepRow* r : s->rows) any = any || std::isfinite(r->get(m.column));
    if (!any) {
      out += fmt::format("<p>{}: no run has a value (no obstacles?).</p>\n", metric_text(m));
      count.add(static_cast<long long>(drawn.size()));
      continue;
    }
    out += "<div class=\"pair\">\n";
    for (const StudySummary* s : drawn) {
      out += figure_html(draw_figure(*s, m, lo, hi, store, stem, t, all, players));
      count.add(1);
    }
    out += "</div>\n";
  }
  if (drawn.size() == 2) out += "<p>The two figures of a row share one colour scale (or y range).</p>\n";
  return out;
}

}  // namespace

std::string sweep_headline_table(const SweepData& sweep) {
  bool contenders = false;
  for (const SweepStudy& s : sweep.studies) contenders = contenders || !s.of_method();
  std::string out = fmt::format(
      "<table class=\"sweep-headline\">\n<thead><tr><th scope=\"col\">study</th><th scope=\"col\">{}</th>"
      "<th scope=\"col\">scenario</th><th scope=\"col\">axes (values)</th><th scope=\"col\">runs</th>"
      "<th scope=\"col\">diverged</th><th scope=\"col\">collision-free</th>"
      "<th scope=\"col\">collision-free, mean detour within 1% of the best</th>"
      "<th scope=\"col\">best run (collision-free, least mean detour)</th></tr></thead>\n<tbody>\n",
      contenders ? "method or contender" : "method");
  for (const SweepStudy& s : sweep.studies) out += headline_row(summarise(sweep, s));
  return out + "</tbody>\n</table>\n";
}

RawSection sweep_section(const SweepData& sweep, AssetStore& store, const std::string& id, PhaseTimes& t,
                         const SweepProgress& progress) {
  RawSection sec;
  sec.id = id;
  sec.title = "Robustness: " + sweep.name;
  std::string& out = sec.html;
  out = fmt::format("<section id=\"{}\">\n<h2>Robustness: {}</h2>\n", id, html_escape(sweep.name));
  if (!sweep.description.empty())
    out += fmt::format("<p class=\"description\">{}</p>\n", html_escape(sweep.description));
  size_t diverged = 0;
  for (const SweepRow& r : sweep.rows) diverged += r.diverged;
  out += fmt::format(
      "<dl class=\"facts\">\n<dt>sweep folder</dt><dd>{}</dd>\n<dt>runs</dt><dd>{} in {} studies, {} "
      "diverged</dd>\n</dl>\n",
      html_escape(sweep.dir), sweep.rows.size(), sweep.studies.size(), diverged);

  std::vector<StudySummary> sums;
  for (const SweepStudy& s : sweep.studies) sums.push_back(summarise(sweep, s));
  const auto pairs = pair_studies(sweep.studies);
  for (const auto& [a, b] : pairs)
    if (b != kNoStudy && !categorical(sweep.studies[a]) && !categorical(sweep.studies[b]))
      out += fmt::format("<p class=\"verdict\"><strong>Easier to design?</strong> {}</p>\n",
                         html_escape(comparison_sentence(sums[a], sums[b])));
  out +=
      "<p>A run is collision-free when no two robots come closer than 2r and no robot closer than r to a "
      "wall. The fractions depend on the ranges the sweep file gives each axis: they compare methods fairly "
      "when both grids span like factors around the base values.</p>\n";
  // The matrix first: it is the one picture of a categorical sweep, and the headline's row per study
  // would push it a page down.
  for (const SweepMatrix& whole : sweep_matrices(sweep))
    for (const SweepMatrix& m : readable_slices(whole)) {
      std::string title;
      for (const std::string& a : m.axes) title += fmt::format(" &times; <code>{}</code>", html_escape(a));
      if (!m.slice.empty()) title += fmt::format(": <code>{}</code>", html_escape(m.slice));
      out += fmt::format("<h3>Matrix: scenario &times; {}{}</h3>\n", m.by_contender ? "contender" : "method",
                         title) +
             sweep_matrix_html(m);
    }
  out += "<h3>Headline</h3>\n" + sweep_headline_table(sweep);

  const std::string stem = safe_file_name(sweep.name);
  std::string player_notes;
  const RunPlayers players = add_run_players(sweep, store, id + "-" + stem, t, player_notes);
  out += player_notes;
  if (!players.empty()) {
    out += fmt::format(
        "<details><summary>{} runs kept their trajectories: a player each (a heat map's cell opens its run's)"
        "</summary>\n<p>",
        players.size());
    for (const auto& [run, href] : players)
      out += fmt::format("<a href=\"{}\">{}</a> ", html_escape(href), html_escape(run));
    out += "</p>\n</details>\n";
  }
  FigureCount count{0, 0, progress};
  for (const SweepStudy& st : sweep.studies)
    count.total += drawable(st) ? static_cast<long long>(std::size(kSweepMetrics)) : 0;
  for (const auto& [a, b] : pairs) {
    if (categorical(sweep.studies[a]) && (b == kNoStudy || categorical(sweep.studies[b]))) continue;
    std::vector<const StudySummary*> group = {&sums[a]};
    std::string title = html_escape(sweep.studies[a].name);
    if (b != kNoStudy) {
      group.push_back(&sums[b]);
      title += " and " + html_escape(sweep.studies[b].name);
    }
    out += fmt::format("<h3>{}: {}</h3>\n", html_escape(sweep.studies[a].scenario), title);
    out += compared_figures(group, store, stem, t, count, sums, players);
  }
  return sec;
}

}  // namespace polywall::report
