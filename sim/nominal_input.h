// The step's stages before the filter (docs/model.md, "One step"): the preferred input (formation and goal,
// straight or along the navigation field), then the method's nominal input behind one interface, one
// implementation per method and collision law. The step (sim/simulation.cpp) calls them only through it.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "scenario/formation.h"
#include "scenario/scenario.h"
#include "sim/forces.h"
#include "sim/metrics.h"
#include "sim/step_pool.h"

namespace polywall {

struct NavigationField;
struct MpsState;
struct SafetyState;

// What every stage of one run reads and writes besides the positions: built once by the simulation.
struct StepContext {
  const Scenario& sc;
  const Lattice& lattice;
  const NavigationField* field;  // the goal term's field, or null for the paper's straight pull
  StepPool& pool;
  MetricsRecorder& recorder;  // its pair_collided() flags are written where the pairs are measured
  double exact_below;         // obstacle distances below this are exact (sim/forces.h)
  ObstacleDistances od;       // every robot's distances to the obstacles at p[k]
  ObstacleParts od_parts;
  PairStats pairs;  // the closest pair and the collisions at p[k], for the metrics
};

// The goal term u_g of robots r (section 3.2, or along the field where the scenario has one), added to u.
void add_goal_term(const Eigen::Matrix2Xd& p, const StepContext& ctx, Eigen::Matrix2Xd& u, RobotRange r);
// The preferred input of robots r: u_f (eq. 24) plus u_g (add_goal_term), written over u.
void preferred_input(const Eigen::Matrix2Xd& p, const StepContext& ctx, Eigen::Matrix2Xd& u, RobotRange r);

struct PairList;
struct SafetyPairs;

// The step's parts done: their pair stats merged into ctx.pairs in part order and the obstacle minimum
// settled. True when any part's input ran away.
bool finish_parts(const Eigen::Matrix2Xd& p, StepContext& ctx, const std::vector<PairStats>& part_pairs,
                  const std::vector<char>& part_ran_away);
// The safety filter (sim/safety.h) over robots r with the pairs of a pair list, or of a table of pairs
// within pair_range (the MPS law's, a controller's).
void filter_with_pair_list(const Eigen::Matrix2Xd& p, const StepContext& ctx, const PairList& list,
                           SafetyState& safety, Eigen::Matrix2Xd& u, RobotRange r);
void filter_with_table(const Eigen::Matrix2Xd& p, const StepContext& ctx, const SafetyPairs& table,
                       SafetyState& safety, Eigen::Matrix2Xd& u, RobotRange r);

// One method's nominal input with its collision law.
class NominalInput {
 public:
  virtual ~NominalInput() = default;
  // u (2 x N) = the preferred input plus the method's terms, all read from p[k]; ctx.od and ctx.pairs are
  // measured at p[k] on the way. True when an input ran away (not finite, or absurdly large).
  virtual bool compute(const Eigen::Matrix2Xd& p, StepContext& ctx, Eigen::Matrix2Xd& u) = 0;
  // The safety filter (sim/safety.h) over u for robots r, with the pairs this step's law found at p[k].
  virtual void filter(const Eigen::Matrix2Xd& p, StepContext& ctx, SafetyState& safety, Eigen::Matrix2Xd& u,
                      RobotRange r) = 0;
  // The MPS pressure's state, for the run's pressure frames, metrics and runaway report; else null.
  virtual const MpsState* mps() const { return nullptr; }
  // The input u (2 x N) the step applies, filtered or not, before p[k+1] = p[k] + u: a method whose state
  // is the last step's input (ORCA's velocity) keeps it here.
  virtual void applied(const Eigen::Matrix2Xd& /*u*/) {}
  // The method's own metrics group (ORCA's fallback), at the end of the run.
  virtual void write_metrics(Metrics& /*metrics*/) const {}
};

// The implementation for `method` and the scenario's control.collision.
std::unique_ptr<NominalInput> make_nominal_input(const Scenario& scenario, Method method, bool filtered);
// ORCA's (sim/orca_method.cpp): the preferred input, then each robot's velocity from its linear programs.
std::unique_ptr<NominalInput> make_orca_input(const Scenario& scenario, bool filtered);

}  // namespace polywall
