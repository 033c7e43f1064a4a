// The files of a run written as the run goes. Each method's saved frames stream to its trajectory.npy
// (header first: the shape is known up front), and each step's row to its tracked.csv and series.csv
// (store/step_csv.h), under the files' temporary names, while the simulation runs; commit() then renames
// them complete, writes the rest of the run's files (store/store.h lists them), summary.json last. Killed
// or failed before commit(), a run leaves only temporary names.
//
//   store::RunWriter writer(dir, scenario, methods, steps, save_every);
//   options.sink = [&](Method m) { return writer.sink(m); };
//   writer.commit(simulate_methods(scenario, methods, options, threads));
//
// A new per-frame array of a method (N values per saved frame) streams the same way: SavedFrame carries
// it, and the method's sink appends it to its own NpyWriter, committed beside trajectory.npy.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::store {

class RunWriter {
 public:
  // Creates DIR/<method>/ and opens the temporaries of each method's trajectory.npy, tracked.csv and
  // series.csv. InputError when DIR can't be written.
  RunWriter(const std::string& dir, const Scenario& scenario, const std::vector<Method>& methods, int steps,
            int save_every);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  // Where `method`'s frames and step rows go (FrameSink::step_sink), for RunOptions::sink; null for a
  // method this writer was not given.
  FrameSink* sink(Method method);
  // After the runs (one per method given, as simulate_methods returns them): each trajectory.npy,
  // tracked.csv and series.csv renamed once every frame and row is in, metrics.json per method, and
  // summary.json last. RuntimeError when a write fails or a method's frames or rows are missing.
  void commit(const std::vector<RunResult>& runs);

 private:
  struct MethodFiles;
  std::string dir_;
  const Scenario& scenario_;
  std::vector<std::unique_ptr<MethodFiles>> methods_;
};

}  // namespace polywall::store
