#include "store/imported.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "scenario/formation.h"
#include "sim/replay.h"
#include "store/npy.h"
#include "store/run_files.h"

namespace fs = std::filesystem;

namespace polywall::store {

namespace {

// The first `count` bytes of `path` (fewer when the file is shorter).
std::string read_prefix(const std::string& path, size_t count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot be read ({})", path, std::strerror(errno)));
  std::string data(count, '\0');
  in.read(data.data(), static_cast<std::streamsize>(count));
  data.resize(static_cast<size_t>(in.gcount()));
  return data;
}

// The value of `key` in a .npy header's dict ("{'descr': '<f8', 'fortran_order': False, 'shape': (3, 2), }").
std::string header_value(const std::string& header, const std::string& key) {
  const size_t at = header.find("'" + key + "'");
  if (at == std::string::npos) return "";
  size_t v = header.find(':', at);
  if (v == std::string::npos) return "";
  ++v;
  while (v < header.size() && header[v] == ' ') ++v;
  const char open = header[v];
  const char close = open == '(' ? ')' : open == '\'' ? '\'' : ',';
  const size_t end = header.find(close, v + 1);
  if (end == std::string::npos) return "";
  return header.substr(v, end - v + (close == ',' ? 0 : 1));
}

std::vector<long long> parse_shape(const std::string& text) {
  std::vector<long long> out;
  for (size_t i = 1; i + 1 < text.size();) {
    while (i + 1 < text.size() && (text[i] == ' ' || text[i] == ',')) ++i;
    if (i + 1 >= text.size()) break;
    size_t used = 0;
    out.push_back(std::stoll(text.substr(i), &used));
    i += used;
  }
  return out;
}

// The index of the first value in [begin, end) of v that is not finite, or end: blocks summed in a loop
// that the compiler vectorises, a block with a bad value searched again.
size_t first_not_finite(const double* v, size_t begin, size_t end) {
  constexpr double kMax = std::numeric_limits<double>::max();
  constexpr size_t kBlock = 4096;
  for (size_t at = begin; at < end; at += kBlock) {
    const size_t stop = std::min(end, at + kBlock);
    size_t bad = 0;
    for (size_t i = at; i < stop; ++i) bad += !(std::abs(v[i]) <= kMax);
    if (bad == 0) continue;
    for (size_t i = at; i < stop; ++i)
      if (!std::isfinite(v[i])) return i;
  }
  return end;
}

// The error for t's value at `index`, which is not finite.
[[noreturn]] void throw_not_finite(const std::string& path, const Trajectory& t, int save_every,
                                   size_t index) {
  const size_t per_frame = static_cast<size_t>(t.robots()) * 2, f = index / per_frame, r = index % per_frame;
  throw InputError(fmt::format("{}: index [{}, {}, {}] (step {}, robot {}) is {}: expected finite values",
                               path, f, r / 2, r % 2, f * save_every, r / 2 + 1, t.data()[index]));
}

// Every value of frames [0, frames) of `t` finite; the first that is not, named.
void check_finite(const std::string& path, const Trajectory& t, int save_every, int frames) {
  const size_t count = static_cast<size_t>(frames) * t.robots() * 2;
  const size_t bad = first_not_finite(t.data(), 0, count);
  if (bad != count) throw_not_finite(path, t, save_every, bad);
}

// The first `frames` frames of a (frames', N, 2) float64 or float32 C-order .npy, checked: its header,
// N, the frames it holds and its size (before anything is mapped or allocated), then every value finite
// (check_finite), or with `check_all` false only the first frame's (the rest are the caller's to check).
// float64 is mapped, not copied; float32 is read at once and widened.
Trajectory read_npy_frames(const std::string& path, int robots, int frames, int save_every, int steps,
                           bool check_all) {
  constexpr size_t kPreamble = 12;  // magic (6), version (2), header length (2 or 4)
  std::string data = read_prefix(path, kPreamble);
  if (data.size() < 10 || data.compare(0, 6, "\x93NUMPY") != 0)
    throw InputError(fmt::format("{}: not a .npy file (no \\x93NUMPY magic)", path));
  const int major = static_cast<unsigned char>(data[6]);
  const size_t len_bytes = major == 1 ? 2 : 4, start = 8 + len_bytes;
  if (data.size() < start) throw InputError(fmt::format("{}: truncated in its header", path));
  size_t header_len = 0;
  for (size_t b = 0; b < len_bytes; ++b)
    header_len |= size_t{static_cast<unsigned char>(data[8 + b])} << (8 * b);
  data = read_prefix(path, start + header_len);
  if (data.size() < start + header_len) throw InputError(fmt::format("{}: truncated in its header", path));
  const std::string header = data.substr(start, header_len);
  const std::string descr = header_value(header, "descr");
  if (descr != "'<f8'" && descr != "'<f4'")
    throw InputError(fmt::format("{}: dtype {}: expected float64 ('<f8') or float32 ('<f4')", path, descr));
  if (header_value(header, "fortran_order") != "True" && header_value(header, "fortran_order") != "False")
    throw InputError(fmt::format("{}: its header has no fortran_order", path));
  if (header_value(header, "fortran_order") == "True")
    throw InputError(
        fmt::format("{}: Fortran order: expected C order (numpy.save of a C-contiguous array)", path));
  std::vector<long long> shape;
  try {
    shape = parse_shape(header_value(header, "shape"));
  } catch (const std::exception&) {
    throw InputError(fmt::format("{}: unreadable shape {}", path, header_value(header, "shape")));
  }
  if (shape.size() != 3 || shape[2] != 2 || shape[0] < 0)
    throw InputError(fmt::format("{}: shape {}: expected (frames, N, 2) = (frames, {}, 2)", path,
                                 header_value(header, "shape"), robots));
  if (shape[1] != robots)
    throw InputError(fmt::format("{}: shape {}: {} robots, the scenario has N = {}", path,
                                 header_value(header, "shape"), shape[1], robots));
  const size_t item = descr == "'<f8'" ? 8 : 4, offset = start + header_len;
  const size_t per_frame = static_cast<size_t>(robots) * 2;
  const size_t values = static_cast<size_t>(shape[0]) * per_frame;
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot be read ({})", path, ec.message()));
  const size_t have = size >= offset ? size - offset : 0;
  if (have != values * item)
    throw InputError(fmt::format("{}: holds {} bytes of values, its shape {} needs {}: truncated or damaged",
                                 path, have, header_value(header, "shape"), values * item));
  if (shape[0] < frames)
    throw InputError(fmt::format(
        "{}: {} frames (steps 0 to {}, save_every {}): the scenario's {} steps need {} (steps 0, {}, ... {})",
        path, shape[0], (shape[0] - 1) * save_every, save_every, steps, frames, save_every, steps));
  const size_t count = static_cast<size_t>(frames) * per_frame;
  Trajectory out;
  if (item == 8 && offset % 8 == 0) {
    out = Trajectory(map_doubles(path, offset, count), frames, robots);
  } else {
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(offset));
    std::vector<char> raw(count * item);
    if (!in.read(raw.data(), static_cast<std::streamsize>(raw.size())))
      throw InputError(fmt::format("{}: cannot be read ({})", path, std::strerror(errno)));
    Eigen::MatrixXd widened(per_frame, frames);
    if (item == 8) {
      std::memcpy(widened.data(), raw.data(), raw.size());
    } else {
      const Eigen::Map<const Eigen::ArrayXf> f(reinterpret_cast<const float*>(raw.data()),
                                               static_cast<Eigen::Index>(count));
      widened.reshaped() = f.cast<double>().matrix();
    }
    out = Trajectory(std::move(widened));
  }
  check_finite(path, out, save_every, check_all ? frames : std::min(frames, 1));
  return out;
}

// step,id,x,y rows in any order, every robot at every kept step up to `steps` (2N x steps/S + 1).
Eigen::MatrixXd read_csv_frames(const std::string& path, int robots, int steps, int save_every) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot be read ({})", path, std::strerror(errno)));
  const int frames = steps / save_every + 1;
  Eigen::MatrixXd out(2 * robots, frames);
  std::vector<char> seen(static_cast<size_t>(robots) * frames, 0);
  std::string line;
  long long row = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      std::string h;
      for (char c : line)
        if (c != ' ') h += c;
      if (h != "step,id,x,y")
        throw InputError(
            fmt::format("{}: row {}: expected the header step,id,x,y, got \"{}\"", path, row, line));
      header = true;
      continue;
    }
    long long step = 0, id = 0;
    double x = 0, y = 0;
    char rest = 0;
    // numpy.savetxt writes every column in the format given: steps and ids may come as 1.000e+00.
    double step_d = 0, id_d = 0;
    if (std::sscanf(line.c_str(), " %lf , %lf , %lf , %lf %c", &step_d, &id_d, &x, &y, &rest) != 4)
      throw InputError(fmt::format("{}: row {}: expected step,id,x,y numbers, got \"{}\"", path, row, line));
    step = std::llround(step_d);
    id = std::llround(id_d);
    if (step != step_d || id != id_d)
      throw InputError(
          fmt::format("{}: row {}: step and id must be whole numbers, got \"{}\"", path, row, line));
    if (id < 1 || id > robots)
      throw InputError(fmt::format("{}: row {}: id {}: expected 1 to N = {}", path, row, id, robots));
    if (step < 0) throw InputError(fmt::format("{}: row {}: step {}: expected 0 or more", path, row, step));
    if (step % save_every != 0)
      throw InputError(fmt::format("{}: row {}: step {} is not a multiple of save_every = {}", path, row,
                                   step, save_every));
    if (step > steps) continue;  // past the scenario's steps: not shown
    if (!std::isfinite(x) || !std::isfinite(y))
      throw InputError(fmt::format("{}: row {}: robot {} at step {} is at ({}, {}): expected finite values",
                                   path, row, id, step, x, y));
    const long long f = step / save_every;
    char& s = seen[static_cast<size_t>(f) * robots + (id - 1)];
    if (s)
      throw InputError(fmt::format("{}: row {}: a second row for robot {} at step {}", path, row, id, step));
    s = 1;
    out(2 * (id - 1), f) = x;
    out(2 * (id - 1) + 1, f) = y;
  }
  if (!header) throw InputError(fmt::format("{}: empty: expected the header step,id,x,y and rows", path));
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < robots; ++i)
      if (!seen[static_cast<size_t>(f) * robots + i])
        throw InputError(
            fmt::format("{}: no row for robot {} at step {}: every robot needs a row at every "
                        "kept step 0, {}, ... up to the scenario's {} steps",
                        path, i + 1, f * save_every, save_every, steps));
  return out;
}

}  // namespace

