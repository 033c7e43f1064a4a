// What a command does to its output folder: one writer at a time, stale temporaries removed, status.json
// last, an unwritable folder found before any work, and a write that fails on a file-size limit.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::read_file;
using polywall::testing::run_polywall;
using polywall::testing::start_polywall;

class OutputFolder : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = polywall::testing::fresh_test_dir("polywall-folder"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string small_ = std::string(POLYWALL_TEST_DIR) + "/small.json";
  fs::path dir_;
};

// Every file under `dir` but the lock and status.json, as status.json lists them.
std::set<std::string> outputs_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name != ".polywall.lock" && name != "status.json")
      out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

TEST_F(OutputFolder, ASecondRunIntoTheSameFolderFailsAtOnceNamingTheFirstOnesPid) {
  const std::string out = (dir_ / "out").string();
  polywall::testing::Process first =
      start_polywall({"run", small_, "--out", out, "--steps", "20000", "--quiet"});
  // The first one writes its pid into the lock once it holds it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (read_file(dir_ / "out" / ".polywall.lock").rfind(fmt::format("{}\n", first.pid()), 0) != 0 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto second = run_polywall({"run", small_, "--out", out, "--quiet"});
  EXPECT_EQ(second.code, 2) << second.output();
  EXPECT_NE(
      second.output().find(fmt::format("{} is in use by pid {} (polywall run {}", out, first.pid(), small_)),
      std::string::npos)
      << second.output();
  EXPECT_EQ(first.wait().code, 0);
  EXPECT_EQ(json::parse(read_file(dir_ / "out" / "status.json"))["exit_status"], 0);
}

