#include "sim/contenders.h"

#include <fmt/format.h>

#include "sim/side_by_side.h"

namespace polywall {

std::vector<RunResult> simulate_contenders(const Scenario& sc, const std::vector<Contender>& contenders,
                                           const std::function<RunOptions(const Contender&)>& options_for,
                                           int threads) {
  const int count = static_cast<int>(contenders.size());
  // Each contender runs the scenario it amounts to; those must outlive the runs.
  std::vector<Scenario> alone;
  std::vector<RunOptions> options;
  for (const Contender& c : contenders) {
    alone.push_back(contender_scenario(sc, c));
    options.push_back(options_for(c));
  }
  std::vector<RunResult> results(contenders.size());
  // A failure names its contender when the name is not the method's, which the message already names.
  const auto named = [&](int i, const SimulationError& e) {
    if (contenders[i].name == method_name(contenders[i].method)) return SimulationError(e.what());
    return SimulationError(fmt::format("contender {}: {}", contenders[i].name, e.what()));
  };
  run_side_by_side(count, threads, [&](int i, int t) {
    try {
      results[i] = simulate(alone[i], contenders[i].method, options[i], t);
    } catch (const SimulationError& e) {
      throw named(i, e);
    }
    results[i].contender = contenders[i].name;
  });
  return results;
}

}  // namespace polywall