namespace {

// read_trajectory_file, with `check_all` false leaving a .npy's frames after the first unchecked.
Trajectory read_trajectory_frames(const Scenario& sc, const Contender& c, bool check_all) {
  const int n = sc.swarm.count(), s = c.save_every;
  if (!fs::exists(c.path))
    throw InputError(
        fmt::format("{}: no such file (contender \"{}\", relative to {})", c.path, c.name, sc.source));
  if (sc.steps % s != 0)
    throw InputError(fmt::format(
        "{}: save_every = {} does not divide the scenario's {} steps: the last frame must be step {}", c.path,
        s, sc.steps, sc.steps));
  const int needed = sc.steps / s + 1;
  const Trajectory frames = c.path.ends_with(".csv")
                                ? Trajectory(read_csv_frames(c.path, n, sc.steps, s))
                                : read_npy_frames(c.path, n, needed, s, sc.steps, check_all);
  if (c.check_start) {
    const Eigen::Matrix2Xd start = start_positions(sc.swarm);
    const auto first = frames.frame(0);
    for (int i = 0; i < n; ++i)
      if ((first.col(i) - start.col(i)).cwiseAbs().maxCoeff() > kStartTolerance)
        throw InputError(fmt::format(
            "{}: robot {} starts at ({:.9g}, {:.9g}), the scenario's start is ({:.9g}, {:.9g}) (within {}; "
            "\"check_start\": false to allow it)",
            c.path, i + 1, first(0, i), first(1, i), start(0, i), start(1, i), kStartTolerance));
  }
  return frames;
}

// The replay of a trajectory file. A .npy's values are checked frame by frame just before the replay
// measures them, while they are in the cache: the file is read from memory once, not twice. The first
// bad value is still the one named: the frames are checked in order, and the replay stops at it.
RunResult replay_trajectory_file(const Scenario& sc, const Contender& c) {
  const bool csv = c.path.ends_with(".csv");  // its values are checked as they are parsed
  Trajectory frames = read_trajectory_frames(sc, c, csv);
  if (csv) return replay_trajectory(sc, std::move(frames), c.save_every, c.name);
  const double* values = frames.data();
  const size_t per_frame = static_cast<size_t>(frames.robots()) * 2;
  size_t bad = std::numeric_limits<size_t>::max();
  const FrameCheck finite = [&](int f) {
    const size_t begin = static_cast<size_t>(f) * per_frame, end = begin + per_frame,
                 at = first_not_finite(values, begin, end);
    if (at != end) bad = at;
    return at == end;
  };
  RunResult run = replay_trajectory(sc, frames, c.save_every, c.name, finite);  // frames' data shared
  if (bad != std::numeric_limits<size_t>::max()) throw_not_finite(c.path, frames, c.save_every, bad);
  return run;
}

}  // namespace

