// `polywall diff` run as a user runs it: exit codes, messages, the diff image and the JSON figures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "render/image_diff.h"
#include "render/png.h"
#include "tests/common/files.h"
#include "tests/common/process.h"
#include "tests/golden/disc_scene.h"

namespace polywall::render {
namespace {

namespace fs = std::filesystem;

using Outcome = polywall::testing::ProcessResult;
using polywall::testing::read_file;

class DiffCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-diff");
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::string write(const std::string& name, const test::DiscScene& scene) {
    const std::string path = (dir_ / name).string();
    write_png(path, test::draw_disc_scene(scene));
    return path;
  }

  Outcome run(polywall::testing::Args args) {
    args.insert(args.begin(), "diff");
    return polywall::testing::run_polywall(args);
  }

  fs::path dir_;
};

test::DiscScene moved_scene() {
  test::DiscScene s;
  s.moved_robot = 23;
  s.moved_dx = 2;
  return s;
}

TEST_F(DiffCommand, IdenticalImagesExitZero) {
  const std::string a = write("a.png", {}), b = write("b.png", {});
  const Outcome o = run({a, b});
  EXPECT_EQ(o.code, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("match"), std::string::npos) << o.out;
}

TEST_F(DiffCommand, MovedRobotExitsOneAndTheDiffImageMarksIt) {
  const std::string a = write("a.png", {}), b = write("b.png", moved_scene());
  const std::string diff = (dir_ / "diff.png").string();
  const Outcome o = run({a, b, "--diff", diff});
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("DIFFER"), std::string::npos) << o.out;
  const Image d = read_png(diff);
  double cx, cy;
  test::disc_centre(moved_scene(), 23, cx, cy);
  int red_near = 0;
  for (int y = static_cast<int>(cy) - 8; y <= static_cast<int>(cy) + 8; ++y)
    for (int x = static_cast<int>(cx) - 10; x <= static_cast<int>(cx) + 8; ++x)
      red_near += d.at(x, y) == kDiffRed;
  EXPECT_GT(red_near, 0);
  // Written atomically: only the inputs and the diff are left, no temporary file.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 3);
}

TEST_F(DiffCommand, SubPixelShiftPassesWithDefaults) {
  test::DiscScene shifted;
  shifted.shift_x = 0.1;
  shifted.shift_y = 0.1;
  const std::string a = write("a.png", {}), b = write("b.png", shifted);
  const Outcome o = run({a, b});
  EXPECT_EQ(o.code, 0) << o.out << o.err;
}

TEST_F(DiffCommand, AllowedRatioLetsASmallChangePass) {
  const std::string a = write("a.png", {}), b = write("b.png", moved_scene());
  EXPECT_EQ(run({a, b, "--max-differing-ratio", "0.01"}).code, 0);
  EXPECT_EQ(run({a, b, "--max-differing-ratio", "0"}).code, 1);
}

TEST_F(DiffCommand, TruncatedPngExitsTwoNamingTheFile) {
  const std::string a = write("a.png", {}), b = write("b.png", {});
  const std::string bytes = read_file(b);
  std::ofstream(b, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  const Outcome o = run({a, b});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find(b), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("actual image"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
}

TEST_F(DiffCommand, MissingOrNonPngFileExitsTwo) {
  const std::string a = write("a.png", {});
  const std::string missing = (dir_ / "missing.png").string();
  Outcome o = run({missing, a});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find(missing), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("expected image"), std::string::npos) << o.err;

  const std::string text = (dir_ / "notes.png").string();
  std::ofstream(text) << "not a picture\n";
  o = run({a, text});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find(text), std::string::npos) << o.err;
}

TEST_F(DiffCommand, DifferentSizesExitOne) {
  test::DiscScene wider;
  wider.width = 330;
  const std::string a = write("a.png", {}), b = write("b.png", wider);
  const Outcome o = run({a, b, "--max-differing-ratio", "1"});
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  EXPECT_NE(o.out.find("320x240 expected, 330x240 actual"), std::string::npos) << o.out;
}

TEST_F(DiffCommand, JsonCarriesTheFigures) {
  const std::string a = write("a.png", {}), b = write("b.png", moved_scene());
  const Outcome o = run({a, b, "--json", "--channel-tolerance", "5"});
  ASSERT_EQ(o.code, 1) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["match"], false);
  EXPECT_EQ(j["channel_tolerance"], 5);
  EXPECT_EQ(j["pixels"], 320 * 240);
  EXPECT_GT(j["differing_pixels"].get<long long>(), 0);
  EXPECT_NEAR(j["differing_ratio"].get<double>(), j["differing_pixels"].get<double>() / (320 * 240), 1e-12);
  EXPECT_GT(j["max_channel_delta"].get<int>(), 5);
  EXPECT_GT(j["rms_error"].get<double>(), 0);
  EXPECT_LT(j["ssim"].get<double>(), 1);
  EXPECT_TRUE(j["diff"].is_null());
}

TEST_F(DiffCommand, UsageErrorsExitTwo) {
  const std::string a = write("a.png", {});
  EXPECT_EQ(run({a}).code, 2);
  EXPECT_EQ(run({a, a, "--channel-tolerance", "300"}).code, 2);
  const Outcome o = run({a, a, "--max-diff-ratio", "0.1"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--max-differing-ratio"), std::string::npos) << o.err;  // the suggestion
}

TEST_F(DiffCommand, DiffImageNeverOverwritesAnInput) {
  const std::string a = write("a.png", {}), b = write("b.png", moved_scene());
  const std::string before = read_file(a);
  const Outcome o = run({a, b, "--diff", a});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("overwrite"), std::string::npos) << o.err;
  EXPECT_EQ(read_file(a), before);
}

TEST_F(DiffCommand, HelpNamesEveryOption) {
  const Outcome o = run({"--help"});
  EXPECT_EQ(o.code, 0);
  for (const char* opt : {"--diff", "--channel-tolerance", "--max-differing-ratio", "--json"})
    EXPECT_NE(o.out.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace polywall::render
