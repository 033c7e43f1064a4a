// The preferred input and the paper's methods' nominal inputs (sim/nominal_input.h): the obstacle term of
// eq. 26 or eq. 25, with the Gaussian repulsion or the MPS pressure between robots.
#include "sim/nominal_input.h"

#include <algorithm>

#include "sim/mps.h"
#include "sim/navigation_field.h"
#include "sim/runaway.h"
#include "sim/safety.h"

namespace polywall {

void add_goal_term(const Eigen::Matrix2Xd& p, const StepContext& ctx, Eigen::Matrix2Xd& u, RobotRange r) {
  if (ctx.field)
    add_guided_goal_input(p, ctx.lattice.x_goal, ctx.sc.control, *ctx.field, u, r);
  else
    add_goal_input(p, ctx.lattice, ctx.sc.control, u, r);
}

void preferred_input(const Eigen::Matrix2Xd& p, const StepContext& ctx, Eigen::Matrix2Xd& u, RobotRange r) {
  u.middleCols(r.lo, r.size()).setZero();
  add_formation_input(p, ctx.lattice, ctx.sc.swarm.spacing, ctx.sc.control, u, r);
  add_goal_term(p, ctx, u, r);
}

bool finish_parts(const Eigen::Matrix2Xd& p, StepContext& ctx, const std::vector<PairStats>& part_pairs,
                  const std::vector<char>& part_ran_away) {
  ctx.pairs = part_pairs[0];
  for (size_t q = 1; q < part_pairs.size(); ++q) merge_pair_stats(ctx.pairs, part_pairs[q]);
  settle_obstacle_minimum(p, ctx.sc.obstacles, ctx.od, ctx.exact_below, ctx.od_parts, &ctx.pool);
  return std::count(part_ran_away.begin(), part_ran_away.end(), 1) > 0;
}

void filter_with_pair_list(const Eigen::Matrix2Xd& p, const StepContext& ctx, const PairList& list,
                           SafetyState& safety, Eigen::Matrix2Xd& u, RobotRange r) {
  const SafetyDef& def = ctx.sc.control.safety;
  apply_safety_filter(
      p, ctx.sc.obstacles, ctx.od, def,
      [&](int i, RowBuffer& rows, int at, int before) {
        return pair_list_rows(list, i, def, rows, at, before);
      },
      u, safety, r);
}

void filter_with_table(const Eigen::Matrix2Xd& p, const StepContext& ctx, const SafetyPairs& table,
                       SafetyState& safety, Eigen::Matrix2Xd& u, RobotRange r) {
  const SafetyDef& def = ctx.sc.control.safety;
  apply_safety_filter(
      p, ctx.sc.obstacles, ctx.od, def,
      [&](int i, RowBuffer& rows, int at, int) { return table_rows(p, table, i, def, rows, at); }, u, safety,
      r);
}

namespace {

// The method's obstacle term for robots r, added to u: eq. 26 reads the distances already measured, eq. 25
// the positions.
using ObstacleTerm = void (*)(const Eigen::Matrix2Xd& p, const StepContext& ctx, Eigen::Matrix2Xd& u,
                              RobotRange r);

void polygon_wall_obstacle_term(const Eigen::Matrix2Xd&, const StepContext& ctx, Eigen::Matrix2Xd& u,
                                RobotRange r) {
  add_polygon_wall_input(ctx.od, *ctx.sc.polygon_wall, u, r);
}

void potential_obstacle_term(const Eigen::Matrix2Xd& p, const StepContext& ctx, Eigen::Matrix2Xd& u,
                             RobotRange r) {
  add_potential_input(p, ctx.sc.obstacles, *ctx.sc.potential, ctx.sc.control.alpha, ctx.sc.swarm.robot_radius,
                      u, r);
}

// Also catches NaN.
bool ran_away(const Eigen::Matrix2Xd& u, RobotRange r) {
  return !(u.middleCols(r.lo, r.size()).array().abs() < kRunawayDistance).all();
}

// The paper's step: the Gaussian repulsion over a pair list split into parts, each part summing every term
// of its robots in the order one thread would (sim/step_pool.h).
class GaussianMethod final : public NominalInput {
 public:
  explicit GaussianMethod(ObstacleTerm obstacle) : obstacle_(obstacle) {}

