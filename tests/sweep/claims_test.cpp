// Claims: one holder at a time; a dead holder's claim is taken over, a live or remote one is not.
#include "sweep/claims.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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

TEST_F(Claims, AnotherHostsClaimIsLeftAlone) {
  polywall::testing::write_text(dir_, "claim", fmt::format("not-{} {} 1\n", this_process().host, dead_pid()));
  EXPECT_FALSE(Claim::acquire(path())) << "its process may live there";
}

TEST_F(Claims, AHalfWrittenClaimIsTakenOverAfterAGrace) {
  polywall::testing::write_text(dir_, "claim", "");
  EXPECT_TRUE(Claim::acquire(path()));
}

}  // namespace
}  // namespace polywall::sweep
