#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <optional>
#include <string>

#include "python/bindings.h"
#include "sweep/sweep.h"

namespace py = pybind11;

namespace polywall::python {

namespace {

// Hands the sweep's progress to Python under the GIL. The engine calls it from its worker threads and does
// not expect it to throw, so a Python exception is kept, the callback goes quiet, and the exception is
// raised once run_sweep has returned.
class SweepRelay {
 public:
  explicit SweepRelay(py::object callback) : callback_(std::move(callback)) {}

  void operator()(sweep::SweepEvent, const sweep::SweepProgress& c) {
    if (callback_.is_none() || failed_) return;
    py::gil_scoped_acquire gil;
    try {
      callback_(c.simulated + c.failed, c.to_simulate);
    } catch (py::error_already_set& e) {
      error_ = std::move(e);
      failed_ = true;
    }
  }
  void raise_if_failed() {
    if (error_) throw *error_;
  }

 private:
  py::object callback_;
  std::atomic<bool> failed_{false};
  std::optional<py::error_already_set> error_;
};

py::dict summary_dict(const sweep::SweepSummary& s) {
  py::dict out;
  out["dir"] = s.dir;
  out["results_csv"] = s.results_csv;
  out["planned"] = s.counts.planned;
  out["found_done"] = s.counts.found_done;
  out["simulated"] = s.counts.simulated;
  out["diverged"] = s.counts.diverged;
  return out;
}

py::dict run(const std::string& path, const std::optional<std::string>& out, int jobs, bool force,
             const py::object& progress) {
  if (jobs < 0) throw ScenarioError(fmt::format("jobs={}: expected 0 (one per core) or more", jobs));
  sweep::SweepOptions opt;
  opt.sweep_file = path;
  opt.out_dir = out.value_or("");
  opt.jobs = jobs;
  opt.force = force;
  SweepRelay relay(progress);
  sweep::SweepSummary summary;
  {
    py::gil_scoped_release release;
    summary =
        sweep::run_sweep(opt, [&relay](sweep::SweepEvent e, const sweep::SweepProgress& c) { relay(e, c); });
  }
  relay.raise_if_failed();
  return summary_dict(summary);
}

}  // namespace

void add_sweep(py::module_& m) {
  m.def("sweep", &run, py::arg("path"), py::kw_only(), py::arg("out") = py::none(), py::arg("jobs") = 0,
        py::arg("force") = false, py::arg("progress") = py::none(),
        R"(Runs a sweep file with the engine of `polywall sweep`, and returns where its tables are.

path: the sweep's JSON file (see `polywall sweep --help`).
out: its folder (default out/sweeps/<name>): plan.json, runs/<2 hex>/<id>/, results.csv, timings.csv; the
    same files, and the same results.csv bytes, as `polywall sweep PATH --out OUT`.
jobs: simulations at once (0: one per core); the results do not depend on it.
force: simulate again the runs already done (by default a sweep resumes where it stopped).
progress: a callable receiving (runs done, runs to simulate) as runs finish. The engine cannot be
    interrupted: an exception raised in it is raised once the sweep has finished, and the callback is
    not called again. A stopped process leaves a sweep that resumes.

Returns {'dir', 'results_csv', 'planned', 'found_done', 'simulated', 'diverged'}. The GIL is
released while the sweep runs. Raises ScenarioError for a bad sweep file or scenario, and
RuntimeError when runs fail or the folder cannot be written (with the command line's message).)");
}

}  // namespace polywall::python