  bool compute(const Eigen::Matrix2Xd& p, StepContext& ctx, Eigen::Matrix2Xd& u) override {
    const Scenario& sc = ctx.sc;
    const double collision = 2 * sc.swarm.robot_radius;
    const int parts = ctx.pool.size();
    part_pairs_.resize(parts);
    part_ran_away_.assign(parts, 0);
    update_pair_list(p, sc.control, collision, parts, list_, &ctx.pool);
    prepare_obstacle_distances(static_cast<int>(p.cols()), sc.obstacles, parts, ctx.od, ctx.od_parts);
    ctx.pool.run([&](int q) {
      const RobotRange r{list_.part_start[q], list_.part_start[q + 1]};
      preferred_input(p, ctx, u, r);
      add_repulsion_input(sc.control, collision, u, part_pairs_[q], ctx.recorder.pair_collided(), list_, q);
      measure_obstacle_distances(p, sc.obstacles, ctx.od, ctx.exact_below, r, ctx.od_parts, q);
      obstacle_(p, ctx, u, r);
      part_ran_away_[q] = ran_away(u, r);
    });
    return finish_parts(p, ctx, part_pairs_, part_ran_away_);
  }

  void filter(const Eigen::Matrix2Xd& p, StepContext& ctx, SafetyState& safety, Eigen::Matrix2Xd& u,
              RobotRange r) override {
    filter_with_pair_list(p, ctx, list_, safety, u, r);
  }

 private:
  ObstacleTerm obstacle_;
  PairList list_;
  std::vector<PairStats> part_pairs_;  // each part's pair stats
  std::vector<char> part_ran_away_;    // each part: an input ran away
};

// The MPS pressure instead of the Gaussian (sim/mps.h): one solve over the whole swarm, so the robots stay
// in one part; p* = p + u_f + u_g + u_o, then the pressure correction.
class MpsMethod final : public NominalInput {
 public:
  MpsMethod(const Scenario& sc, ObstacleTerm obstacle, bool filtered)
      : obstacle_(obstacle), filtered_(filtered) {
    init_mps_state(sc.control.collision, sc.swarm.spacing, sc.swarm.count(), mps_);
  }

  bool compute(const Eigen::Matrix2Xd& p, StepContext& ctx, Eigen::Matrix2Xd& u) override {
    const Scenario& sc = ctx.sc;
    const double collision = 2 * sc.swarm.robot_radius;
    const RobotRange all{0, static_cast<int>(p.cols())};
    const double pair_reach = safety_pair_reach(sc.control.safety);
    measure_pairs(p, std::max({sc.control.collision.r_e, collision, pair_reach}), collision, mps_.candidates,
                  ctx.pairs, ctx.recorder.pair_collided());
    // Now, while the candidates are those of p[k]: the pressure pass may rebuild them at p*.
    if (filtered_) build_safety_pairs(p, mps_.candidates, pair_reach, table_);
    prepare_obstacle_distances(all.hi, sc.obstacles, 1, ctx.od, ctx.od_parts);
    preferred_input(p, ctx, u, all);
    measure_obstacle_distances(p, sc.obstacles, ctx.od, ctx.exact_below, all, ctx.od_parts, 0);
    obstacle_(p, ctx, u, all);
    settle_obstacle_minimum(p, sc.obstacles, ctx.od, ctx.exact_below, ctx.od_parts, &ctx.pool);
    add_mps_pressure_input(p, sc.obstacles, sc.swarm.spacing, u, mps_);
    return ran_away(u, all);
  }

  void filter(const Eigen::Matrix2Xd& p, StepContext& ctx, SafetyState& safety, Eigen::Matrix2Xd& u,
              RobotRange r) override {
    filter_with_table(p, ctx, table_, safety, u, r);
  }

  const MpsState* mps() const override { return &mps_; }

 private:
  ObstacleTerm obstacle_;
  bool filtered_;
  MpsState mps_;
  SafetyPairs table_;  // the filter's pairs within pair_range, found among the candidates at p[k]
};

}  // namespace

std::unique_ptr<NominalInput> make_nominal_input(const Scenario& sc, Method method, bool filtered) {
  if (method == Method::orca) return make_orca_input(sc, filtered);
  const ObstacleTerm obstacle =
      method == Method::polygon_wall ? polygon_wall_obstacle_term : potential_obstacle_term;
  if (sc.control.collision.law == CollisionLaw::mps)
    return std::make_unique<MpsMethod>(sc, obstacle, filtered);
  return std::make_unique<GaussianMethod>(obstacle);
}

}  // namespace polywall
