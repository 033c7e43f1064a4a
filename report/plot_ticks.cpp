#include "report/plot_ticks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace polywall::report {

std::string format_tick(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, std::max(decimals, 0));
  if (s.find_first_not_of("-0.") == std::string::npos)
    return decimals > 0 ? fmt::format("{:.{}f}", 0.0, decimals) : "0";
  return s;
}

Ticks linear_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) {
    // A flat series: give it a unit-wide (or 10%-wide) window so it sits mid-axis.
    const double pad = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
  target = std::max(target, 2);
  // Heckbert rounds the range to a nice number before dividing it; dividing the raw range instead keeps
  // the tick count nearer the target (0..3000 gets steps of 500, not 1000).
  const double d = nice_number((hi - lo) / (target - 1), true);
  // Ticks are whole multiples of d, computed from integers so 0.1 * 3 prints as 0.3, not 0.30000000000000004.
  const long long i0 = static_cast<long long>(std::floor(lo / d + 1e-9));
  const long long i1 = static_cast<long long>(std::ceil(hi / d - 1e-9));
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(d) + 1e-9)));
  Ticks t;
  t.step = d;
  for (long long i = i0; i <= i1; ++i) {
    const double v = static_cast<double>(i) * d;
    t.values.push_back(v);
    t.labels.push_back(format_tick(v, decimals));
  }
  t.lo = t.values.front();
  t.hi = t.values.back();
  return t;
}

Ticks log_ticks(double lo, double hi) {
  const int e0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  const int e1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  // Up to 3.5 decades, 1-2-5 labels stay at least a fifth of a decade apart; beyond, decades only.
  const bool dense = std::log10(hi / lo) <= 3.5;
  std::vector<double> cand;
  for (int e = e0; e <= e1; ++e) {
    const double p = std::pow(10.0, e);
    if (dense)
      for (double m : {1.0, 2.0, 5.0}) cand.push_back(m * p);
    else
      cand.push_back(p);
  }
  // A log axis keeps its data range (widening to whole decades would waste up to half the height);
  // only when fewer than two ticks fall inside does it widen to the enclosing ones.
  Ticks t;
  t.lo = lo;
  t.hi = hi;
  std::vector<double> inside;
  for (double c : cand)
    if (c >= lo * (1 - 1e-9) && c <= hi * (1 + 1e-9)) inside.push_back(c);
  if (inside.size() < 2) {
    inside.clear();
    size_t a = 0, b = cand.size() - 1;
    for (size_t i = 0; i < cand.size(); ++i)
      if (cand[i] <= lo * (1 + 1e-9)) a = i;
    for (size_t i = cand.size(); i-- > 0;)
      if (cand[i] >= hi * (1 - 1e-9)) b = i;
    inside.assign(cand.begin() + static_cast<long>(a), cand.begin() + static_cast<long>(b) + 1);
    t.lo = std::min(lo, inside.front());
    t.hi = std::max(hi, inside.back());
  }
  for (double v : inside) {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(v) + 1e-9)));
    t.values.push_back(v);
    t.labels.push_back(format_tick(v, decimals));
  }
  return t;
}

}  // namespace polywall::report
