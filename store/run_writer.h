// The files of a run written as the run goes. Each method's saved frames stream to its trajectory.npy
// (header first: the shape is known up front), under the file's temporary name, while the simulation
// runs; commit() then writes the rest of the run's files (store/store.h lists them) and renames each one
// complete, summary.json last. Killed or failed before commit(), a run leaves only temporary names.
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

#include "sim/run.h"
#include "sim/scenario.h"

namespace polywall::store {

class RunWriter {
 public:
  // Creates DIR/<method>/ and opens the temporary of each method's trajectory.npy. InputError when DIR
  // can't be written.
  RunWriter(const std::string& dir, const Scenario& scenario, const std::vector<Method>& methods, int steps,
            int save_every);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  // Where `method`'s frames go, for RunOptions::sink; null for a method this writer was not given.
  FrameSink* sink(Method method);
  // After the runs (one per method given, as simulate_methods returns them): each trajectory.npy renamed
  // once every frame is in, tracked.csv, series.csv and metrics.json per method, and summary.json last.
  // RuntimeError when a write fails or a method's frames are missing.
  void commit(const std::vector<RunResult>& runs);

 private:
  struct MethodFiles;
  std::string dir_;
  const Scenario& scenario_;
  std::vector<std::unique_ptr<MethodFiles>> methods_;
};

}  // namespace polywall::store
