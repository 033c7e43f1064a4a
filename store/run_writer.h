// The files of a run written as the run goes. Each contender's saved frames stream to its trajectory.npy
// (header first: the shape is known up front), and each step's row to its tracked.csv and series.csv
// (store/step_csv.h), under the files' temporary names, while the simulation runs; commit() then renames
// them complete, writes the rest of the run's files (store/store.h lists them), summary.json last. Killed
// or failed before commit(), a run leaves only temporary names.
//
//   store::RunWriter writer(dir, scenario, contenders, steps, save_every);
//   writer.commit(simulate_contenders(scenario, contenders, [&](const Contender& c) {
//     RunOptions o = options;
//     o.sink = [&writer, name = c.name](Method) { return writer.sink(name); };
//     return o;
//   }, threads));
//
// A new per-frame array of a method (N values per saved frame) streams the same way: SavedFrame carries
// it, and the method's sink appends it to its own NpyWriter, committed beside trajectory.npy.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::store {

class RunWriter {
 public:
  // Creates DIR/<contender>/ and opens the temporaries of each contender's trajectory.npy, tracked.csv
  // and series.csv. InputError when DIR can't be written.
  RunWriter(const std::string& dir, const Scenario& scenario, const std::vector<Contender>& contenders,
            int steps, int save_every);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  // Where the contender's frames and step rows go (FrameSink::step_sink), for RunOptions::sink; null for
  // a contender this writer was not given.
  FrameSink* sink(const std::string& contender);
  // commit() keeps the runs another command left in DIR/summary.json (the same scenario's, by name: another
  // scenario's summary is an InputError naming it), replacing only the entries of this writer's runs: for
  // polywall.save_run, which adds one run to a folder.
  void keep_other_runs() { keep_others_ = true; }
  // After the runs (one per contender given, as simulate_contenders returns them): each trajectory.npy,
  // tracked.csv and series.csv renamed once every frame and row is in, metrics.json per contender, and
  // summary.json last. RuntimeError when a write fails or a contender's frames or rows are missing.
  void commit(const std::vector<RunResult>& runs);

 private:
  struct ContenderFiles;
  nlohmann::json other_runs() const;
  std::string dir_;
  const Scenario& scenario_;
  std::vector<std::unique_ptr<ContenderFiles>> contenders_;
  bool keep_others_ = false;
};

}  // namespace polywall::store
