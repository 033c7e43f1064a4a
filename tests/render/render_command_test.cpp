// `polywall render` as a user meets it: the real binary, files on disk, exit codes and messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;

using Result = polywall::testing::ProcessResult;
using polywall::testing::Args;
using polywall::testing::run_polywall;

Result render(Args args, const polywall::testing::ProcessOptions& options = {}) {
  args.insert(args.begin(), "render");
  return run_polywall(args, options);
}

const std::string kScenario = POLYWALL_TEST_DIR "/tiny.json";

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = polywall::testing::fresh_test_dir("polywall-render-cmd").string(); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string fmt_path(const char* method, const char* name, const char* ext) const {
    return dir_ + "/" + method + "/" + name + ext;
  }
  std::string dir_;
};

TEST_F(RenderCommand, DefaultsToSnapshotsStripAndTrajectoriesWithSidecars) {
  Result r = render({kScenario, "--out", dir_, "--size", "320x180", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  for (const char* m : {"potential", "polygon_wall"}) {
    for (const char* f : {"snapshot-0", "snapshot-20", "snapshot-40", "snapshots", "trajectories"}) {
      EXPECT_TRUE(fs::exists(fmt_path(m, f, ".png"))) << m << "/" << f;
      EXPECT_TRUE(fs::exists(fmt_path(m, f, ".json"))) << m << "/" << f;
    }
    nlohmann::json side = nlohmann::json::parse(std::ifstream(fmt_path(m, "snapshot-20", ".json")));
    EXPECT_EQ(side["scenario"], "tiny-diamond");
    EXPECT_EQ(side["method"], m);
    EXPECT_EQ(side["step"], 20);
    EXPECT_EQ(side["width"], 320);
  }
}

TEST_F(RenderCommand, SideBySideFramesGoToTheirOwnFolder) {
  Result r = render({kScenario, "--out", dir_, "--frames", "--every", "20", "--side-by-side", "--size",
                     "320x180", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  for (const char* f : {"frame-000000", "frame-000020", "frame-000040"})
    EXPECT_TRUE(fs::exists(dir_ + "/side_by_side/frames/" + f + ".png")) << f;
  EXPECT_FALSE(fs::exists(dir_ + "/polygon_wall/snapshot-0.png")) << "only what was asked for";
}

TEST_F(RenderCommand, VideoHasOneFramePerEveryStepsAndASidecar) {
  std::string video = dir_ + "/v.mp4";
  Result r = render({kScenario, "--out", dir_, "--method", "polygon_wall", "--video", video, "--every", "10",
                     "--fps", "5", "--size", "321x181", "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  const Result probe = polywall::testing::run_process(
      {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
       "stream=nb_read_frames,width,height,pix_fmt", "-of", "csv=p=0", video});
  EXPECT_EQ(probe.out, "320,180,yuv420p,5\n") << "steps 0, 10, .., 40; size forced even\n" << probe.err;
  nlohmann::json side = nlohmann::json::parse(std::ifstream(dir_ + "/v.json"));
  EXPECT_EQ(side["frames"], 5);
  EXPECT_EQ(side["kind"], "video");
}

TEST_F(RenderCommand, VideoWithoutFfmpegFailsAtOnceBeforeAnyWork) {
  Result r = render({kScenario, "--out", dir_, "--video", dir_ + "/v.mp4", "--method", "polygon_wall"},
                    {.env = {{"PATH", "/nonexistent"}}});
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find("ffmpeg"), std::string::npos) << r.output();
  EXPECT_FALSE(fs::exists(dir_)) << "nothing simulated, nothing written";
}

TEST_F(RenderCommand, BadInputNamesWhatIsWrongAndExitsTwo) {
  struct Case {
    Args args;
    std::string says;
  } cases[] = {
      {{"--size", "12x5"}, "--size"},
      {{"--size", "wide"}, "--size"},
      {{"--gl", "vulkan"}, "--gl"},
      {{"--every", "5"}, "--every"},
      {{"--fps", "5"}, "--fps"},
      {{"--side-by-side"}, "--side-by-side"},
      {{"--video", dir_ + "/v.mp4"}, "--side-by-side"},
      {{"--video", dir_ + "/v.avi", "--method", "potential"}, ".mp4"},
      {{"--method", "nope"}, "nope"},
      {{"--snapshot"}, "--snapshots"},
  };
  for (const Case& c : cases) {
    Args args = {kScenario, "--out", dir_};
    args.insert(args.end(), c.args.begin(), c.args.end());
    Result r = render(args);
    EXPECT_EQ(r.code, 2) << c.args[0].text << ": " << r.output();
    EXPECT_NE(r.output().find(c.says), std::string::npos) << c.args[0].text << ": " << r.output();
  }
  Result r = render({dir_ + "/missing.json"});
  EXPECT_EQ(r.code, 2) << r.output();
}

TEST_F(RenderCommand, UsesTheTrajectoriesOfAnEarlierRunOfTheSameScenario) {
  ASSERT_EQ(run_polywall({"run", kScenario, "--out", dir_, "--quiet"}).code, 0);
  Result r = render({kScenario, "--out", dir_, "--trajectories", "--size", "320x180"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_NE(r.output().find("using the trajectories in"), std::string::npos) << r.output();
}

TEST_F(RenderCommand, HelpListsEveryOption) {
  Result r = render({"--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* o : {"--method", "--out", "--snapshots", "--trajectories", "--frames", "--every",
                        "--video", "--fps", "--side-by-side", "--size", "--gl", "--quiet", "--help"})
    EXPECT_NE(r.output().find(o), std::string::npos) << o;
}

}  // namespace
