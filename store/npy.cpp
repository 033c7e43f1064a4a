#include "store/npy.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/mman.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "scenario/error.h"

namespace polywall::store {

namespace {

constexpr const char* kRunAgain = "delete it or run polywall run again";

// A read-only map of a whole file; release() drops its pages from the process (not from the file).
struct MappedStorage : TrajectoryStorage {
  void* base = MAP_FAILED;
  std::size_t length = 0;
  ~MappedStorage() override {
    if (base != MAP_FAILED) ::munmap(base, length);
  }
  void release() const override { ::madvise(base, length, MADV_DONTNEED); }
};

}  // namespace

std::string npy_header(const std::vector<long long>& shape) {
  // (3,) but (3, 2), as NumPy writes them.
  const std::string dims = fmt::format("{}{}", fmt::join(shape, ", "), shape.size() == 1 ? "," : "");
  std::string dict = fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}), }}", dims);
  // Magic (6) + version (2) + length (2) + dict + '\n' must be a multiple of 64 (the format's alignment).
  size_t total = 10 + dict.size() + 1;
  dict.append((64 - total % 64) % 64, ' ');
  dict += '\n';
  std::string h("\x93NUMPY\x01\x00", 8);
  h += static_cast<char>(dict.size() & 0xff);
  h += static_cast<char>(dict.size() >> 8);
  return h + dict;
}

NpyWriter::NpyWriter(const std::string& path, std::vector<long long> shape) : file_(path), path_(path) {
  for (long long d : shape) expected_ *= static_cast<std::size_t>(d);
  file_.write(npy_header(shape));
}

void NpyWriter::append(const double* values, std::size_t count) {
  static_assert(std::endian::native == std::endian::little, ".npy is written as '<f8'");
  file_.write(values, count * sizeof(double));
  written_ += count;
}

void NpyWriter::commit() {
  if (written_ != expected_)
    throw RuntimeError(fmt::format("{}: {} of its {} values were written", path_, written_, expected_));
  file_.commit();
}

std::shared_ptr<const TrajectoryStorage> map_npy(const std::string& path, const std::vector<long long>& shape,
                                                 const std::string& shape_text) {
  const std::string header = npy_header(shape);
  double elements = 1;
  for (long long d : shape) elements *= static_cast<double>(d);
  const auto want = header.size() + static_cast<std::uintmax_t>(elements) * sizeof(double);
  std::ifstream in(path, std::ios::binary);
  std::string got(header.size(), '\0');
  if (!in.read(got.data(), static_cast<std::streamsize>(got.size())) || got != header)
    throw InputError(fmt::format("{}: not the {} float64 array its metrics.json describes; {}", path,
                                 shape_text, kRunAgain));
  // A file from elsewhere may claim any shape: the file itself must hold what its header claims.
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot read: {}", path, ec.message()));
  if (size != want)
    throw InputError(fmt::format(
        "{}: its header claims {:.0f} float64 elements ({:.1f} GB), but the file holds {} bytes, expected "
        "{}: truncated or padded; {}",
        path, elements, elements * sizeof(double) / 1e9, size, want, kRunAgain));
  return map_doubles(path, header.size(), static_cast<std::size_t>(elements));
}

std::shared_ptr<const TrajectoryStorage> map_doubles(const std::string& path, std::size_t offset,
                                                     std::size_t count) {
  auto storage = std::make_shared<MappedStorage>();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  storage->length = offset + count * sizeof(double);
  storage->base = ::mmap(nullptr, storage->length, PROT_READ, MAP_SHARED, fd, 0);
  const int err = errno;
  ::close(fd);
  if (storage->base == MAP_FAILED)
    throw RuntimeError(fmt::format("{}: cannot map {} bytes: {}", path, storage->length, std::strerror(err)));
  storage->data = reinterpret_cast<const double*>(static_cast<const char*>(storage->base) + offset);
  return storage;
}

Trajectory map_trajectory_npy(const std::string& path, int frames, int robots) {
  return Trajectory(map_npy(path, {frames, robots, 2}, fmt::format("(frames={}, N={}, 2)", frames, robots)),
                    frames, robots);
}

}  // namespace polywall::store