TEST_F(OutputFolder, TemporariesOfProcessesThatNoLongerExistAreRemoved) {
  polywall::testing::Process exited = start_polywall({"--help"});
  const pid_t gone = exited.pid();
  exited.wait();  // reaped: its pid names no process now
  fs::create_directories(dir_ / "potential");
  const fs::path stale = dir_ / "potential" / fmt::format("trajectory.npy.tmp-{}", gone);
  const fs::path live = dir_ / fmt::format("summary.json.tmp-{}", ::getpid());  // this test is alive
  std::ofstream(stale) << "half a trajectory";
  std::ofstream(live) << "someone else's write in progress";
  const auto r = run_polywall({"run", small_, "--steps", "20", "--out", dir_, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
}

TEST_F(OutputFolder, StatusJsonSaysWhatTheCommandWroteAndHowItEnded) {
  const auto r = run_polywall({"run", small_, "--steps", "20", "--out", dir_, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.output();
  const json st = json::parse(read_file(dir_ / "status.json"));
  EXPECT_EQ(st["command"], "run");
  EXPECT_EQ(st["exit_status"], 0);
  EXPECT_EQ(st["scenarios"][0]["hash"],
            json::parse(read_file(dir_ / "potential" / "metrics.json"))["scenario_hash"]);
  EXPECT_EQ(st["outputs"].get<std::set<std::string>>(), outputs_in(dir_));
  // trajectory.npy, tracked.csv, series.csv and metrics.json per method (store/store.h), and summary.json
  EXPECT_EQ(st["outputs"].size(), 9u);

  // A run that fails says so, and lists no output it did not write.
  json j = json::parse(read_file(small_));
  j["control"]["k_g"] = 1e9;  // diverges at step 0
  std::ofstream(dir_ / "unstable.json") << j.dump();
  const fs::path failed = dir_ / "failed";
  const auto f = run_polywall({"run", dir_ / "unstable.json", "--out", failed, "--quiet"});
  ASSERT_EQ(f.code, 1) << f.output();
  const json fst = json::parse(read_file(failed / "status.json"));
  EXPECT_EQ(fst["exit_status"], 1);
  EXPECT_NE(fst["error"].get<std::string>().find("diverged at step 0"), std::string::npos) << fst.dump();
  EXPECT_TRUE(fst["outputs"].empty()) << fst.dump();
}

TEST_F(OutputFolder, RenderDoesNotReuseTheRunsOfAFolderLeftUnfinished) {
  const std::string tiny = std::string(POLYWALL_TEST_DIR) + "/../render/tiny.json";
  ASSERT_EQ(run_polywall({"run", tiny, "--out", dir_, "--quiet"}).code, 0);
  const polywall::testing::Args render = {"render", tiny, "--trajectories", "--size", "64x48", "--out", dir_};
  const auto reused = run_polywall(render);
  ASSERT_EQ(reused.code, 0) << reused.output();
  EXPECT_NE(reused.output().find("using the trajectories in"), std::string::npos) << reused.output();
  fs::remove(dir_ / "status.json");  // as a kill mid-run leaves it
  const auto refused = run_polywall(render);
  ASSERT_EQ(refused.code, 0) << refused.output();
  EXPECT_NE(refused.output().find(fmt::format("not reusing the runs in {}: {} has no status.json",
                                              dir_.string(), dir_.string())),
            std::string::npos)
      << refused.output();
  EXPECT_EQ(refused.output().find("using the trajectories in"), std::string::npos) << refused.output();
}

TEST_F(OutputFolder, AFailedRenderLeavesTheRunsStatusSoTheyAreStillReused) {
  const std::string tiny = std::string(POLYWALL_TEST_DIR) + "/../render/tiny.json";
  ASSERT_EQ(run_polywall({"run", tiny, "--out", dir_, "--quiet"}).code, 0);
  const json run_status = json::parse(read_file(dir_ / "status.json"));
  // 8 KiB: status.json fits, a 1280x720 snapshot does not, so the render fails after claiming the folder.
  const polywall::testing::Args render = {"render", tiny, "--snapshots", "--out", dir_};
  const auto failed = run_polywall(render, {.limits = {{RLIMIT_FSIZE, 8 * 1024}}});
  ASSERT_EQ(failed.code, 1) << failed.output();
  ASSERT_NE(failed.output().find("cannot write " + (dir_ / "potential" / "snapshot-0.png").string()),
            std::string::npos)
      << failed.output();
  json st = json::parse(read_file(dir_ / "status.json"));
  EXPECT_EQ(st["exit_status"], 0) << st.dump(2);
  EXPECT_EQ(st["command"], "run");
  EXPECT_EQ(st["failed_since"]["command"], "render");
  EXPECT_EQ(st["failed_since"]["exit_status"], 1);
  EXPECT_NE(st["failed_since"]["error"].get<std::string>().find("snapshot-0.png"), std::string::npos);
  st.erase("failed_since");
  EXPECT_EQ(st, run_status);  // the run's own status, outputs and all
  // So the next render reuses the runs instead of simulating again.
  const auto again = run_polywall(render);
  ASSERT_EQ(again.code, 0) << again.output();
  EXPECT_NE(again.output().find("using the trajectories in"), std::string::npos) << again.output();
  // Without a finished run's status to keep, a failed render says it failed, as every command does.
  fs::remove(dir_ / "status.json");
  ASSERT_EQ(run_polywall(render, {.limits = {{RLIMIT_FSIZE, 8 * 1024}}}).code, 1);
  EXPECT_EQ(json::parse(read_file(dir_ / "status.json"))["exit_status"], 1);
}

TEST_F(OutputFolder, AWriteStoppedByAFileSizeLimitExits1NamingTheFileAndLeavesNoPartialFile) {
  // 20 KiB: the first trajectory (2001 frames x 36 robots x 16 bytes = 1.15 MB) cannot fit.
  const auto r = run_polywall({"run", small_, "--steps", "2000", "--out", dir_, "--quiet"},
                              {.limits = {{RLIMIT_FSIZE, 20 * 1024}}});
  EXPECT_EQ(r.code, 1) << r.output();
  EXPECT_NE(
      r.output().find(fmt::format("cannot write {}/potential/trajectory.npy: File too large", dir_.string())),
      std::string::npos)
      << r.output();
  for (const auto& e : fs::recursive_directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << e.path();
    EXPECT_NE(name, "trajectory.npy") << e.path();
  }
}

TEST_F(OutputFolder, AReadOnlyFolderIsABadInputFoundBeforeSimulating) {
  // Root writes anywhere a mode allows nothing, so as root the command runs as nobody.
  fs::create_directories(dir_ / "ro");
  fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                   fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  polywall::testing::ProcessOptions as_user{.timeout_seconds = 120};
  std::string exe = polywall::testing::polywall_exe(), scenario = small_;
  if (::geteuid() == 0) {
    as_user.user = 65534;
    // The build may lie in a folder only its owner can enter (a clone in `mktemp -d`): nobody runs a copy
    // of the binary on a copy of the scenario, from the test's own folder, which anyone may enter.
    as_user.cwd = dir_;
    exe = (dir_ / "polywall").string();
    scenario = (dir_ / "small.json").string();
    fs::copy_file(polywall::testing::polywall_exe(), exe);
    fs::copy_file(small_, scenario);
    fs::permissions(exe, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                             fs::perms::others_read | fs::perms::others_exec);
    fs::permissions(scenario, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                                  fs::perms::others_read);
  }
  // Five million steps would simulate for minutes: finishing within the timeout shows nothing was simulated.
  const auto r = polywall::testing::run_process({exe, "run", scenario, "--steps", "5000000", "--save-every",
                                                 "1000000", "--out", (dir_ / "ro").string(), "--quiet"},
                                                as_user);
  EXPECT_EQ(r.code, 2) << r.output();
  EXPECT_NE(r.output().find(
                fmt::format("output folder {} is not writable: Permission denied", (dir_ / "ro").string())),
            std::string::npos)
      << r.output();
  fs::permissions(dir_ / "ro", fs::perms::owner_all);
}

}  // namespace
