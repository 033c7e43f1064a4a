#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "python/bindings.h"
#include "python/controller.h"
#include "python/result.h"
#include "scenario/contenders.h"
#include "scenario/text.h"
#include "sim/contenders.h"
#include "sim/forces.h"
#include "sim/run.h"

namespace py = pybind11;

namespace polywall::python {

namespace {

// The contenders `method` names: one name or a list, each a contender's (a scenario without contenders
// names them after its methods), or None for all of them, in the scenario's order.
std::vector<Contender> select_contenders(const Scenario& sc, const py::object& method) {
  if (method.is_none()) {  // every contender polywall simulates: a run or trajectory of your own is read
    std::vector<Contender> out;
    for (const Contender& c : sc.contenders)
      if (c.simulated()) out.push_back(c);
    return out;
  }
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
      if (!c->simulated())
        throw ScenarioError(fmt::format("contender '{}': {} reads it from {}: there is nothing to simulate",
                                        name, sc.source, c->path));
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

// A controller's run (python/controller.h), named `name`.
py::object simulate_own(const Scenario& sc, const py::object& method, const py::object& controller,
                        const py::object& name, int steps, int save_every, std::optional<double> range,
                        const py::object& progress) {
  if (!method.is_none())
    throw ScenarioError("method and controller: give one of them (the controller is the method)");
  if (!PyCallable_Check(controller.ptr()))
    throw py::type_error("controller must be a callable taking a ControllerState and returning (N, 2)");
  const std::string label = name.is_none() ? "controller" : name.cast<std::string>();
  if (const std::string problem = contender_name_problem(label); !problem.empty())
    throw ScenarioError(fmt::format("name=\"{}\": {}", label, problem));
  const double neighbour_range = range.value_or(repulsion_cutoff(sc.control));
  if (!(neighbour_range > 0) || !std::isfinite(neighbour_range))
    throw ScenarioError(
        fmt::format("neighbour_range={}: expected a finite distance above 0", neighbour_range));
  return make_result(
      sc, simulate_controller(sc, controller, label, steps, save_every, neighbour_range, progress));
}

py::object simulate(const PyScenario& s, const py::object& method, std::optional<int> steps, int save_every,
                    int threads, const py::object& progress, const py::object& controller,
                    const py::object& name, std::optional<double> neighbour_range) {
  const Scenario& sc = s.scenario;
  if (steps && *steps < 0) throw ScenarioError(fmt::format("steps={}: expected 0 or more", *steps));
  if (save_every < 1) throw ScenarioError(fmt::format("save_every={}: expected 1 or more", save_every));
  if (threads < 0) throw ScenarioError(fmt::format("threads={}: expected 0 (one per core) or more", threads));
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress must be a callable taking (steps done, steps total), or None");
  if (!controller.is_none())
    return simulate_own(sc, method, controller, name, steps.value_or(sc.steps), save_every, neighbour_range,
                        progress);
  if (!name.is_none() || neighbour_range) throw ScenarioError("name and neighbour_range go with controller=");
  const std::vector<Contender> contenders = select_contenders(sc, method);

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
  add_controller(m);
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("method") = py::none(), py::kw_only(),
        py::arg("steps") = py::none(), py::arg("save_every") = 1, py::arg("threads") = 0,
        py::arg("progress") = py::none(), py::arg("controller") = py::none(), py::arg("name") = py::none(),
        py::arg("neighbour_range") = py::none(),
        R"(Simulates a scenario's contenders, one or several side by side, as `polywall run` does, or a
controller of your own.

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
controller: your own method (docs/python.md, "Your own controller"): f(state) is called once a step
    with a ControllerState and returns the nominal input, an (N, 2) float array; control.safety filters
    it and control.guidance steers state.goal, as for any method. Returns one Result. A bad return
    (another shape, NaN or inf) or an exception in f stops the run with SimulationError naming the step
    (the exception as its __cause__). The GIL is held; the run is on one thread.
name: the controller's contender name (1 to 40 of a-z, 0-9, '_', '-'; default 'controller'): its
    folder (save_run), column and caption.
neighbour_range: state.neighbour_index lists the pairs within it; default min(S, 6 sigma_c), the
    Gaussian repulsion's reach.

The GIL is released while simulating: other Python threads keep running. Deterministic: the same
scenario and arguments give the same bits as `polywall run`. Raises ScenarioError for bad arguments and
SimulationError when a run diverges.)");
}

}  // namespace polywall::python
