// A run's saved positions, and the sink that receives them as the run makes them.
//
// A run hands each saved frame to a FrameSink. Without one it keeps them in memory (RunResult::trajectory);
// `polywall run` streams them to trajectory.npy instead (store/run_writer.h), and render and report read
// them back through a Trajectory that maps that file (store/npy.h), so no command holds every frame at once.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <memory>

namespace polywall {

class StepSink;  // sim/step_sink.h

// One saved state of a run, as a sink receives it: frames come in order, frame 0 first, one per
// `save_every` steps. Another per-frame array of a method goes here beside the positions.
struct SavedFrame {
  int index = 0;                                // f: row f of trajectory.npy
  int step = 0;                                 // the state after f * save_every steps
  const Eigen::Matrix2Xd* positions = nullptr;  // position of robot (2 x N)
};

// Where a run's saved frames go. Called on the simulating thread, so each method gets its own sink. It may
// throw (a full disk); the run then stops and the error reaches the caller of simulate().
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void save(const SavedFrame& frame) = 0;
  // Where the run's per-step measures go beside its frames (sim/step_sink.h); null keeps them in memory
  // (RunResult::series and ::tracked).
  virtual StepSink* step_sink() { return nullptr; }
};

// The memory behind a Trajectory: frames x 2N doubles, frame after frame, each x1 y1 x2 y2 ...
struct TrajectoryStorage {
  virtual ~TrajectoryStorage() = default;
  // Called each time readers have been handed about kReleaseBytes more: storage mapped from a file lets
  // the pages read so far leave the process (they are read again from the file if wanted), so reading a
  // trajectory larger than memory frame by frame keeps the resident set small. Memory keeps its data.
  virtual void release() const {}
  const double* data = nullptr;
  mutable std::atomic<std::size_t> handed_out{0};  // bytes handed to readers since the last release()
};

// The saved positions of one run: frame f holds the positions after f * save_every steps. Copies share
// the data; every(k) views every k-th frame of it. Reading is thread-safe.
class Trajectory {
 public:
  static constexpr std::size_t kReleaseBytes = std::size_t{256} << 20;

  Trajectory() = default;
  // Takes `frames` (2N x F, column f = x1 y1 x2 y2 ... of frame f: the C-order (F, N, 2) array).
  explicit Trajectory(Eigen::MatrixXd frames);
  // `frames` frames of `robots` robots in `storage`.
  Trajectory(std::shared_ptr<const TrajectoryStorage> storage, int frames, int robots);

  int frames() const { return frames_; }
  int robots() const { return robots_; }
  bool empty() const { return frames_ == 0; }
  // Positions of robots [first, first + count) in frame f (2 x count; count < 0: to the last robot).
  Eigen::Map<const Eigen::Matrix2Xd> frame(int f, int first = 0, int count = -1) const;
  // Every k-th frame (k >= 1), sharing the data.
  Trajectory every(int k) const;
  // Doubles from one frame to the next, and frame 0's first value: the layout a NumPy view needs.
  std::ptrdiff_t frame_stride() const { return static_cast<std::ptrdiff_t>(stride_) * 2 * robots_; }
  const double* data() const { return storage_ ? storage_->data : nullptr; }

  // Same shape and the same values, frame by frame.
  bool operator==(const Trajectory& other) const;

 private:
  std::shared_ptr<const TrajectoryStorage> storage_;
  int frames_ = 0, robots_ = 0;
  int stride_ = 1;  // frames of the storage from one of this view to the next
};

// The sink a run uses when it is given none: every frame kept in memory, then handed over as a Trajectory.
class MemoryFrames : public FrameSink {
 public:
  MemoryFrames(int frames, int robots);
  void save(const SavedFrame& frame) override;
  Trajectory take() { return Trajectory(std::move(frames_)); }

 private:
  Eigen::MatrixXd frames_;  // (2N x frames)
};

}  // namespace polywall
