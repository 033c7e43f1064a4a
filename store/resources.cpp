#include <fmt/format.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "store/store.h"

namespace polywall::store {

namespace {

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return static_cast<double>(sysconf(_SC_AVPHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

double available_disk_bytes(const std::string& dir) {
  struct statvfs st;
  if (statvfs(dir.c_str(), &st) != 0) return -1;
  return static_cast<double>(st.f_bavail) * static_cast<double>(st.f_frsize);
}

std::string gb(double bytes) { return fmt::format("{:.2f} GB", bytes / 1e9); }

// The smallest --save-every whose needs fit `budget`, or 0 when none does (a streamed run's memory does not
// depend on it).
int fitting_save_every(const Scenario& sc, int steps, size_t methods, double budget, bool disk,
                       FrameStorage frames) {
  for (long long s = 1; s <= std::max(1, steps); s *= 2) {
    double need = disk ? (steps / s + 1.0) * sc.swarm.count() * 16.0 * methods
                       : estimate_run_bytes(sc, steps, static_cast<int>(s), frames) * methods;
    if (need <= budget) return static_cast<int>(s);
  }
  return 0;
}

// The most steps whose memory fits `budget` at the largest stride, or 0.
long long fitting_steps(const Scenario& sc, int steps, size_t methods, double budget, FrameStorage frames) {
  long long lo = 0, hi = steps;
  while (lo < hi) {
    long long mid = (lo + hi + 1) / 2;
    if (estimate_run_bytes(sc, static_cast<int>(mid), static_cast<int>(mid), frames) * methods <= budget)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

}  // namespace

double memory_budget_bytes() { return 0.75 * available_memory_bytes(); }

void check_resources(const Scenario& sc, int steps, int save_every, size_t methods,
                     const std::string& out_dir, FrameStorage frames) {
  // Keep a quarter of the memory for everything else on the machine.
  const double mem = memory_budget_bytes();
  const double need = estimate_run_bytes(sc, steps, save_every, frames) * static_cast<double>(methods);
  if (need > mem) {
    std::string fix;
    if (int s = fitting_save_every(sc, steps, methods, mem, false, frames)) {
      fix = fmt::format("--save-every {} would fit", s);
    } else {
      // The working state and the per-step series alone are too large: say how many steps would fit.
      const long long lo = fitting_steps(sc, steps, methods, mem, frames);
      const char* stride = frames == FrameStorage::memory ? " with a large --save-every" : "";
      fix = lo > 0 ? fmt::format("at most --steps {}{} would fit", lo, stride)
                   : std::string("even one step does not fit: use fewer robots");
    }
    throw InputError(fmt::format("{}: {} robots x {} steps needs about {} of memory, {} available; {}",
                                 sc.source, sc.swarm.count(), steps, gb(need), gb(mem), fix));
  }
  if (out_dir.empty()) return;
  const double disk = available_disk_bytes(out_dir);
  const double frame_count = steps / std::max(1, save_every) + 1.0;
  const double write =
      (frame_count * sc.swarm.count() * 16.0 + (steps + 1.0) * 20 * (4 + 5.0 * sc.tracked.size())) *
      static_cast<double>(methods);
  if (disk >= 0 && write > disk) {
    int s = fitting_save_every(sc, steps, methods, disk, true, frames);
    throw InputError(fmt::format(
        "{}: the outputs need about {} of disk, {} free in {}; {}", sc.source, gb(write), gb(disk), out_dir,
        s ? fmt::format("--save-every {} would fit", s) : std::string("free some space")));
  }
}

void check_fresh_runs(const Scenario& sc, int save_every, size_t methods, const std::string& dir) {
  if (methods == 0) return;
  const double mem = memory_budget_bytes();
  const double need =
      estimate_run_bytes(sc, sc.steps, save_every, FrameStorage::memory) * static_cast<double>(methods);
  if (need <= mem) return;
  // `polywall run` streams its frames to files, which this command then reads frame by frame.
  const bool streamed_fits =
      estimate_run_bytes(sc, sc.steps, save_every, FrameStorage::streamed) * static_cast<double>(methods) <=
      mem;
  throw InputError(fmt::format(
      "{}: simulating {} robots x {} steps here keeps every frame drawn in memory, about {}, {} available; "
      "{}",
      sc.source, sc.swarm.count(), sc.steps, gb(need), gb(mem),
      streamed_fits ? fmt::format("`polywall run {} --save-every {} --out {}` would fit: it writes the "
                                  "frames to files, and this command then reads them from there",
                                  sc.source, save_every, dir)
                    : std::string("even a streamed run does not fit: use fewer robots or steps")));
}

}  // namespace polywall::store
