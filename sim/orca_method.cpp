// ORCA behind the step's one interface for a method's nominal input (sim/nominal_input.h; docs/model.md,
// "Extension: ORCA", "Units, state, update"): the preferred input u_f + u_g, then each robot's velocity
// from its lines and programs (sim/orca.h). The Gaussian's pair list still measures the pairs, for the
// metrics and the safety filter's rows; its repulsion term is not added.
#include <algorithm>

#include "sim/nominal_input.h"
#include "sim/orca.h"
#include "sim/runaway.h"
#include "sim/safety.h"

namespace polywall {

namespace {

class OrcaMethod final : public NominalInput {
 public:
  explicit OrcaMethod(const Scenario& sc) : def_(*sc.orca) { init_orca_state(sc, 1, state_); }

  bool compute(const Eigen::Matrix2Xd& p, StepContext& ctx, Eigen::Matrix2Xd& u) override {
    const Scenario& sc = ctx.sc;
    const double collision = 2 * sc.swarm.robot_radius;
    const int parts = ctx.pool.size();
    part_pairs_.resize(parts);
    part_ran_away_.assign(parts, 0);
    state_.scratch.resize(parts);
    state_.part.resize(parts);
    unused_.resize(2, p.cols());
    update_pair_list(p, sc.control, collision, parts, list_, &ctx.pool);
    prepare_obstacle_distances(static_cast<int>(p.cols()), sc.obstacles, parts, ctx.od, ctx.od_parts);
    prepare_orca_step(p, def_, state_);
    ctx.pool.run([&](int q) {
      const RobotRange r{list_.part_start[q], list_.part_start[q + 1]};
      preferred_input(p, ctx, u, r);
      // The pairs at p[k], for the metrics: the term itself goes to unused_.
      add_repulsion_input(sc.control, collision, unused_, part_pairs_[q], ctx.recorder.pair_collided(), list_,
                          q);
      measure_obstacle_distances(p, sc.obstacles, ctx.od, ctx.exact_below, r, ctx.od_parts, q);
      // Ran away already in the preferred input: ORCA's answer is capped at max_speed.
      part_ran_away_[q] = !(u.middleCols(r.lo, r.size()).array().abs() < kRunawayDistance).all();
      if (!part_ran_away_[q]) apply_orca(p, def_, u, state_, r, q);
    });
    ctx.pairs = part_pairs_[0];
    for (int q = 1; q < parts; ++q) merge_pair_stats(ctx.pairs, part_pairs_[q]);
    settle_obstacle_minimum(p, sc.obstacles, ctx.od, ctx.exact_below, ctx.od_parts, &ctx.pool);
    return std::count(part_ran_away_.begin(), part_ran_away_.end(), 1) > 0;
  }

  void filter(const Eigen::Matrix2Xd& p, StepContext& ctx, SafetyState& safety, Eigen::Matrix2Xd& u,
              RobotRange r) override {
    const SafetyDef& def = ctx.sc.control.safety;
    apply_safety_filter(
        p, ctx.sc.obstacles, ctx.od, def,
        [&](int i, RowBuffer& rows, int at, int before) {
          return pair_list_rows(list_, i, def, rows, at, before);
        },
        u, safety, r);
  }

  // v[k+1] = the input applied, the filter's when it is on.
  void applied(const Eigen::Matrix2Xd& u) override { finish_orca_step(u, state_, true); }

  void write_metrics(Metrics& m) const override { write_orca_metrics(state_.totals, m); }

 private:
  const OrcaDef& def_;
  OrcaState state_;
  PairList list_;
  Eigen::Matrix2Xd unused_;            // the Gaussian term of the pair pass, not added (2 x N)
  std::vector<PairStats> part_pairs_;  // each part's pair stats
  std::vector<char> part_ran_away_;    // each part: a preferred input ran away
};

}  // namespace

std::unique_ptr<NominalInput> make_orca_input(const Scenario& sc) { return std::make_unique<OrcaMethod>(sc); }

}  // namespace polywall
