#include "python/controller.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "sim/mps.h"
#include "sim/replay.h"
#include "sim/runaway.h"
#include "sim/safety.h"
#include "sim/simulation.h"

namespace py = pybind11;

namespace polywall::python {

namespace {

class PyController;

// What the controller sees of a step (docs/python.md, "Your own controller"). The positions, the last
// input and the obstacle distances are views bound once (their memory stays put for the run); the other
// helpers are measured on first access within the call (PyController's lazy getters) and are views of
// buffers the next step overwrites. `owner` is set only during the call: a helper asked for afterwards is
// a RuntimeError, not a read of a stale step.
struct ControllerState {
  int step = 0;
  int robots = 0;
  double neighbour_range = 0;
  py::object positions, last_input, obstacle_distance;
  PyController* owner = nullptr;
};

void make_read_only(py::array& a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

constexpr auto kDouble = static_cast<py::ssize_t>(sizeof(double));

// (N, 2) over a 2 x N column-major matrix (x1 y1 x2 y2 ...), which is C order already: no copy.
py::array points_view(const double* data, py::ssize_t n, py::handle base) {
  py::array a(py::dtype::of<double>(), {n, py::ssize_t{2}}, {2 * kDouble, kDouble}, data, base);
  make_read_only(a);
  return a;
}

py::array values_view(const double* data, py::ssize_t n, py::handle base) {
  py::array a(py::dtype::of<double>(), {n}, {kDouble}, data, base);
  make_read_only(a);
  return a;
}

// The first `count` ints of `buffer`, read-only.
py::array int_view(const py::array_t<int>& buffer, py::ssize_t count) {
  py::array a(py::dtype::of<int>(), {count}, {static_cast<py::ssize_t>(sizeof(int))}, buffer.data(), buffer);
  make_read_only(a);
  return a;
}

class PyController final : public NominalInput {
 public:
  PyController(const Scenario& sc, py::object f, double neighbour_range)
      : f_(std::move(f)),
        range_(neighbour_range),
        n_(sc.swarm.count()),
        filtered_(sc.control.safety.filter == SafetyFilter::barrier),
        formation_(2, n_),
        goal_(2, n_),
        wall_s_(Eigen::VectorXd::Constant(n_, std::numeric_limits<double>::infinity())),
        wall_n_(Eigen::Matrix2Xd::Zero(2, n_)),
        start_(py::array_t<int>(n_ + 1)),
        index_(py::array_t<int>(std::max(16, 8 * n_))) {
    // The metrics' pairs near (and the filter's reach, whose table reads them), as far as the
    // neighbour range only when none is that close: the closest pair of the whole neighbour range.
    const double near =
        std::max(metric_pass_near(sc), filtered_ ? safety_pair_reach(sc.control.safety) : 0.0);
    set_pass_reach(passes_, near, std::max(near, range_));
    neighbours_.skin = kMetricPassSkin * range_;
    ControllerState st;
    st.robots = n_;
    st.neighbour_range = range_;
    state_ = py::cast(std::move(st));
    state_ptr_ = state_.cast<ControllerState*>();
  }

  // The run's memory, which the views keep alive (python/controller.cpp, simulate_controller).
  void set_keeper(py::handle keeper) {
    keeper_ = keeper;
    formation_view_ = points_view(formation_.data(), n_, keeper_);
    goal_view_ = points_view(goal_.data(), n_, keeper_);
    wall_n_view_ = points_view(wall_n_.data(), n_, keeper_);
    wall_s_view_ = values_view(wall_s_.data(), n_, keeper_);
    start_view_ = int_view(start_, n_ + 1);
  }
  // Drops the controller and its state: the views then keep the run alive, and nothing keeps them.
  void release() {
    f_ = py::none();
    if (state_ptr_) state_ptr_->owner = nullptr;
    state_ = py::none();
    state_ptr_ = nullptr;
    formation_view_ = goal_view_ = wall_n_view_ = wall_s_view_ = start_view_ = index_view_ = py::none();
  }
  const std::string& failure() const { return failure_; }
  std::optional<py::error_already_set>& cause() { return cause_; }

  bool compute(const Eigen::Matrix2Xd& p, StepContext& ctx, Eigen::Matrix2Xd& u) override {
    const int k = step_++;
    passes_.exact_below = ctx.exact_below;
    measure_for_metrics(p, ctx.sc, passes_, ctx.pairs, ctx.recorder.pair_collided(), ctx.od, &ctx.pool);
    if (filtered_)
      build_safety_pairs(p, passes_.candidates, safety_pair_reach(ctx.sc.control.safety), table_);
    bind_views(p, u, ctx.od);
    ControllerState& st = *state_ptr_;
    st.step = k;
    p_ = &p;
    ctx_ = &ctx;
    fresh_ = 0;
    st.owner = this;
    PyObject* ret = PyErr_CheckSignals() == 0 ? PyObject_CallOneArg(f_.ptr(), state_.ptr()) : nullptr;
    st.owner = nullptr;
    if (!ret) {
      py::error_already_set e;
      std::string message = fmt::format("the controller raised {}", e.what());
      return fail(k, std::move(message), std::move(e));
    }
    return take_input(k, py::reinterpret_steal<py::object>(ret), u);
  }

  void filter(const Eigen::Matrix2Xd& p, StepContext& ctx, SafetyState& safety, Eigen::Matrix2Xd& u,
              RobotRange r) override {
    filter_with_table(p, ctx, table_, safety, u, r);
  }

  // The lazy helpers: measured at this step's p on first access, then the same view until the next step.
  py::object formation() {
    if (once(kFormation)) {
      formation_.setZero();
      add_formation_input(*p_, ctx_->lattice, ctx_->sc.swarm.spacing, ctx_->sc.control, formation_,
                          RobotRange{0, n_});
    }
    return formation_view_;
  }
  py::object goal() {
    if (once(kGoal)) {
      goal_.setZero();
      add_goal_term(*p_, *ctx_, goal_, RobotRange{0, n_});
    }
    return goal_view_;
  }
  py::object wall_distance() {
    if (once(kWall)) nearest_wall(ctx_->od);
    return wall_s_view_;
  }
  py::object wall_normal() {
    if (once(kWall)) nearest_wall(ctx_->od);
    return wall_n_view_;
  }
  py::object neighbour_start() {
    if (once(kNeighbours)) build_neighbours(*p_);
    return start_view_;
  }
  py::object neighbour_index() {
    if (once(kNeighbours)) build_neighbours(*p_);
    return index_view_;
  }

 private:
  enum Helper : unsigned { kFormation = 1, kGoal = 2, kWall = 4, kNeighbours = 8 };
  // True the first time `h` is asked for in this step.
  bool once(Helper h) {
    if (fresh_ & h) return false;
    fresh_ |= h;
    return true;
  }

  // The return as the nominal input: an (N, 2) float array of finite values, copied into u. True when
  // the run stops (a bad return, or an input that ran away).
  bool take_input(int k, py::object ret, Eigen::Matrix2Xd& u) {
    using Input = py::array_t<double, py::array::c_style | py::array::forcecast>;
    const bool exact = Input::check_(ret);  // float64 in C order already: no copy
    if (!exact && !py::isinstance<py::array>(ret) && !py::isinstance<py::sequence>(ret))
      return fail(k, fmt::format("the controller returned {}, expected a float array of shape ({}, 2)",
                                 py::str(py::type::of(ret).attr("__name__")).cast<std::string>(), n_));
    Input a = exact ? py::reinterpret_borrow<Input>(ret) : Input::ensure(ret);
    if (!a)
      return fail(k, fmt::format("the controller returned {}, expected a float array of shape ({}, 2)",
                                 py::str(py::type::of(ret).attr("__name__")).cast<std::string>(), n_));
    if (a.ndim() != 2 || a.shape(0) != n_ || a.shape(1) != 2)
      return fail(k, fmt::format("the controller returned an array of shape {}, expected ({}, 2)",
                                 py::str(a.attr("shape")).cast<std::string>(), n_));
    const double* d = a.data();
    if (!Eigen::Map<const Eigen::ArrayXd>(d, 2 * n_).isFinite().all())
      for (int i = 0; i < 2 * n_; ++i)
        if (!std::isfinite(d[i]))
          return fail(
              k, fmt::format("the controller returned {} for robot {} (row {}), expected finite values", d[i],
                             i / 2 + 1, i / 2));
    std::memcpy(u.data(), d, sizeof(double) * 2 * static_cast<size_t>(n_));
    return !(u.array().abs() < kRunawayDistance).all();
  }

  // Each robot's nearest obstacle: its signed distance and outward normal (the lowest obstacle on a tie).
  void nearest_wall(const ObstacleDistances& od) {
    const auto m = od.s.rows();
    if (m == 0) return;  // +inf and a zero normal, as made
    for (int i = 0; i < n_; ++i) {
      Eigen::Index best = 0;
      for (Eigen::Index o = 1; o < m; ++o)
        if (od.s(o, i) < od.s(best, i)) best = o;
      wall_s_[i] = od.s(best, i);
      wall_n_.col(i) = od.n[best].col(i);
    }
  }

  // The views over memory that stays put for the run; made again only if an array moved.
  void bind_views(const Eigen::Matrix2Xd& p, const Eigen::Matrix2Xd& u, const ObstacleDistances& od) {
    if (p.data() == bound_p_ && u.data() == bound_u_ && od.s.data() == bound_s_) return;
    ControllerState& st = *state_ptr_;
    bound_p_ = p.data();
    bound_u_ = u.data();
    bound_s_ = od.s.data();
    st.positions = points_view(p.data(), n_, keeper_);
    st.last_input = points_view(u.data(), n_, keeper_);
    const auto m = static_cast<py::ssize_t>(od.s.rows());
    py::array s(py::dtype::of<double>(), {static_cast<py::ssize_t>(n_), m}, {m * kDouble, kDouble},
                od.s.data(), keeper_);
    make_read_only(s);
    st.obstacle_distance = s;
  }

  // The pairs within range_ as a symmetric compressed table: robot i's neighbours are
  // index[start[i]:start[i+1]], ascending. The candidates list each pair once under its lower robot, in
  // increasing (i, j), so filling both rows in that order leaves every row ascending. The metrics' list
  // serves when it reaches as far; else the neighbours keep a list of their own.
  void build_neighbours(const Eigen::Matrix2Xd& p) {
    const MpsCandidates* list = &passes_.candidates;
    if (range_ > passes_.near) {
      update_candidates(p, range_, neighbours_);
      list = &neighbours_;
    }
    const MpsCandidates& c = *list;
    const double r2 = range_ * range_;
    int* start = start_.mutable_data();
    std::fill(start, start + n_ + 1, 0);
    kept_.clear();
    for (int i = 0; i < n_; ++i)
      for (int t = c.row_start[i]; t < c.row_start[i + 1]; ++t) {
        const int j = c.partner[t];
        const double dx = p(0, i) - p(0, j), dy = p(1, i) - p(1, j);
        if (dx * dx + dy * dy > r2) continue;
        kept_.push_back(t);
        start[i + 1]++;
        start[j + 1]++;
      }
    for (int i = 0; i < n_; ++i) start[i + 1] += start[i];
    const auto total = static_cast<py::ssize_t>(start[n_]);
    // A larger table is a new array: a view of an earlier step's stays valid.
    if (total > index_.size()) index_ = py::array_t<int>(std::max(total, 2 * index_.size()));
    int* index = index_.mutable_data();
    fill_.assign(start, start + n_);
    int row = 0;
    for (int t : kept_) {
      while (c.row_start[row + 1] <= t) ++row;
      const int j = c.partner[t];
      index[fill_[row]++] = j;
      index[fill_[j]++] = row;
    }
    index_view_ = int_view(index_, total);
  }

  bool fail(int step, std::string message, std::optional<py::error_already_set> cause = std::nullopt) {
    failure_ = fmt::format("step {}: {}", step, message);
    cause_ = std::move(cause);
    return true;
  }

  py::object f_;
  double range_;
  int n_;
  bool filtered_;
  int step_ = 0;
  MetricPasses passes_;       // the metrics' pairs and obstacle distances, measured every step
  MpsCandidates neighbours_;  // the neighbours' own list, when range_ reaches past the metrics'
  SafetyPairs table_;
  Eigen::Matrix2Xd formation_, goal_;  // (2 x N) u_f and u_g of this step, once asked for
  Eigen::VectorXd wall_s_;             // (N) the nearest obstacle's s_i, once asked for
  Eigen::Matrix2Xd wall_n_;            // (2 x N) its normal
  py::array_t<int> start_, index_;     // numpy's own memory: a view outlives a regrown table
  std::vector<int> kept_, fill_;
  py::object formation_view_, goal_view_, wall_n_view_, wall_s_view_, start_view_, index_view_;
  py::object state_;
  ControllerState* state_ptr_ = nullptr;
  const Eigen::Matrix2Xd* p_ = nullptr;  // this step's, during the call
  StepContext* ctx_ = nullptr;
  unsigned fresh_ = 0;  // the helpers measured in this step (Helper bits)
  py::handle keeper_;   // borrowed: the views own it
  const double *bound_p_ = nullptr, *bound_u_ = nullptr, *bound_s_ = nullptr;
  std::string failure_;
  std::optional<py::error_already_set> cause_;
};

// The controller of a state, during its call only.
PyController& owner_of(const ControllerState& st) {
  if (!st.owner)
    throw std::runtime_error(
        "this ControllerState's helpers are measured during the controller's call only: copy what you "
        "need to keep (state.goal.copy()) inside the call");
  return *st.owner;
}

}  // namespace

RunResult simulate_controller(const Scenario& sc, const py::object& f, const std::string& name, int steps,
                              int save_every, double neighbour_range, const py::object& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto owned = std::make_unique<PyController>(sc, f, neighbour_range);
  PyController* controller = owned.get();
  // The simulation lives as long as a view of its arrays does.
  auto* sim = new Simulation(sc, std::move(owned), steps, save_every);
  py::capsule keeper(sim, [](void* s) { delete static_cast<Simulation*>(s); });
  controller->set_keeper(keeper);
  struct Release {
    PyController* c;
    ~Release() { c->release(); }
  } release{controller};
  constexpr int kProgressEvery = 50;
  while (sim->step())
    if (!progress.is_none() && sim->steps_done() % kProgressEvery == 0) progress(sim->steps_done(), steps);
  if (!controller->failure().empty()) {
    const std::string message = fmt::format("{}: {}", name, controller->failure());
    if (auto& cause = controller->cause()) {
      py::object type = py::module_::import("polywall").attr("SimulationError");
      py::raise_from(*cause, type.ptr(), message.c_str());
      throw py::error_already_set();
    }
    throw SimulationError(message);
  }
  if (const auto& r = sim->runaway())
    throw SimulationError(
        fmt::format("{}: step {}: {} ran away at robot {} (|u| = {:.3g}, at ({:.6g}, {:.6g}))", name, r->step,
                    r->input, r->robot, r->size, r->position.x(), r->position.y()));
  if (!progress.is_none()) progress(steps, steps);
  RunResult out = sim->finish();
  out.contender = name;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void add_controller(py::module_& m) {
  py::class_<ControllerState>(
      m, "ControllerState",
      "What a controller sees of one step (docs/python.md, \"Your own controller\"). Every array is a "
      "read-only view of polywall's memory for this step (no copy), valid until the call returns: the "
      "next step overwrites it, so copy one to keep it. formation, goal, wall_distance, wall_normal and "
      "the neighbours are measured on first access within the call (a controller pays only for what it "
      "reads); asked for after the call, they raise RuntimeError.")
      .def_readonly("step", &ControllerState::step, "k: the state is the positions after k steps.")
      .def_readonly("robots", &ControllerState::robots, "N.")
      .def_readonly("neighbour_range", &ControllerState::neighbour_range,
                    "The range of `neighbour_index`, as simulate(neighbour_range=...) set it.")
      .def_readonly("positions", &ControllerState::positions, "(N, 2) float64: p_i at step k, id i at i-1.")
      .def_readonly("last_input", &ControllerState::last_input,
                    "(N, 2) float64: the input applied at step k-1 (after the filter); zeros at step 0.")
      .def_property_readonly(
          "formation", [](const ControllerState& st) { return owner_of(st).formation(); },
          "(N, 2) float64: u_f, eq. 24.")
      .def_property_readonly(
          "goal", [](const ControllerState& st) { return owner_of(st).goal(); },
          "(N, 2) float64: u_g, section 3.2, or along the navigation field when "
          "control.guidance says so.")
      .def_property_readonly(
          "wall_distance", [](const ControllerState& st) { return owner_of(st).wall_distance(); },
          "(N,) float64: signed distance s_i to the nearest obstacle (negative inside); +inf "
          "without obstacles. Exact below max(r, H, safety.wall_range), a lower bound beyond.")
      .def_property_readonly(
          "wall_normal", [](const ControllerState& st) { return owner_of(st).wall_normal(); },
          "(N, 2) float64: the outward unit normal at the nearest obstacle's closest point; zero "
          "where wall_distance is only a bound.")
      .def_readonly("obstacle_distance", &ControllerState::obstacle_distance,
                    "(N, M) float64: s_i to each obstacle, as wall_distance.")
      .def_property_readonly(
          "neighbour_start", [](const ControllerState& st) { return owner_of(st).neighbour_start(); },
          "(N+1,) int32: robot i's neighbours are neighbour_index[start[i]:start[i+1]].")
      .def_property_readonly(
          "neighbour_index", [](const ControllerState& st) { return owner_of(st).neighbour_index(); },
          "int32: indices (id - 1) of the robots within neighbour_range, ascending per robot, "
          "each pair under both robots.");
}

}  // namespace polywall::python
