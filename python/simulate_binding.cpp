#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "python/bindings.h"
#include "python/result.h"
#include "scenario/text.h"
#include "sim/run.h"

namespace py = pybind11;

namespace polywall::python {

namespace {

std::vector<Method> select_methods(const Scenario& sc, const py::object& method) {
  if (method.is_none()) return sc.methods();
  std::vector<std::string> names;
  if (py::isinstance<py::str>(method))
    names.push_back(method.cast<std::string>());
  else
    names = method.cast<std::vector<std::string>>();
  std::vector<Method> out;
  for (const std::string& name : names) {
    const std::optional<Method> m = parse_method(name);
    if (!m) {
      const std::string near = nearest_word(name, {"potential", "polygon_wall"});
      throw ScenarioError(fmt::format("method '{}': expected potential or polygon_wall{}", name,
                                      near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
    }
    if (!sc.has_method(*m))
      throw ScenarioError(
          fmt::format("method '{}': {} defines no methods.{} parameters", name, sc.source, name));
    out.push_back(*m);
  }
  return out;
}

// Thrown through the simulation to stop it once the progress callback (or Ctrl-C) raised; the Python
// exception itself is kept and raised again once the run has unwound.
struct Stopped {};

// Carries sim's progress from the simulating threads to Python: the steps of every method added up,
// delivered under the GIL at most every kProgressInterval (and at each method's end), so that other Python
// threads rarely wait. Each delivery also lets Python see signals, so Ctrl-C stops a long run.
class ProgressRelay {
 public:
  ProgressRelay(py::object callback, const std::vector<Method>& methods, int steps)
      : callback_(std::move(callback)),
        methods_(methods),
        done_(methods.size(), 0),
        total_(static_cast<long long>(steps) * static_cast<long long>(methods.size())) {}

  void operator()(Method method, int done, int total) {
    if (stopped_) throw Stopped{};
    const auto now = Clock::now().time_since_epoch().count();
    if (done < total && now < next_) return;
    next_ = now + std::chrono::duration_cast<Clock::duration>(kProgressInterval).count();
    py::gil_scoped_acquire gil;
    if (stopped_) throw Stopped{};
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      for (size_t i = 0; i < methods_.size(); ++i)
        if (methods_[i] == method) done_[i] = done;
      long long sum = 0;
      for (long long d : done_) sum += d;
      if (!callback_.is_none()) callback_(sum, total_);
    } catch (py::error_already_set& e) {
      error_ = std::move(e);
      stopped_ = true;
      throw Stopped{};
    }
  }

  // Raises the callback's exception (the GIL held), if it stopped the run.
  void raise_if_stopped() {
    if (error_) throw *error_;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kProgressInterval{100};
  std::atomic<Clock::rep> next_{0};  // no delivery before this time, except a method's last
  py::object callback_;
  std::vector<Method> methods_;
  std::vector<long long> done_;  // steps done per method, in `methods_` order
  long long total_;
  std::atomic<bool> stopped_{false};
  std::optional<py::error_already_set> error_;
};

py::object simulate(const PyScenario& s, const py::object& method, std::optional<int> steps, int save_every,
                    int threads, const py::object& progress) {
  const Scenario& sc = s.scenario;
  const std::vector<Method> methods = select_methods(sc, method);
  if (steps && *steps < 0) throw ScenarioError(fmt::format("steps={}: expected 0 or more", *steps));
  if (save_every < 1) throw ScenarioError(fmt::format("save_every={}: expected 1 or more", save_every));
  if (threads < 0) throw ScenarioError(fmt::format("threads={}: expected 0 (one per core) or more", threads));
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress must be a callable taking (steps done, steps total), or None");

  RunOptions opt;
  opt.steps = steps.value_or(sc.steps);
  opt.save_every = save_every;
  ProgressRelay relay(progress, methods, *opt.steps);
  opt.progress = [&relay](Method m, int done, int total) { relay(m, done, total); };

  std::vector<RunResult> runs;
  try {
    py::gil_scoped_release release;
    runs = simulate_methods(sc, methods, opt, threads);
  } catch (const Stopped&) {
    relay.raise_if_stopped();
    throw;
  }
  py::dict out;
  for (RunResult& run : runs) {
    const std::string name = method_name(run.method);
    out[py::str(name)] = make_result(sc, std::move(run));
  }
  if (py::isinstance<py::str>(method)) return out[method];
  return out;
}

}  // namespace

void add_simulate(py::module_& m) {
  add_result(m);
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("method") = py::none(), py::kw_only(),
        py::arg("steps") = py::none(), py::arg("save_every") = 1, py::arg("threads") = 0,
        py::arg("progress") = py::none(),
        R"(Simulates a scenario with one obstacle method, or several side by side, as `polywall run` does.

method: 'potential' or 'polygon_wall' returns that method's Result; a list of them, or None (every
    method the scenario defines), returns a dict {method: Result}.
steps: simulate this many steps instead of the scenario's.
save_every: S; the trajectory keeps the positions after 0, S, 2S, ... steps. Metrics, tracked and
    series use every step whatever S is.
threads: threads in all (0: one per core), shared among the methods; threads beyond one per method
    split each method's step once it has 8,000 robots a thread. The results are the same bits whatever
    it says.
progress: a callable receiving (steps done, steps total), over all methods, now and then. An exception
    raised in it stops the run and comes out of simulate; so does Ctrl-C.

The GIL is released while simulating: other Python threads keep running. Deterministic: the same
scenario and arguments give the same bits as `polywall run`. Raises ScenarioError for bad arguments and
SimulationError when a run diverges.)");
}

}  // namespace polywall::python
