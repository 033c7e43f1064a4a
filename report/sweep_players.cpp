#include "report/sweep_players.h"

#include <fmt/format.h>

#include <filesystem>

#include "report/html_text.h"
#include "report/player_data.h"
#include "store/run_files.h"

namespace polywall::report {

namespace fs = std::filesystem;

std::string kept_run_dir(const std::string& sweep_dir, const std::string& run_id) {
  // runs/<first two hex digits>/<id>/, as the sweep lays them out (sweep::run_dir); a sweep refuses the
  // old flat layout before it writes anything, so a report never meets it.
  const fs::path dir = fs::path(sweep_dir) / "runs" / run_id.substr(0, 2) / run_id;
  if (fs::exists(dir / "trajectory.npy") && fs::exists(dir / "metrics.json") &&
      fs::exists(dir / "scenario.json"))
    return dir.string();
  return "";
}

namespace {

std::string run_page(const SweepData& sweep, const SweepRow& row, const std::string& player,
                     const std::string& script) {
  std::string cells;
  for (const SweepStudy& st : sweep.studies)
    if (st.name == row.study)
      for (size_t a = 0; a < st.axes.size() && a < row.cell.size(); ++a)
        cells += fmt::format("<dt><code>{}</code></dt><dd>{}</dd>\n", html_escape(st.axes[a].path),
                             html_escape(axis_value_text(st.axes[a], row.cell[a], 6)));
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}: run {1}</title>\n"
      "<style>body {{ font-family: \"DejaVu Sans\", Arial, sans-serif; max-width: 1340px; margin: 0 auto; "
      "padding: 16px 24px; }} dl {{ display: grid; grid-template-columns: max-content auto; gap: 2px 12px; "
      "}} "
      "dd {{ margin: 0; }}</style>\n</head>\n<body>\n<h1>{0}: run {1}</h1>\n"
      "<p><a href=\"../index.html\">Back to the report</a></p>\n<dl>\n<dt>study</dt><dd>{2} ({3})</dd>\n{4}"
      "<dt>diverged</dt><dd>{5}</dd>\n</dl>\n{6}{7}</body>\n</html>\n",
      html_escape(sweep.name), html_escape(row.run_id), html_escape(row.study), html_escape(row.label()),
      cells, row.diverged ? "yes" : "no", player, script);
}

}  // namespace

std::map<std::string, std::string> add_run_players(const SweepData& sweep, AssetStore& store,
                                                   const std::string& stem, PhaseTimes& times,
                                                   std::string& notes) {
  std::map<std::string, std::string> out;
  for (const SweepRow& row : sweep.rows) {
    if (row.diverged) continue;
    const std::string dir = kept_run_dir(sweep.dir, row.run_id);
    if (dir.empty()) continue;
    const auto t0 = Clock::now();
    try {
      const Scenario sc = load_scenario(dir + "/scenario.json");
      std::optional<RunResult> run = store::read_run_header(dir + "/metrics.json", sc, row.method);
      if (!run) throw InputError(dir + "/metrics.json: made from another scenario than its scenario.json");
      store::read_trajectory_npy(dir + "/trajectory.npy", sc, *run);
      PlayerInput in;
      in.name = row.run_id;
      in.element = "player";
      in.scenario = &sc;
      in.variants.emplace_back(row.label(), &*run);
      in.budget = kSweepPlayerBudgetBytes;
      const std::string page_stem = fmt::format("{}-run-{}", stem, safe_file_name(row.run_id));
      const std::string player = add_player(store, page_stem, in, PageAt::assets);
      const std::string script = player_script(store, true, PageAt::assets);
      const std::string name = page_stem + ".html";
      store.add(name, run_page(sweep, row, player, script), "text/html");
      out[row.run_id] = AssetStore::href(name);
    } catch (const InputError& e) {
      notes += fmt::format("<p class=\"note\">No player for run {}: {}</p>\n", html_escape(row.run_id),
                           html_escape(e.what()));
    }
    times.write += since(t0);
  }
  return out;
}

}  // namespace polywall::report
