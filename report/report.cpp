#include "report/report.h"

#include <fmt/format.h>

#include <algorithm>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>

#include "render/render.h"
#include "report/html_assets.h"
#include "report/html_summary.h"
#include "report/player_data.h"
#include "report/plot_compare.h"
#include "report/plot_distance.h"
#include "report/plot_draw.h"
#include "report/render_figures.h"
#include "report/sweep_data.h"
#include "report/sweep_section.h"
#include "scenario/text.h"
#include "sim/run.h"
#include "store/output_file.h"
#include "store/store.h"

namespace polywall::report {
namespace {

// Renderer images: 1280 x 720 px, shown at half size beside each other and full size for the video.
constexpr int kRenderWidth = 1280;
constexpr int kRenderHeight = 720;

// Keeping every 5th step is plenty for paths and video at a fifth of the memory; snapshots must land
// on kept steps (store::save_every_for).
constexpr int kSaveEveryAtMost = 5;

// Draws a plot as 2x PNG and as SVG, both under assets/, and returns the figure showing it.
Figure plot_figure(AssetStore& store, const std::string& name, const PlotSpec& spec,
                   const std::string& caption, PhaseTimes& t) {
  auto t0 = Clock::now();
  const std::string png = plot_png(spec);
  const std::string svg = plot_svg(spec);
  t.plot += since(t0);
  const double written = store.write_seconds();
  Figure f = add_figure(store, name, png, svg, spec.width, spec.height);
  t.write += store.write_seconds() - written;
  f.alt = spec.title;
  f.caption = caption;
  return f;
}

void add_plots(ScenarioSection& s, AssetStore& store, const std::string& stem, PhaseTimes& t) {
  const Scenario& sc = *s.scenario;
  const size_t tracked = s.runs.empty() ? 0 : s.runs.front()->tracked.size();
  for (size_t j = 0; j < tracked; ++j) {
    std::vector<Figure> row;
    for (const RunResult* run : s.runs) {
      std::vector<const TrackedSeries*> others;
      for (const RunResult* o : s.runs)
        if (o != run) others.push_back(&o->tracked[j]);
      const TrackedSeries& ts = run->tracked[j];
      const std::string m = run_name(*run);
      row.push_back(plot_figure(
          store, fmt::format("{}-distance-{}-{}", stem, ts.id, m), distance_plot(sc, m, ts, others),
          fmt::format("{}: robot {}'s distance to each neighbour and its signed distance "
                      "to the nearest wall; dashed: collision distances.",
                      m, ts.id),
          t));
    }
    s.distances.push_back(std::move(row));
  }
  s.comparisons.push_back(plot_figure(store, stem + "-compare-min_pair", min_pair_plot(sc, s.runs),
                                      "The closest pair of robots in the whole swarm at each step.", t));
  if (!sc.obstacles.empty())
    s.comparisons.push_back(plot_figure(store, stem + "-compare-min_wall", min_wall_plot(sc, s.runs),
                                        "The robot closest to any wall at each step (signed distance).", t));
  s.comparisons.push_back(plot_figure(store, stem + "-compare-formation_rms", formation_plot(sc, s.runs),
                                      "How far the swarm is from its lattice formation at each step.", t));
}

// The scenario's variants in the in-page player; a run without its trajectory leaves a note instead.
void add_section_player(ScenarioSection& s, AssetStore& store, const std::string& stem,
                        const std::string& element, PhaseTimes& t) {
  PlayerInput in;
  in.name = s.scenario->name;
  in.element = element;
  in.scenario = s.scenario;
  for (const RunResult* r : s.runs) in.variants.emplace_back(run_name(*r), r);
  if (in.variants.empty()) return;
  auto t0 = Clock::now();
  try {
    s.player_html = add_player(store, stem, in);
  } catch (const InputError& e) {
    s.notes.push_back(std::string("No player: ") + e.what());
  }
  t.write += since(t0);
}

// The contenders a section shows: those options.contenders names, or the scenario's first
// kMaxContendersShown (the page names the ones it leaves out).
std::vector<Contender> shown_contenders(const Scenario& sc, const ReportOptions& options) {
  std::vector<Contender> out;
  for (const std::string& name : options.contenders)
    if (const Contender* c = find_contender(sc, name)) out.push_back(*c);
  if (!options.contenders.empty() && !out.empty()) return out;
  for (const Contender& c : sc.contenders)
    if (out.size() < kMaxContendersShown) out.push_back(c);
  return out;
}

}  // namespace

ReportSummary build_report(const std::vector<Scenario>& scenarios, const ReportOptions& options) {
  ReportSummary summary;
  PhaseTimes& t = summary.times;
  // Sweep folders are read first: a bad one fails before any minute is spent simulating.
  std::vector<SweepData> sweeps;
  for (const std::string& dir : options.sweep_dirs) sweeps.push_back(load_sweep(dir));
  AssetStore store(options.out_dir, options.self_contained);

  // Before any work, as `polywall run` does: every run to simulate must fit in memory (reused runs are
  // read from their files).
  for (const Scenario& sc : scenarios) {
    const int save_every = store::save_every_for(sc.snapshots, kSaveEveryAtMost);
    const std::string dir = (std::filesystem::path(options.runs_dir) / sc.name).string();
    store::check_fresh_runs(sc, store::runs_to_simulate(dir, sc, shown_contenders(sc, options), save_every),
                            save_every, dir);
  }

  std::vector<std::vector<RunResult>> results(scenarios.size());
  std::vector<ScenarioSection> sections(scenarios.size());
  std::map<std::string, int> stems_used;
  std::unique_ptr<render::Renderer> renderer;
  std::string renderer_error;
  bool renderer_tried = false;

  for (size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& sc = scenarios[i];
    const std::vector<Contender> contenders = shown_contenders(sc, options);

    const int save_every = store::save_every_for(sc.snapshots, kSaveEveryAtMost);
    // Each contender's progress under its own name (two contenders may run one method).
    const auto options_for = [&](const Contender& c) {
      RunOptions o;
      if (options.progress)
        o.progress = [&options, label = fmt::format("{} {}", sc.name, c.name)](Method, int done, int total) {
          options.progress(label, done, total);
        };
      return o;
    };
    auto t0 = Clock::now();
    const std::string runs_dir = (std::filesystem::path(options.runs_dir) / sc.name).string();
    store::ObtainedRuns got =
        store::reuse_or_simulate(runs_dir, sc, contenders, save_every, options_for, options.threads);
    results[i] = std::move(got.runs);
    t.simulate += since(t0);
    if (!got.reused.empty()) {
      const std::string names = joined_words(got.reused);
      summary.reused.push_back(fmt::format("{}: reused the {} run{} in {}", sc.name, names,
                                           got.reused.size() == 1 ? "" : "s", runs_dir));
    }
    for (const Contender& c : contenders)
      if (!c.simulated())
        summary.reused.push_back(fmt::format("{}: read {} from {}", sc.name, c.name, c.path));

    ScenarioSection& s = sections[i];
    s.scenario = &sc;
    for (const Contender& c : sc.contenders)
      if (std::none_of(contenders.begin(), contenders.end(),
                       [&](const Contender& k) { return k.name == c.name; }))
        s.hidden.push_back(c.name);
    for (const RunResult& r : results[i]) s.runs.push_back(&r);
    std::string stem = safe_file_name(sc.name);
    if (int n = ++stems_used[stem]; n > 1) stem += fmt::format("-{}", n);

    add_plots(s, store, stem, t);
    add_section_player(s, store, stem, fmt::format("player-{}", i + 1), t);

    if (!renderer_tried) {
      renderer_tried = true;
      auto r0 = Clock::now();
      try {
        renderer = std::make_unique<render::Renderer>(render::kDefaultBackend, kRenderWidth, kRenderHeight);
      } catch (const render::RenderError& e) {
        renderer_error = e.what();
      }
      t.render += since(r0);
    }
    if (!renderer) {
      s.notes.push_back("No snapshots, trajectories or video: the renderer could not start (" +
                        renderer_error + ").");
      summary.warnings.push_back(sc.name + ": renderer could not start: " + renderer_error);
      continue;
    }
    VideoPlan video;
    video.enabled = options.video;
    video.fps = options.video_fps;
    if (options.progress)
      video.progress = [&](long long done, long long total) {
        options.progress(sc.name + " video", done, total);
      };
    const int wanted = std::max(1, sc.steps / std::max(options.video_frames, 1));
    video.every_steps = std::max(save_every, wanted / save_every * save_every);
    try {
      add_rendered_figures(*renderer, s, store, stem, video, t);
    } catch (const render::RenderError& e) {  // a disk that refuses is not a missing figure: it goes on up
      s.notes.push_back(std::string("Some renderer figures are missing: ") + e.what());
      summary.warnings.push_back(sc.name + ": renderer failed: " + e.what());
    }
  }

  std::vector<RawSection> more;
  for (size_t i = 0; i < sweeps.size(); ++i) {
    SweepProgress progress;
    if (options.progress)
      progress = [&](long long done, long long total) {
        options.progress(sweeps[i].name + " figures", done, total);
      };
    more.push_back(sweep_section(sweeps[i], store, fmt::format("sweep-{}", i + 1), t, progress));
  }

  auto t0 = Clock::now();
  bool players = false;
  for (const ScenarioSection& s : sections) players = players || !s.player_html.empty();
  const std::string html = html_page(sections, t, more, player_script(store, players));
  summary.index_path = options.out_dir + "/index.html";
  write_file_atomic(summary.index_path, html);
  write_file_atomic(options.out_dir + "/report.json", report_json(sections));
  t.write += since(t0);
  return summary;
}

ReportSummary build_sweep_report(const std::string& sweep_dir, const ReportOptions& options) {
  ReportOptions o = options;
  o.sweep_dirs = {sweep_dir};
  return build_report({}, o);
}

}  // namespace polywall::report
