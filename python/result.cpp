#include "python/result.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "store/run_files.h"
#include "store/store.h"

namespace py = pybind11;

namespace polywall::python {

namespace {

// A read-only array over memory `owner` keeps alive: the result's arrays are shared, not copied, so a
// write through one of them would change every later read.
py::array view(const py::object& owner, const double* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::array vector_view(const py::object& owner, const Eigen::VectorXd& v) {
  return view(owner, v.data(), {v.size()}, {static_cast<py::ssize_t>(sizeof(double))});
}

py::array trajectory(const py::object& self) {
  const RunResult& r = self.cast<const PyResult&>().run;
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  // Frame f is x1 y1 x2 y2 ...: C order (frames, N, 2), frame_stride() doubles from one frame to the next.
  return view(self, r.trajectory.data(), {r.frames(), r.robots(), 2},
              {static_cast<py::ssize_t>(r.trajectory.frame_stride()) * d, 2 * d, d});
}

py::dict tracked(const py::object& self) {
  const RunResult& r = self.cast<const PyResult&>().run;
  py::dict out;
  for (const TrackedSeries& t : r.tracked) {
    py::dict one;
    const Eigen::MatrixXd& nd = t.neighbour_distance;
    for (size_t j = 0; j < t.neighbours.size(); ++j) {
      const double* column =
          nd.data() + static_cast<Eigen::Index>(j) * nd.rows();  // contiguous in column-major
      one[py::int_(t.neighbours[j])] =
          view(self, column, {nd.rows()}, {static_cast<py::ssize_t>(sizeof(double))});
    }
    one["wall"] = vector_view(self, t.wall_distance);
    out[py::int_(t.id)] = one;
  }
  return out;
}

// (frames, N) of a value per robot and kept frame (RunResult::pressure, ::correction): frame f is column f
// of the N x frames matrix, contiguous in column-major; None when the run has none.
py::object frame_values(const py::object& self, const Eigen::MatrixXd& v) {
  if (v.size() == 0) return py::none();
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return view(self, v.data(), {v.cols(), v.rows()}, {static_cast<py::ssize_t>(v.rows()) * d, d});
}

py::object pressure(const py::object& self) {
  return frame_values(self, self.cast<const PyResult&>().run.pressure);
}

py::object correction(const py::object& self) {
  return frame_values(self, self.cast<const PyResult&>().run.correction);
}

py::dict series(const py::object& self) {
  const StepSeries& s = self.cast<const PyResult&>().run.series;
  py::dict out;
  out["min_pair_distance"] = vector_view(self, s.min_pair_distance);
  out["min_wall_distance"] = vector_view(self, s.min_wall_distance);
  out["formation_rms"] = vector_view(self, s.formation_rms);
  return out;
}

}  // namespace

py::object make_result(const Scenario& scenario, RunResult run) {
  // metrics.json's own text, read back by Python's json: the same keys, values and order as the file.
  py::object metrics =
      py::module_::import("json").attr("loads")(store::metrics_to_json(scenario, run).dump());
  return py::cast(PyResult{std::move(run), std::move(metrics), std::make_shared<const Scenario>(scenario)});
}

void add_result(py::module_& m) {
  m.def(
      "save_run",
      [](const PyResult& r, const std::string& dir) {
        store::write_runs(dir, *r.scenario, {r.run}, true);
        return store::contender_dir(dir, run_name(r.run));
      },
      py::arg("result"), py::arg("dir"),
      R"(Writes a Result as `polywall run` writes a run: DIR/<result.name>/ with trajectory.npy,
tracked.csv, series.csv, metrics.json (and pressure.npy or correction.npy where the run has them),
each file atomically, and DIR/summary.json, which keeps the runs already saved there (of the same
scenario: saving into a folder of another scenario's runs is a ScenarioError). Returns the run's folder, which a scenario's contenders
can name as {"name": ..., "run": "<that folder>"} (docs/scenarios.md, "Your own method"). Raises
ScenarioError when DIR can't be written.)");
  py::class_<PyResult>(
      m, "Result",
      "One method's run, as simulate returns it. Its arrays are read-only numpy views of the "
      "run's own memory (no copy); .copy() one to change it.")
      .def_property_readonly(
          "method", [](const PyResult& r) { return std::string(method_name(r.run.method)); },
          "'potential' or 'polygon_wall'.")
      .def_property_readonly(
          "name", [](const PyResult& r) { return run_name(r.run); },
          "The contender's name (its folder, column and caption): the method's for a built-in run, "
          "simulate(name=...) for a controller's.")
      .def_property_readonly(
          "steps", [](const PyResult& r) { return r.run.steps; }, "K: steps simulated.")
      .def_property_readonly(
          "save_every", [](const PyResult& r) { return r.run.save_every; },
          "S: trajectory frame f holds the positions after f*S steps.")
      .def_property_readonly(
          "seconds", [](const PyResult& r) { return r.run.seconds; },
          "Wall time of the simulation, in seconds.")
      .def_property_readonly("trajectory", &trajectory,
                             "float64 array (floor(K/S)+1, N, 2): the positions after 0, S, 2S, ... steps; "
                             "robot id i is index i-1. The same bytes as trajectory.npy of `polywall run`.")
      .def_property_readonly("pressure", &pressure,
                             "float64 array (floor(K/S)+1, N): the MPS pressure P_i (clamped) of the step "
                             "that starts from each frame of trajectory, as pressure.npy of `polywall run`; "
                             "None with the Gaussian repulsion (control.collision).")
      .def_property_readonly(
          "correction", &correction,
          "float64 array (floor(K/S)+1, N): the safety filter's correction |u_i - u_nom_i| "
          "of the step that starts from each frame of trajectory, as correction.npy of "
          "`polywall run`; None without the filter (control.safety).")
      .def_property_readonly(
          "tracked", &tracked,
          "{robot id: {neighbour id: distance, ..., 'wall': signed distance to the nearest "
          "obstacle}} for each tracked robot, each a float64 array of K+1 steps (the "
          "columns of tracked.csv).")
      .def_property_readonly("series", &series,
                             "{'min_pair_distance', 'min_wall_distance', 'formation_rms'}: float64 arrays of "
                             "K+1 steps (the comparison plots' curves; min_wall_distance is inf without "
                             "obstacles).")
      .def_property_readonly(
          "metrics", [](const PyResult& r) { return r.metrics; },
          "dict with exactly the keys and values of this method's metrics.json: every group of the "
          "metrics table (robot_robot, robot_obstacle, detour, formation_rms, stuck, behind, pressure, "
          "field, safety), a group null where it does not apply (pressure with the Gaussian law, safety "
          "without the filter).")
      .def("__repr__", [](const PyResult& r) {
        return fmt::format("<polywall.Result {}: {} robots, {} steps, {} frames>", run_name(r.run),
                           r.run.robots(), r.run.steps, r.run.frames());
      });
}

}  // namespace polywall::python
