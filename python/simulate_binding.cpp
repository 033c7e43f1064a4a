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
#include "sim/contenders.h"
#include "sim/run.h"

namespace py = pybind11;

namespace polywall::python {

namespace {

// The contenders `method` names: one name or a list, each a contender's (a scenario without contenders
// names them after its methods), or None for all of them, in the scenario's order.
std::vector<Contender> select_contenders(const Scenario& sc, const py::object& method) {
  if (method.is_none()) return sc.contenders;
  std::vector<std::string> names;
  if (py::isinstance<py::str>(method))
    names.push_back(method.cast<std::string>());
  else
    names = method.cast<std::vector<std::string>>();
  std::vector<std::string> known;
  for (const Contender& c : sc.contenders) known.push_back(c.name);
  std::vector<Contender> out;
  for (const std::string& name : names) {
    if (const Contender* c = find_contender(sc, name)) {
      out.push_back(*c);
      continue;
    }
    const std::optional<Method> m = parse_method(name);
    if (m && !sc.named_contenders && !sc.has_method(*m))
      throw ScenarioError(
          fmt::format("method '{}': {} defines no methods.{} parameters", name, sc.source, name));
    if (!sc.named_contenders) {
      const std::string near = nearest_word(name, {"potential", "polygon_wall"});
      throw ScenarioError(fmt::format("method '{}': expected potential or polygon_wall{}", name,
                                      near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
    }
    const std::string near = nearest_word(name, known);
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ScenarioError(fmt::format("contender '{}': {} has no such contender (it has {}){}", name, sc.source,
                                    list, near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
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
  ProgressRelay(py::object callback, const std::vector<Contender>& contenders, int steps)
      : callback_(std::move(callback)),
        done_(contenders.size(), 0),
        total_(static_cast<long long>(steps) * static_cast<long long>(contenders.size())) {}

  // Contender `index` has done `done` of its `total` steps.
  void operator()(size_t index, int done, int total) {
    if (stopped_) throw Stopped{};
    const auto now = Clock::now().time_since_epoch().count();
    if (done < total && now < next_) return;
    next_ = now + std::chrono::duration_cast<Clock::duration>(kProgressInterval).count();
    py::gil_scoped_acquire gil;
    if (stopped_) throw Stopped{};
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      done_[index] = done;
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
  std::vector<long long> done_;  // steps done per contender, in their order
  long long total_;
  std::atomic<bool> stopped_{false};
  std::optional<py::error_already_set> error_;
};

py::object simulate(const PyScenario& s, const py::object& method, std::optional<int> steps, int save_every,
                    int threads, const py::object& progress) {
  const Scenario& sc = s.scenario;
  const std::vector<Contender> contenders = select_contenders(sc, method);
  if (steps && *steps < 0) throw ScenarioError(fmt::format("steps={}: expected 0 or more", *steps));
  if (save_every < 1) throw ScenarioError(fmt::format("save_every={}: expected 1 or more", save_every));
  if (threads < 0) throw ScenarioError(fmt::format("threads={}: expected 0 (one per core) or more", threads));
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress must be a callable taking (steps done, steps total), or None");

  RunOptions opt;
  opt.steps = steps.value_or(sc.steps);
  opt.save_every = save_every;
  ProgressRelay relay(progress, contenders, *opt.steps);

  std::vector<RunResult> runs;
  try {
    py::gil_scoped_release release;
    runs = simulate_contenders(
        sc, contenders,
        [&](const Contender& c) {
          RunOptions o = opt;
          o.progress = [&relay, i = static_cast<size_t>(&c - contenders.data())](
                           Method, int done, int total) { relay(i, done, total); };
          return o;
        },
        threads);
  } catch (const Stopped&) {
    relay.raise_if_stopped();
    throw;
  }
  py::dict out;
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string name = runs[i].contender;
    out[py::str(name)] = make_result(contender_scenario(sc, contenders[i]), std::move(runs[i]));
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
        R"(Simulates a scenario's contenders, one or several side by side, as `polywall run` does.

method: a contender's name returns its Result (a scenario without `contenders` names them after its
    methods: 'potential' or 'polygon_wall'); a list of names, or None (every contender, in the
    scenario's order), returns a dict {name: Result}.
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
