// find_runaway with the MPS pressure between robots: the pressure correction the step applied is one of the
// terms it weighs, in place of the Gaussian repulsion, which such a run never computes; and a non-finite
// other term is named before the pressure computed from it.
#include "sim/runaway.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scenario/formation.h"
#include "sim/mps.h"
#include "sim/navigation_field.h"
#include "tests/common/test_scenario.h"

namespace polywall {
namespace {

// A 2 x 2 swarm with the MPS pressure and no obstacle: every other term is below 0.1. k_c, which the
// pressure law does not use, is large, so that the Gaussian's term would stand out if it were weighed.
constexpr const char* kMps = R"({"steps": 10, "swarm": {"rows": 2, "cols": 2},
  "control": {"k_c": 1000, "collision": {"law": "mps", "solver": "distributed", "relaxation": 0.5}},
  "methods": {"potential": null}})";

struct Fixture {
  Scenario sc = testing::test_scenario(kMps);
  Lattice lattice = make_lattice(sc.swarm, sc.control);
  Eigen::Matrix2Xd p = start_positions(sc.swarm);
  MpsState state;
  Fixture() {
    init_mps_state(sc.control.collision, sc.swarm.spacing, sc.swarm.count(), state);
    state.g = Eigen::Matrix2Xd::Zero(2, sc.swarm.count());
  }
};

TEST(MpsRunaway, ThePressureCorrectionIsNamedWithItsSize) {
  Fixture f;
  f.state.g.col(2) = Eigen::Vector2d(3e12, -4e12);  // robot 3's gradient: |g| = 5e12
  const Runaway r = find_runaway(f.sc, Method::polygon_wall, f.lattice, f.p, 7, &f.state);
  EXPECT_EQ(r.step, 7);
  EXPECT_EQ(r.robot, 3);
  EXPECT_EQ(r.input, "pressure input (the MPS extension)");
  EXPECT_DOUBLE_EQ(r.size, 0.5 * 5e12);  // gamma g: the correction relax() applies
  EXPECT_NE(describe_runaway(f.sc, Method::polygon_wall, r)
                .find("got a pressure input (the MPS extension) of size 2.5e+12"),
            std::string::npos);
}

TEST(MpsRunaway, NoGaussianRepulsionIsWeighedUnderTheMpsLaw) {
  // Robots 1 and 2 0.3 apart: the Gaussian's term between them, alpha 2 k_c / sigma_c^2 r exp(-r^2 /
  // sigma_c^2) = 8.4, would be the largest here (the formation's is 0.07, the goal's 0.05); the pressure
  // law has none, so a small formation or goal term is named.
  Fixture f;
  f.p.col(1) = f.p.col(0) + Eigen::Vector2d(0, 0.3);
  const Runaway r = find_runaway(f.sc, Method::polygon_wall, f.lattice, f.p, 0, &f.state);
  EXPECT_NE(r.input, "robot-robot repulsion (section 4.2)");
  EXPECT_TRUE(r.input == "formation input (eq. 24)" || r.input == "goal input (section 3.2)") << r.input;
  // Without the state (the Gaussian law), the same positions do name the repulsion.
  const Runaway g = find_runaway(f.sc, Method::polygon_wall, f.lattice, f.p, 0);
  EXPECT_EQ(g.input, "robot-robot repulsion (section 4.2)");
}

TEST(MpsRunaway, ANonFiniteOtherTermComesBeforeThePressureMadeFromIt) {
  // A goal input of inf (k_g at the top of the range, a robot at 1e300) makes p* and so g not finite too;
  // the goal is the cause and is named, not the pressure's NaN.
  Fixture f;
  f.p.col(0).x() = 1e300;
  f.sc.control.k_g = 1e12;
  f.state.g.col(0).setConstant(std::numeric_limits<double>::quiet_NaN());
  const Runaway r = find_runaway(f.sc, Method::polygon_wall, f.lattice, f.p, 0, &f.state);
  EXPECT_EQ(r.robot, 1);
  EXPECT_FALSE(std::isfinite(r.size));
  EXPECT_NE(r.input, "pressure input (the MPS extension)") << r.input;
}

// With the safety filter, the step's u - u_nom: named when the nominal terms stayed in bounds (then the
// filter alone made the input what it is), never in place of a nominal term that ran away.
TEST(SafetyRunaway, TheFilterIsNamedOnlyWhenTheNominalTermsHeld) {
  Fixture f;
  Eigen::Matrix2Xd filter_term = Eigen::Matrix2Xd::Zero(2, f.sc.swarm.count());
  filter_term(0, 3) = std::numeric_limits<double>::quiet_NaN();
  const Runaway r = find_runaway(f.sc, Method::polygon_wall, f.lattice, f.p, 4, &f.state, &filter_term);
  EXPECT_EQ(r.robot, 4);
  EXPECT_EQ(r.input, "safety filter's correction (the safety extension)");
  EXPECT_TRUE(std::isnan(r.size));
  f.state.g.col(1) = Eigen::Vector2d(0, 4e12);  // a pressure correction that ran away: it is the cause
  const Runaway p = find_runaway(f.sc, Method::polygon_wall, f.lattice, f.p, 4, &f.state, &filter_term);
  EXPECT_EQ(p.input, "pressure input (the MPS extension)");
  EXPECT_EQ(p.robot, 2);
}

// With guidance along a navigation field, the goal term weighed is the guided one, and it is named so: a
// run that diverged there points at the field's term, not at the straight pull the run never used. A robot
// far upstream of the grid gets a goal term of alpha 2 k_g |x - xg| = 0.005 * 2 * 0.01 * 1e12, the largest
// term here; outside the grid the guided term is the straight one, so the two sizes agree.
TEST(GuidedRunaway, TheGuidedGoalTermIsNamed) {
  const Scenario sc = testing::test_scenario(R"({"steps": 10, "swarm": {"rows": 2, "cols": 2},
    "obstacles": [{"name": "box", "type": "polygon", "vertices": [[60, 150], [62, 150], [62, 152], [60, 152]]}],
    "control": {"guidance": {"field": "harmonic"}}})");
  const Lattice lattice = make_lattice(sc.swarm, sc.control);
  Eigen::Matrix2Xd p = start_positions(sc.swarm);
  p.col(2).x() = -1e12;
  const NavigationField field = solve_navigation_field(sc);
  const Runaway guided = find_runaway(sc, Method::polygon_wall, lattice, p, 3, nullptr, nullptr, &field);
  EXPECT_EQ(guided.robot, 3);
  EXPECT_EQ(guided.input, "goal input along the navigation field (the guidance extension)");
  const Runaway straight = find_runaway(sc, Method::polygon_wall, lattice, p, 3);
  EXPECT_EQ(straight.input, "goal input (section 3.2)");
  EXPECT_DOUBLE_EQ(guided.size, straight.size);
  EXPECT_NEAR(guided.size, 0.005 * 2 * 0.01 * (1e12 + sc.control.x_goal), 1e3);
}

}  // namespace
}  // namespace polywall
