// Where `polywall report` spends its time, phase by phase (printed at the end and shown in the footer).
#pragma once

#include <chrono>

namespace polywall::report {

// Seconds spent in each phase of `polywall report`.
struct PhaseTimes {
  double simulate = 0, render = 0, plot = 0, encode = 0, write = 0;
};

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace polywall::report
