#include <fmt/format.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <vector>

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

// The scenario as each contender alone runs it: its own control decides what a run keeps (the MPS pressure,
// the filter's correction, the navigation field).
std::vector<Scenario> contender_views(const Scenario& sc, const std::vector<Contender>& contenders) {
  std::vector<Scenario> out;
  for (const Contender& c : contenders) out.push_back(contender_scenario(sc, c));
  return out;
}

double memory_need(const std::vector<Scenario>& views, int steps, int save_every, FrameStorage frames) {
  double sum = 0;
  for (const Scenario& v : views) sum += estimate_run_bytes(v, steps, save_every, frames);
  return sum;
}

// What the runs write: trajectory.npy, tracked.csv and series.csv, and pressure.npy, correction.npy and
// deadlock.npy (one float64 a robot and kept frame each) for a contender whose control makes them.
double disk_need(const std::vector<Scenario>& views, int steps, int save_every) {
  double sum = 0;
  for (const Scenario& v : views) {
    const double per_frame = v.swarm.count() * 8.0;
    const double frame_count = steps / std::max(1, save_every) + 1.0;
    const int extra = (v.control.collision.law == CollisionLaw::mps) +
                      (v.control.safety.filter == SafetyFilter::barrier) +
                      (v.control.liveness.rule != LivenessRule::none);
    sum += frame_count * per_frame * (2 + extra) + (steps + 1.0) * 20 * (4 + 5.0 * v.tracked.size());
  }
  return sum;
}

// The smallest --save-every whose needs fit `budget`, or 0 when none does (a streamed run's memory does not
// depend on it).
int fitting_save_every(const std::vector<Scenario>& views, int steps, double budget, bool disk,
                       FrameStorage frames) {
  for (long long s = 1; s <= std::max(1, steps); s *= 2) {
    const double need = disk ? disk_need(views, steps, static_cast<int>(s))
                             : memory_need(views, steps, static_cast<int>(s), frames);
    if (need <= budget) return static_cast<int>(s);
  }
  return 0;
}

// The most steps whose memory fits `budget` at the largest stride, or 0.
long long fitting_steps(const std::vector<Scenario>& views, int steps, double budget, FrameStorage frames) {
  long long lo = 0, hi = steps;
  while (lo < hi) {
    long long mid = (lo + hi + 1) / 2;
    if (memory_need(views, static_cast<int>(mid), static_cast<int>(mid), frames) <= budget)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

}  // namespace

double memory_budget_bytes() { return 0.75 * available_memory_bytes(); }

double contenders_run_bytes(const Scenario& sc, const std::vector<Contender>& contenders, int steps,
                            int save_every, FrameStorage frames) {
  return memory_need(contender_views(sc, contenders), steps, save_every, frames);
}

double contenders_disk_bytes(const Scenario& sc, const std::vector<Contender>& contenders, int steps,
                             int save_every) {
  return disk_need(contender_views(sc, contenders), steps, save_every);
}

void check_resources(const Scenario& sc, const std::vector<Contender>& contenders, int steps, int save_every,
                     const std::string& out_dir, FrameStorage frames) {
  const std::vector<Scenario> views = contender_views(sc, contenders);
  // Keep a quarter of the memory for everything else on the machine.
  const double mem = memory_budget_bytes();
  const double need = memory_need(views, steps, save_every, frames);
  if (need > mem) {
    std::string fix;
    if (int s = fitting_save_every(views, steps, mem, false, frames)) {
      fix = fmt::format("--save-every {} would fit", s);
    } else {
      // The working state and the per-step series alone are too large: say how many steps would fit.
      const long long lo = fitting_steps(views, steps, mem, frames);
      const char* stride = frames == FrameStorage::memory ? " with a large --save-every" : "";
      fix = lo > 0 ? fmt::format("at most --steps {}{} would fit", lo, stride)
                   : std::string("even one step does not fit: use fewer robots");
    }
    throw InputError(fmt::format("{}: {} robots x {} steps needs about {} of memory, {} available; {}",
                                 sc.source, sc.swarm.count(), steps, gb(need), gb(mem), fix));
  }
  if (out_dir.empty()) return;
  const double disk = available_disk_bytes(out_dir);
  const double write = disk_need(views, steps, save_every);
  if (disk >= 0 && write > disk) {
    int s = fitting_save_every(views, steps, disk, true, frames);
    throw InputError(fmt::format(
        "{}: the outputs need about {} of disk, {} free in {}; {}", sc.source, gb(write), gb(disk), out_dir,
        s ? fmt::format("--save-every {} would fit", s) : std::string("free some space")));
  }
}

void check_fresh_runs(const Scenario& sc, const std::vector<Contender>& contenders, int save_every,
                      const std::string& dir) {
  if (contenders.empty()) return;
  const std::vector<Scenario> views = contender_views(sc, contenders);
  const double mem = memory_budget_bytes();
  const double need = memory_need(views, sc.steps, save_every, FrameStorage::memory);
  if (need <= mem) return;
  // `polywall run` streams its frames to files, which this command then reads frame by frame.
  const bool streamed_fits = memory_need(views, sc.steps, save_every, FrameStorage::streamed) <= mem;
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
