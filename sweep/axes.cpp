#include "sweep/axes.h"

#include <cmath>

namespace polywall::sweep {

const char* scale_name(AxisScale scale) {
  switch (scale) {
    case AxisScale::linear:
      return "linear";
    case AxisScale::log:
      return "log";
    case AxisScale::list:
      break;
  }
  return "list";
}

std::vector<double> expand_range(double from, double to, int num, AxisScale scale) {
  std::vector<double> out(static_cast<size_t>(num));
  for (int i = 0; i < num; ++i) {
    const double t = static_cast<double>(i) / (num - 1);
    out[i] = scale == AxisScale::log ? from * std::pow(to / from, t) : from + (to - from) * t;
  }
  out.front() = from;
  out.back() = to;
  return out;
}

}  // namespace polywall::sweep
