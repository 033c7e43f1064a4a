// The resources a command plans for (store/store.h): each contender counts with its own control, so a
// contender that adds the MPS law, the filter or the navigation field to a bare base is not estimated as
// the base's control again.
#include <gtest/gtest.h>

#include "sim/run.h"
#include "store/store.h"
#include "tests/common/test_scenario.h"

namespace polywall::store {
namespace {

// A bare base (the Gaussian, no filter, straight to the goal) and one contender of each stage it leaves off.
Scenario bare_base_with_contenders() {
  return testing::test_scenario(R"({"steps": 100, "swarm": {"rows": 10, "cols": 10},
    "obstacles": [{"name": "box", "type": "polygon", "vertices": [[60, 3], [64, 3], [64, 7], [60, 7]]}],
    "contenders": [
      {"name": "polygon_wall"},
      {"name": "pw-mps", "method": "polygon_wall", "control": {"collision": {"law": "mps"}}},
      {"name": "pw-safe", "method": "polygon_wall", "control": {"safety": {"filter": "barrier"}}},
      {"name": "pw-guided", "method": "polygon_wall", "control": {"guidance": {"field": "harmonic"}}}]})");
}

constexpr int kSteps = 100;
constexpr double kFrames = kSteps + 1.0;  // every step kept
constexpr double kRobots = 100;
// One float64 a robot and kept frame: what pressure.npy and correction.npy hold (store/run_files.h).
constexpr double kPerFrameArray = kFrames * kRobots * 8;

double memory(const Scenario& sc, const std::vector<Contender>& cs) {
  return contenders_run_bytes(sc, cs, kSteps, 1, FrameStorage::memory);
}

TEST(ContenderResources, AContenderAddingMpsIsCountedWithItsPressure) {
  const Scenario sc = bare_base_with_contenders();
  const Contender& bare = sc.contenders[0];
  const double base = memory(sc, {bare});
  EXPECT_DOUBLE_EQ(base, estimate_run_bytes(sc, kSteps, 1, FrameStorage::memory));
  // The base's control counted twice, as the estimate was before contenders: the MPS pressure is missed.
  EXPECT_DOUBLE_EQ(memory(sc, {bare, bare}), 2 * base);
  EXPECT_GE(memory(sc, {bare, sc.contenders[1]}) - 2 * base, kPerFrameArray);
  EXPECT_GE(contenders_disk_bytes(sc, {bare, sc.contenders[1]}, kSteps, 1) -
                contenders_disk_bytes(sc, {bare, bare}, kSteps, 1),
            kPerFrameArray)
      << "pressure.npy is written too";
}

TEST(ContenderResources, TheFilterAndTheFieldAreCountedToo) {
  const Scenario sc = bare_base_with_contenders();
  const Contender& bare = sc.contenders[0];
  const double base = memory(sc, {bare});
  EXPECT_GE(memory(sc, {sc.contenders[2]}) - base, kPerFrameArray) << "the filter's correction a frame";
  // The field's grid: at least its potential and direction, three float64 a node.
  EXPECT_GT(memory(sc, {sc.contenders[3]}) - base, 3 * 8.0 * 1000);
  const double all = memory(sc, sc.contenders);
  EXPECT_GE(all - 4 * base, 2 * kPerFrameArray);
}

}  // namespace
}  // namespace polywall::store
