// NumPy .npy 1.0 arrays of float64 in C order, written as their rows come and read back by mapping.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "sim/trajectory.h"
#include "store/output_file.h"

namespace polywall::store {

// The header of a float64 C-order array of `shape`, padded so that the data starts at a multiple of 64.
std::string npy_header(const std::vector<long long>& shape);

// An array written as it is produced: its shape is known up front, so the header goes first and each
// append() adds the next values. It keeps its temporary name (store/output_file.h) until commit(), which
// renames it once every value has come; destroyed before that, it leaves no file.
class NpyWriter {
 public:
  NpyWriter(const std::string& path, std::vector<long long> shape);
  void append(const double* values, std::size_t count);  // RuntimeError when the write fails
  void commit();                                         // RuntimeError when values are missing
  const std::string& temp_path() const { return file_.temp_path(); }

 private:
  AtomicFile file_;
  std::string path_;
  std::size_t expected_ = 1, written_ = 0;
};

// trajectory.npy as a run's frame sink: each saved frame is appended as the simulation hands it over.
class TrajectoryNpy : public FrameSink {
 public:
  TrajectoryNpy(const std::string& path, int frames, int robots) : npy_(path, {frames, robots, 2}) {}
  void save(const SavedFrame& frame) override {
    npy_.append(frame.positions->data(), static_cast<std::size_t>(frame.positions->size()));
  }
  void commit() { npy_.commit(); }

 private:
  NpyWriter npy_;
};

// The float64 C-order array of `shape` at `path`, mapped read-only: the one reader of polywall's .npy
// files. InputError when the file is not exactly that array (`shape_text` names it in the message): its
// header differs, or its size is not the header's claim (checked before mapping, so a header claiming
// more than the file holds never maps or allocates anything).
std::shared_ptr<const TrajectoryStorage> map_npy(const std::string& path, const std::vector<long long>& shape,
                                                 const std::string& shape_text);

// `count` float64 values of the file at `path` from byte `offset` on (a multiple of 8, the file at least that
// long: the caller has checked its header and size), mapped read-only; pages come in as they are read.
std::shared_ptr<const TrajectoryStorage> map_doubles(const std::string& path, std::size_t offset,
                                                     std::size_t count);

// The (frames, robots, 2) array at `path`, mapped read-only rather than read in: its pages come from the
// file as frames are read and leave again (TrajectoryStorage::release). InputError when the file is not
// exactly that array: its header differs, or its size is not the header's claim (checked before mapping).
Trajectory map_trajectory_npy(const std::string& path, int frames, int robots);

}  // namespace polywall::store
