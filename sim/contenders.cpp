#include "sim/contenders.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <thread>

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
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Each contender gets an equal share of the threads, the first ones one more when they do not divide;
  // within a contender they split its steps (Simulation), which never changes its bits.
  const auto share = [&](int i) { return std::max(1, threads / count + (i < threads % count ? 1 : 0)); };
  const auto run = [&](int i, int t) {
    results[i] = simulate(alone[i], contenders[i].method, options[i], t);
    results[i].contender = contenders[i].name;
  };
  // A failure names its contender when the name is not the method's, which the message already names.
  const auto named = [&](int i, const SimulationError& e) {
    if (contenders[i].name == method_name(contenders[i].method)) return SimulationError(e.what());
    return SimulationError(fmt::format("contender {}: {}", contenders[i].name, e.what()));
  };
  if (threads == 1 || count < 2) {
    for (int i = 0; i < count; ++i) try {
        run(i, threads);
      } catch (const SimulationError& e) {
        throw named(i, e);
      }
    return results;
  }
  // A failure is carried out of its thread and rethrown here, once every thread has stopped.
  std::vector<std::exception_ptr> failures(contenders.size());
  std::vector<std::thread> pool;
  for (int i = 0; i < count; ++i)
    pool.emplace_back([&, i] {
      try {
        run(i, share(i));
      } catch (const SimulationError& e) {
        failures[i] = std::make_exception_ptr(named(i, e));
      } catch (...) {
        failures[i] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
  return results;
}

}  // namespace polywall
