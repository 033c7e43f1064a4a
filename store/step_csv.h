// tracked.csv and series.csv of one method's run, written row by row as the run measures each step.
//
//   tracked.csv  step, then d<id>_<neighbour> for each neighbour and d<id>_wall, per tracked robot
//   series.csv   step, min_pair_distance, min_wall_distance, formation_rms
//
// Each field is the shortest text that reads back exactly; an empty one is a distance that does not exist
// (no obstacle, a single robot), which NumPy reads as nan. Both files keep their temporary names
// (store/output_file.h) until commit(); destroyed before that, they leave no file.
#pragma once

#include <fmt/format.h>

#include <string>
#include <vector>

#include "sim/run.h"
#include "sim/step_sink.h"
#include "store/output_file.h"

namespace polywall::store {

class StepCsv final : public StepSink {
 public:
  // Opens the temporaries of DIR/tracked.csv and DIR/series.csv, for rows 0 to `steps`. InputError when
  // they can't be created.
  StepCsv(const std::string& dir, int steps);
  void begin(const std::vector<TrackedSeries>& tracked) override;  // tracked.csv's header
  void record(const StepRow& row) override;                        // RuntimeError when a write fails
  // Renames both once every row has come. RuntimeError when rows are missing or a write fails.
  void commit();

 private:
  // A file and the rows not yet written to it: they go out in large blocks, not a write a row.
  struct Buffered {
    explicit Buffered(std::string path) : file(std::move(path)) {}
    void flush();
    AtomicFile file;
    fmt::memory_buffer text;
  };
  Buffered tracked_, series_;
  std::string dir_;
  int expected_rows_, rows_ = 0;
  bool began_ = false;
};

// Hands the series a run kept in memory (RunResult::series and ::tracked) to `sink` row by row, as the
// run itself would have handed them over.
void replay_steps(const RunResult& run, StepSink& sink);

}  // namespace polywall::store
