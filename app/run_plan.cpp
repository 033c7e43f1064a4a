#include "app/run_plan.h"

#include <fmt/format.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <fstream>

#include "app/cli.h"
#include "sim/run.h"

namespace polywall::app {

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

// The smallest --save-every whose needs fit `budget`, or 0 when even one frame does not.
int fitting_save_every(const Scenario& sc, int steps, size_t methods, double budget, bool disk) {
  for (long long s = 1; s <= std::max(1, steps); s *= 2) {
    double need = disk ? (steps / s + 1.0) * sc.swarm.count() * 16.0 * methods
                       : estimate_run_bytes(sc, steps, static_cast<int>(s)) * methods;
    if (need <= budget) return static_cast<int>(s);
  }
  return 0;
}

}  // namespace

std::vector<Method> select_methods(const Scenario& sc, const std::string& choice) {
  if (choice == "both") return sc.methods();
  auto m = parse_method(choice);
  if (!m) throw InputError(fmt::format("--method {}: expected potential, polygon_wall or both", choice));
  if (!sc.has_method(*m))
    throw InputError(
        fmt::format("--method {}: {} defines no methods.{} parameters", choice, sc.source, choice));
  return {*m};
}

void check_resources(const Scenario& sc, int steps, int save_every, size_t methods,
                     const std::string& out_dir) {
  // Keep a quarter of the memory for everything else on the machine.
  const double mem = 0.75 * available_memory_bytes();
  const double need = estimate_run_bytes(sc, steps, save_every) * static_cast<double>(methods);
  if (need > mem) {
    std::string fix;
    if (int s = fitting_save_every(sc, steps, methods, mem, false)) {
      fix = fmt::format("--save-every {} would fit", s);
    } else {
      // The per-step series alone are too long: say how many steps would fit.
      long long lo = 0, hi = steps;
      while (lo < hi) {
        long long mid = (lo + hi + 1) / 2;
        if (estimate_run_bytes(sc, static_cast<int>(mid), steps) * methods <= mem)
          lo = mid;
        else
          hi = mid - 1;
      }
      fix = lo > 0 ? fmt::format("at most --steps {} with a large --save-every would fit", lo)
                   : std::string("even one step does not fit: use fewer robots");
    }
    throw InputError(fmt::format("{}: {} robots x {} steps needs about {} of memory, {} available; {}",
                                 sc.source, sc.swarm.count(), steps, gb(need), gb(mem), fix));
  }
  if (out_dir.empty()) return;
  const double disk = available_disk_bytes(out_dir);
  const double frames = steps / std::max(1, save_every) + 1.0;
  const double write =
      (frames * sc.swarm.count() * 16.0 + (steps + 1.0) * 20 * (1 + 5.0 * sc.tracked.size())) *
      static_cast<double>(methods);
  if (disk >= 0 && write > disk) {
    int s = fitting_save_every(sc, steps, methods, disk, true);
    throw InputError(fmt::format(
        "{}: the outputs need about {} of disk, {} free in {}; {}", sc.source, gb(write), gb(disk), out_dir,
        s ? fmt::format("--save-every {} would fit", s) : std::string("free some space")));
  }
}

}  // namespace polywall::app
