#include "store/step_csv.h"

#include <cmath>
#include <iterator>

namespace polywall::store {

namespace {

// Rows wait in memory until this many bytes have gathered.
constexpr size_t kFlushBytes = size_t{1} << 16;

// A distance field: the shortest text that reads back exactly, or empty for one that does not exist.
void put(fmt::memory_buffer& buf, double x) {
  if (std::isfinite(x))
    fmt::format_to(std::back_inserter(buf), ",{}", x);
  else
    buf.push_back(',');  // numpy reads an empty field as nan
}

}  // namespace

void StepCsv::Buffered::flush() {
  file.write(text.data(), text.size());
  text.clear();
}

StepCsv::StepCsv(const std::string& dir, int steps)
    : tracked_(dir + "/tracked.csv"), series_(dir + "/series.csv"), dir_(dir), expected_rows_(steps + 1) {
  fmt::format_to(std::back_inserter(series_.text),
                 "step,min_pair_distance,min_wall_distance,formation_rms\n");
}

void StepCsv::begin(const std::vector<TrackedSeries>& tracked) {
  fmt::format_to(std::back_inserter(tracked_.text), "step");
  for (const TrackedSeries& t : tracked) {
    for (int j : t.neighbours) fmt::format_to(std::back_inserter(tracked_.text), ",d{}_{}", t.id, j);
    fmt::format_to(std::back_inserter(tracked_.text), ",d{}_wall", t.id);
  }
  tracked_.text.push_back('\n');
  began_ = true;
}

void StepCsv::record(const StepRow& row) {
  fmt::format_to(std::back_inserter(series_.text), "{}", row.step);
  put(series_.text, row.min_pair_distance);
  put(series_.text, row.min_wall_distance);
  put(series_.text, row.formation_rms);
  series_.text.push_back('\n');
  fmt::format_to(std::back_inserter(tracked_.text), "{}", row.step);
  for (double d : row.tracked) put(tracked_.text, d);
  tracked_.text.push_back('\n');
  rows_++;
  for (Buffered* b : {&series_, &tracked_})
    if (b->text.size() >= kFlushBytes) b->flush();
}

void StepCsv::commit() {
  if (!began_ || rows_ != expected_rows_)
    throw RuntimeError(fmt::format("{}: {} of the run's {} rows of tracked.csv and series.csv were written",
                                   dir_, rows_, expected_rows_));
  for (Buffered* b : {&tracked_, &series_}) {
    b->flush();
    b->file.commit();
  }
}

void replay_steps(const RunResult& run, StepSink& sink) {
  sink.begin(run.tracked);
  std::vector<double> tracked;
  for (int k = 0; k <= run.steps; ++k) {
    tracked.clear();
    for (const TrackedSeries& t : run.tracked) {
      for (Eigen::Index c = 0; c < t.neighbour_distance.cols(); ++c)
        tracked.push_back(t.neighbour_distance(k, c));
      tracked.push_back(t.wall_distance[k]);
    }
    sink.record({k, run.series.min_pair_distance[k], run.series.min_wall_distance[k],
                 run.series.formation_rms[k], tracked});
  }
}

}  // namespace polywall::store
