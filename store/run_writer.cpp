#include "store/run_writer.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "store/npy.h"
#include "store/output_file.h"
#include "store/run_files.h"
#include "store/step_csv.h"

namespace polywall::store {

// One contender's streamed files.
struct RunWriter::ContenderFiles : FrameSink {
  ContenderFiles(const Contender& c, const std::string& dir, int steps, int frames, int robots)
      : contender(c), sub(dir), trajectory(dir + "/trajectory.npy", frames, robots), rows(dir, steps) {}
  void save(const SavedFrame& frame) override { trajectory.save(frame); }
  StepSink* step_sink() override { return &rows; }
  Contender contender;
  std::string sub;  // DIR/<contender>
  TrajectoryNpy trajectory;
  StepCsv rows;  // tracked.csv and series.csv
};

RunWriter::RunWriter(const std::string& dir, const Scenario& sc, const std::vector<Contender>& contenders,
                     int steps, int save_every)
    : dir_(dir), scenario_(sc) {
  const int frames = steps / std::max(1, save_every) + 1;
  for (const Contender& c : contenders) {
    const std::string sub = contender_dir(dir, c.name);
    ensure_directory(sub);
    contenders_.push_back(std::make_unique<ContenderFiles>(c, sub, steps, frames, sc.swarm.count()));
  }
}

RunWriter::~RunWriter() = default;

FrameSink* RunWriter::sink(const std::string& contender) {
  for (auto& c : contenders_)
    if (c->contender.name == contender) return c.get();
  return nullptr;
}

// DIR/summary.json as another command left it, when it is this scenario's (by name: its variants, a
// contender's control, differ in hash, and each entry keeps its own); else an empty object.
nlohmann::json RunWriter::other_runs() const {
  const std::string path = (std::filesystem::path(dir_) / "summary.json").string();
  if (!keep_others_ || !std::filesystem::exists(path)) return nlohmann::json::object();
  nlohmann::json old;
  try {
    std::ifstream in(path);
    old = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(
        fmt::format("{}: unreadable ({}): save into another folder, or delete it", path, e.what()));
  }
  if (!old.is_object() || old.value("scenario", nlohmann::json()) != scenario_.name)
    throw InputError(fmt::format(
        "{}: the summary of another scenario's runs (\"{}\"), this run is of \"{}\": save it into another "
        "folder (a folder's summary.json covers one scenario)",
        path, old.is_object() ? old.value("scenario", std::string("?")) : std::string("?"), scenario_.name));
  return old;
}

void RunWriter::commit(const std::vector<RunResult>& runs) {
  nlohmann::json summary = other_runs();  // checked before any file is renamed
  summary["scenario"] = scenario_.name;
  summary["scenario_hash"] = scenario_.hash;
  for (const RunResult& run : runs) {
    const std::string name = run_contender(scenario_, run).name;
    ContenderFiles* files = static_cast<ContenderFiles*>(sink(name));
    if (!files) throw RuntimeError(fmt::format("no files were opened for the {} run", name));
    files->trajectory.commit();
    files->rows.commit();
    if (run.pressure.size()) write_pressure_npy(files->sub + "/pressure.npy", run);
    if (run.correction.size()) write_correction_npy(files->sub + "/correction.npy", run);
    if (run.deadlock.size()) write_deadlock_npy(files->sub + "/deadlock.npy", run);
    const nlohmann::json m = metrics_to_json(contender_scenario(scenario_, files->contender), run);
    write_file_atomic(files->sub + "/metrics.json", m.dump(2) + "\n");
    // "methods" still: a scenario without contenders keeps the summary it always had.
    summary["methods"][name] = m;
  }
  write_file_atomic((std::filesystem::path(dir_) / "summary.json").string(), summary.dump(2) + "\n");
}

}  // namespace polywall::store
