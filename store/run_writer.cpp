#include "store/run_writer.h"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "store/npy.h"
#include "store/output_file.h"
#include "store/run_files.h"
#include "store/step_csv.h"
#include "store/store.h"

namespace polywall::store {

// One method's streamed files.
struct RunWriter::MethodFiles : FrameSink {
  MethodFiles(Method m, const std::string& dir, int steps, int frames, int robots)
      : method(m), sub(dir), trajectory(dir + "/trajectory.npy", frames, robots), rows(dir, steps) {}
  void save(const SavedFrame& frame) override { trajectory.save(frame); }
  StepSink* step_sink() override { return &rows; }
  Method method;
  std::string sub;  // DIR/<method>
  TrajectoryNpy trajectory;
  StepCsv rows;  // tracked.csv and series.csv
};

RunWriter::RunWriter(const std::string& dir, const Scenario& sc, const std::vector<Method>& methods,
                     int steps, int save_every)
    : dir_(dir), scenario_(sc) {
  const int frames = steps / std::max(1, save_every) + 1;
  for (Method m : methods) {
    const std::string sub = method_dir(dir, m);
    ensure_directory(sub);
    methods_.push_back(std::make_unique<MethodFiles>(m, sub, steps, frames, sc.swarm.count()));
  }
}

RunWriter::~RunWriter() = default;

FrameSink* RunWriter::sink(Method method) {
  for (auto& m : methods_)
    if (m->method == method) return m.get();
  return nullptr;
}

void RunWriter::commit(const std::vector<RunResult>& runs) {
  nlohmann::json summary;
  summary["scenario"] = scenario_.name;
  summary["scenario_hash"] = scenario_.hash;
  for (const RunResult& run : runs) {
    MethodFiles* files = static_cast<MethodFiles*>(sink(run.method));
    if (!files)
      throw RuntimeError(fmt::format("no files were opened for the {} run", method_name(run.method)));
    files->trajectory.commit();
    files->rows.commit();
    if (run.pressure.size()) write_pressure_npy(files->sub + "/pressure.npy", run);
    if (run.correction.size()) write_correction_npy(files->sub + "/correction.npy", run);
    if (run.deadlock.size()) write_deadlock_npy(files->sub + "/deadlock.npy", run);
    const nlohmann::json m = metrics_to_json(scenario_, run);
    write_file_atomic(files->sub + "/metrics.json", m.dump(2) + "\n");
    summary["methods"][method_name(run.method)] = m;
  }
  write_file_atomic((std::filesystem::path(dir_) / "summary.json").string(), summary.dump(2) + "\n");
}

}  // namespace polywall::store
