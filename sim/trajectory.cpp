#include "sim/trajectory.h"

namespace polywall {

namespace {

struct MatrixStorage : TrajectoryStorage {
  explicit MatrixStorage(Eigen::MatrixXd m) : matrix(std::move(m)) { data = matrix.data(); }
  Eigen::MatrixXd matrix;
};

}  // namespace

Trajectory::Trajectory(Eigen::MatrixXd frames)
    : frames_(static_cast<int>(frames.cols())), robots_(static_cast<int>(frames.rows() / 2)) {
  storage_ = std::make_shared<MatrixStorage>(std::move(frames));
}

Trajectory::Trajectory(std::shared_ptr<const TrajectoryStorage> storage, int frames, int robots)
    : storage_(std::move(storage)), frames_(frames), robots_(robots) {}

Eigen::Map<const Eigen::Matrix2Xd> Trajectory::frame(int f, int first, int count) const {
  if (count < 0) count = robots_ - first;
  const std::size_t bytes = static_cast<std::size_t>(count) * 2 * sizeof(double);
  // Past the threshold, one reader releases what every reader was handed; the others carry on (their
  // views stay valid: released pages are read again from the file).
  if (storage_->handed_out.fetch_add(bytes, std::memory_order_relaxed) + bytes >= kReleaseBytes) {
    storage_->handed_out.store(0, std::memory_order_relaxed);
    storage_->release();
  }
  const double* at = storage_->data + static_cast<std::ptrdiff_t>(f) * frame_stride() + 2 * first;
  return {at, 2, count};
}

Trajectory Trajectory::every(int k) const {
  Trajectory t = *this;
  t.frames_ = frames_ == 0 ? 0 : (frames_ - 1) / k + 1;
  t.stride_ = stride_ * k;
  return t;
}

bool Trajectory::operator==(const Trajectory& other) const {
  if (frames_ != other.frames_ || robots_ != other.robots_) return false;
  for (int f = 0; f < frames_; ++f)
    if (frame(f) != other.frame(f)) return false;
  return true;
}

MemoryFrames::MemoryFrames(int frames, int robots) : frames_(2 * static_cast<Eigen::Index>(robots), frames) {}

void MemoryFrames::save(const SavedFrame& frame) { frames_.col(frame.index) = frame.positions->reshaped(); }

}  // namespace polywall
