// ORCA behind the step's one interface for a method's nominal input (sim/nominal_input.h; docs/model.md,
// "Extension: ORCA", "Units, state, update"): the preferred input u_f + u_g, then each robot's velocity
// from its lines and programs (sim/orca.h). ORCA's own neighbour list measures the pairs for the metrics;
// with the safety filter on, the Gaussian's pair list gives the filter its rows, and its term is not added.
#include <algorithm>
#include <limits>

#include "sim/nominal_input.h"
#include "sim/orca.h"
#include "sim/runaway.h"
#include "sim/safety.h"

namespace polywall {

namespace {

class OrcaMethod final : public NominalInput {
 public:
  OrcaMethod(const Scenario& sc, bool filtered) : def_(sc.orca.value_or(OrcaDef{})), filtered_(filtered) {
    init_orca_state(sc, 1, state_);
  }

  bool compute(const Eigen::Matrix2Xd& p, StepContext& ctx, Eigen::Matrix2Xd& u) override {
    const Scenario& sc = ctx.sc;
    const double collision = 2 * sc.swarm.robot_radius;
    const int n = static_cast<int>(p.cols());
    const int parts = ctx.pool.size();
    part_pairs_.resize(parts);
    part_ran_away_.assign(parts, 0);
    state_.scratch.resize(parts);
    state_.part.resize(parts);
    // The filter's pair rows come from the Gaussian's list (sim/safety.h); its term is not computed.
    if (filtered_) update_pair_list(p, sc.control, collision, parts, list_, &ctx.pool);
    prepare_obstacle_distances(n, sc.obstacles, parts, ctx.od, ctx.od_parts);
    prepare_orca_step(p, def_, collision, state_, &ctx.pool);
    // First pass: each robot's neighbours and each pair's line (once, for both robots), measuring the
    // pairs for the metrics on the way.
    ctx.pool.run([&](int q) {
      PairStats& stats = part_pairs_[q];
      stats = PairStats{};
      stats.min_d2 = std::numeric_limits<double>::infinity();
      prepare_orca_pairs(p, state_.v, def_, state_.list, state_.pairs, even_range(n, parts, q), collision,
                         stats);
    });
    std::vector<char>& collided = ctx.recorder.pair_collided();
    ctx.pool.run([&](int q) {
      const RobotRange r = even_range(n, parts, q);
      preferred_input(p, ctx, u, r);
      measure_obstacle_distances(p, sc.obstacles, ctx.od, ctx.exact_below, r, ctx.od_parts, q);
      // Ran away already in the preferred input: ORCA's answer is capped at max_speed.
      part_ran_away_[q] = !(u.middleCols(r.lo, r.size()).array().abs() < kRunawayDistance).all();
      if (!part_ran_away_[q]) {
        apply_orca(p, def_, u, state_, r, q, collision, collided);
      } else {
        state_.part[q] = {};  // no fallback ran here
        for (int i = r.lo; i < r.hi; ++i)
          select_orca_neighbours(i, def_, state_.list, state_.pairs, state_.scratch[q], collision, collided);
      }
    });
    return finish_parts(p, ctx, part_pairs_, part_ran_away_);
  }

  void filter(const Eigen::Matrix2Xd& p, StepContext& ctx, SafetyState& safety, Eigen::Matrix2Xd& u,
              RobotRange r) override {
    filter_with_pair_list(p, ctx, list_, safety, u, r);
  }

  // v[k+1] = the input applied, the filter's when it is on.
  void applied(const Eigen::Matrix2Xd& u) override { finish_orca_step(u, state_, true); }

  void write_metrics(Metrics& m) const override { write_orca_metrics(state_.totals, m); }

 private:
  const OrcaDef def_;  // the scenario's, or the defaults for a caller that runs orca on a scenario without it
  bool filtered_;
  OrcaState state_;
  PairList list_;                      // the Gaussian's pairs, for the filter's rows only
  std::vector<PairStats> part_pairs_;  // each part's pair stats
  std::vector<char> part_ran_away_;    // each part: a preferred input ran away
};

}  // namespace

std::unique_ptr<NominalInput> make_orca_input(const Scenario& sc, bool filtered) {
  return std::make_unique<OrcaMethod>(sc, filtered);
}

}  // namespace polywall
