// The navigation field in the run store (store/field_file.h): written once, read back bit for bit, found
// only for the same scenario, and a damaged file named.
#include "store/field_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/common/files.h"

namespace polywall {
namespace {

using nlohmann::json;

Scenario cup(double spacing) {
  std::ifstream in(POLYWALL_SOURCE_DIR "/scenarios/suite/u-trap.json");
  json j = json::parse(in);
  j["control"]["guidance"] = {{"field", "harmonic"}, {"spacing", spacing}};
  return parse_scenario(j.dump(), "cup.json");
}

TEST(FieldFile, AStoredFieldIsReadBackBitForBitAndNotSolvedAgain) {
  const std::string dir = testing::fresh_test_dir("field-file").string();
  const Scenario sc = cup(0.5);
  const auto solved = store::obtain_field(dir, sc, true);
  ASSERT_TRUE(solved);
  ASSERT_TRUE(std::filesystem::exists(dir + "/field.npy"));
  const auto again = store::obtain_field(dir, sc, true);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->nx, solved->nx);
  EXPECT_EQ(again->ny, solved->ny);
  EXPECT_EQ(again->phi, solved->phi);
  EXPECT_EQ(again->dir_x, solved->dir_x);
  EXPECT_EQ(again->dir_y, solved->dir_y);
  EXPECT_EQ(again->weight, solved->weight);
  EXPECT_EQ(again->held, solved->held);
  EXPECT_EQ(again->wall, solved->wall);
  // The stored solve's time, not a new one's: it was read, not solved.
  EXPECT_EQ(again->solve_seconds, solved->solve_seconds);
  // Another scenario (another hash) does not take it.
  EXPECT_FALSE(store::find_field(dir, cup(0.25)));
  std::filesystem::remove_all(dir);
}

TEST(FieldFile, AStraightScenarioHasNone) {
  std::ifstream in(POLYWALL_SOURCE_DIR "/scenarios/suite/u-trap.json");
  const Scenario sc = parse_scenario(in ? std::string(std::istreambuf_iterator<char>(in), {}) : "", "u.json");
  EXPECT_FALSE(store::obtain_field(testing::fresh_test_dir("field-none").string(), sc, true));
}

TEST(FieldFile, ATruncatedFieldIsNamed) {
  const std::string dir = testing::fresh_test_dir("field-cut").string();
  const Scenario sc = cup(0.5);
  store::obtain_field(dir, sc, true);
  std::filesystem::resize_file(dir + "/field.npy", 1000);
  try {
    store::find_field(dir, sc);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field.npy"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace polywall
