// Claims: one holder at a time; a dead holder's claim is taken over, a live one is not, nor another host's
// until it has gone unrefreshed for the timeout; the heartbeat refreshes the claims held.
#include "sweep/claims.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "tests/sweep/sweep_test_files.h"

namespace polywall::sweep {
namespace {

namespace fs = std::filesystem;

class Claims : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = polywall::testing::fresh_test_dir("polywall-claims");
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path() const { return (dir_ / "claim").string(); }
  fs::path dir_;
};

// A pid that was alive a moment ago and is gone now: a child that has exited and been reaped.
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST_F(Claims, OneHolderAtATime) {
  std::optional<Claim> first = Claim::acquire(path());
  ASSERT_TRUE(first);
  EXPECT_EQ(polywall::testing::read_file(path()),
            fmt::format("{} {} {}\n", this_process().host, ::getpid(), this_process().start));
  EXPECT_FALSE(Claim::acquire(path())) << "this live process holds it";
  first.reset();
  EXPECT_FALSE(fs::exists(path())) << "released";
  EXPECT_TRUE(Claim::acquire(path()));
}

TEST_F(Claims, ADeadProcessesClaimIsTakenOver) {
  polywall::testing::write_text(dir_, "claim", fmt::format("{} {} 12345\n", this_process().host, dead_pid()));
  std::optional<Claim> c = Claim::acquire(path());
  ASSERT_TRUE(c);
  EXPECT_EQ(polywall::testing::read_file(path()),
            fmt::format("{} {} {}\n", this_process().host, ::getpid(), this_process().start));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename(), "claim") << "no takeover marker left behind";
}

TEST_F(Claims, AReusedPidIsNotTheHolder) {
  // Our own pid with another start time: the holder died and the pid went to this process.
  polywall::testing::write_text(dir_, "claim", fmt::format("{} {} 1\n", this_process().host, ::getpid()));
  EXPECT_TRUE(Claim::acquire(path()));
}

// Sets the claim file's modification time `age` in the past.
void age_file(const std::string& path, std::chrono::seconds age) {
  const auto t = fs::file_time_type::clock::now() - age;
  fs::last_write_time(path, t);
}

TEST_F(Claims, AnotherHostsFreshClaimIsLeftAlone) {
  polywall::testing::write_text(dir_, "claim", fmt::format("not-{} {} 1\n", this_process().host, dead_pid()));
  EXPECT_FALSE(Claim::acquire(path())) << "its process may live there";
  age_file(path(), kClaimTimeout - std::chrono::seconds(30));
  EXPECT_FALSE(Claim::acquire(path())) << "refreshed within the timeout: alive";
}

TEST_F(Claims, AnotherHostsStaleClaimIsTakenOverAfterTheTimeout) {
  EXPECT_EQ(kClaimTimeout, std::chrono::minutes(10)) << "the timeout docs/ states";
  const std::string other = fmt::format("not-{} 4242 1\n", this_process().host);
  polywall::testing::write_text(dir_, "claim", other);
  age_file(path(), kClaimTimeout + std::chrono::seconds(30));
  std::optional<Claim> c = Claim::acquire(path());
  ASSERT_TRUE(c) << "not refreshed for longer than the timeout: its host is presumed dead";
  EXPECT_EQ(polywall::testing::read_file(path()),
            fmt::format("{} {} {}\n", this_process().host, ::getpid(), this_process().start));
  // A shorter timeout, as a caller may give it.
  c.reset();
  polywall::testing::write_text(dir_, "claim", other);
  age_file(path(), std::chrono::seconds(5));
  EXPECT_FALSE(Claim::acquire(path(), std::chrono::seconds(60)));
  EXPECT_TRUE(Claim::acquire(path(), std::chrono::seconds(2)));
}

TEST_F(Claims, TheHeartbeatKeepsHeldClaimsFresh) {
  std::optional<Claim> held = Claim::acquire(path());
  ASSERT_TRUE(held);
  age_file(path(), std::chrono::hours(1));
  {
    const ClaimHeartbeat beat(std::chrono::milliseconds(20));
    for (int i = 0;
         i < 250 && fs::file_time_type::clock::now() - fs::last_write_time(path()) > std::chrono::minutes(1);
         ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_LT(fs::file_time_type::clock::now() - fs::last_write_time(path()), std::chrono::minutes(1))
      << "refreshed while held";
  held.reset();
  polywall::testing::write_text(dir_, "other", "x");
  age_file((dir_ / "other").string(), std::chrono::hours(1));
  {
    const ClaimHeartbeat beat(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_GT(fs::file_time_type::clock::now() - fs::last_write_time(dir_ / "other"), std::chrono::minutes(50))
      << "only held claims are touched";
}

TEST_F(Claims, AHalfWrittenClaimIsTakenOverAfterAGrace) {
  polywall::testing::write_text(dir_, "claim", "");
  EXPECT_TRUE(Claim::acquire(path()));
}

}  // namespace
}  // namespace polywall::sweep
