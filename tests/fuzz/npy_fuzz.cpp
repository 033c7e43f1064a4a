// Fuzz target: reading back a run that `polywall run` left (metrics.json and trajectory.npy), as render
// and report do to reuse it. The input is metrics.json's text, a NUL byte, then trajectory.npy's bytes.
// Any input must give nothing (another scenario's run), an InputError, or a run of the described shape.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/error.h"
#include "store/run_files.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/scratch_dir.h"

namespace {

namespace fs = std::filesystem;

const polywall::Scenario& scenario() {
  static const polywall::Scenario sc = polywall::load_scenario(POLYWALL_FUZZ_NPY_SCENARIO);
  return sc;
}

// The run folder: a finished run as far as its status goes, since the reader's own checks are what
// is fuzzed.
const fs::path& run_dir() {
  static const ScratchDir dir("npy");
  static const bool ready = [] {
    fs::create_directories(dir.path / "polygon_wall");
    return bool(std::ofstream(dir.path / "status.json") << R"({"command": "run", "exit_status": 0})");
  }();
  FUZZ_CHECK(ready);
  return dir.path;
}

void put(const fs::path& path, const char* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  FUZZ_CHECK(out.good());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* bytes = reinterpret_cast<const char*>(data);
  const char* split = std::find(bytes, bytes + size, '\0');
  const std::size_t metrics_size = static_cast<std::size_t>(split - bytes);
  const fs::path sub = run_dir() / "polygon_wall";
  put(sub / "metrics.json", bytes, metrics_size);
  const std::size_t npy_at = std::min(size, metrics_size + 1);
  put(sub / "trajectory.npy", bytes + npy_at, size - npy_at);
  std::optional<polywall::RunResult> run;
  try {
    // What store::find_run does with a run's metrics.json and trajectory.npy.
    run = polywall::store::read_run_header((sub / "metrics.json").string(), scenario(),
                                           polywall::Method::polygon_wall);
    if (run) polywall::store::read_trajectory_npy((sub / "trajectory.npy").string(), scenario(), *run);
  } catch (const polywall::InputError&) {
    return 0;
  }
  if (!run) return 0;
  FUZZ_CHECK(run->robots() == scenario().swarm.count());
  FUZZ_CHECK(run->save_every >= 1 && run->frames() == run->steps / run->save_every + 1);
  FUZZ_CHECK(static_cast<std::size_t>(run->frames()) * static_cast<std::size_t>(run->robots()) * 2 *
                 sizeof(double) <=
             size);
  return 0;
}