Trajectory read_trajectory_file(const Scenario& sc, const Contender& c) {
  return read_trajectory_frames(sc, c, true);
}

RunResult read_own_run(const Scenario& sc, const Contender& c) {
  if (c.source == ContenderSource::trajectory) return replay_trajectory_file(sc, c);
  const std::string metrics = c.path + "/metrics.json";
  for (const char* name : {"/metrics.json", "/trajectory.npy", "/tracked.csv", "/series.csv"})
    if (!fs::exists(c.path + name))
      throw InputError(
          fmt::format("{}{}: missing: contender \"{}\" names {} as a run folder (polywall.save_run "
                      "or polywall run writes one)",
                      c.path, name, c.name, c.path));
  RunResult run = *read_run_header(metrics, sc, c.method, true);
  if (run.steps != sc.steps)
    throw InputError(
        fmt::format("{}: {} steps, the scenario {} has {}", metrics, run.steps, sc.source, sc.steps));
  run.contender = c.name;
  read_trajectory_npy(c.path + "/trajectory.npy", sc, run);
  read_tracked_csv(c.path + "/tracked.csv", run);
  read_series_csv(c.path + "/series.csv", run);
  std::vector<int> ids;
  for (const TrackedSeries& t : run.tracked) ids.push_back(t.id);
  if (ids != sc.tracked)
    throw InputError(fmt::format("{}/tracked.csv: tracks robots {}, the scenario {} tracks {}", c.path,
                                 fmt::join(ids, ","), sc.source, fmt::join(sc.tracked, ",")));
  run.metrics.has_pressure = fs::exists(c.path + "/pressure.npy");
  run.metrics.has_safety = fs::exists(c.path + "/correction.npy");
  run.metrics.has_liveness = fs::exists(c.path + "/deadlock.npy");
  if (run.metrics.has_pressure) read_pressure_npy(c.path + "/pressure.npy", sc, run);
  if (run.metrics.has_safety) read_correction_npy(c.path + "/correction.npy", sc, run);
  if (run.metrics.has_liveness) read_deadlock_npy(c.path + "/deadlock.npy", sc, run);
  return run;
}

}  // namespace polywall::store
