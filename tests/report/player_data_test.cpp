// The player's data file (report/player_data.h): S fits the budget and is the least that does, and the
// int16 positions decode to the trajectory within half a quantum.
#include "report/player_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace polywall::report {
namespace {

// RFC 4648 base64, decoded here rather than through the code under test.
std::string unbase64(const std::string& s) {
  static const std::string abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned buf = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    buf = (buf << 6) | static_cast<unsigned>(abc.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buf >> bits) & 0xff);
    }
  }
  return out;
}

TEST(PlayerStride, TheLeastMultipleOfSaveEveryThatFits) {
  const std::size_t per_frame = 17068, fixed = 65536, budget = 8'000'000;
  for (int save_every : {1, 5, 7}) {
    const int s = player_stride(3000, save_every, per_frame, fixed, budget);
    EXPECT_EQ(s % save_every, 0);
    EXPECT_LE((3000 / s + 1) * per_frame + fixed, budget) << s;
    if (s > save_every) {
      EXPECT_GT((3000 / (s - save_every) + 1) * per_frame + fixed, budget) << s;
    }
  }
  EXPECT_EQ(player_stride(100, 5, 10, 0, 8'000'000), 5);  // everything fits: every kept step
}

TEST(PlayerData, PositionsDecodeToTheTrajectoryWithinHalfAQuantum) {
  Scenario sc;
  sc.name = "t";
  constexpr int kRobots = 3, kFrames = 11, kSaveEvery = 2;
  Eigen::MatrixXd frames(2 * kRobots, kFrames);
  for (int f = 0; f < kFrames; ++f)
    for (int i = 0; i < kRobots; ++i) {
      frames(2 * i, f) = 40.0 + 0.37 * f + i;
      frames(2 * i + 1, f) = 170.0 - 0.11 * f * i;
    }
  RunResult run;
  run.steps = (kFrames - 1) * kSaveEvery;
  run.save_every = kSaveEvery;
  run.trajectory = Trajectory(frames);
  PlayerInput in{"t", "player-1", &sc, {{"polygon_wall", &run}}};
  const PlayerData d = player_data(in);
  EXPECT_EQ(d.every, kSaveEvery);
  EXPECT_EQ(d.frames, kFrames);
  const std::string js = d.js;
  const size_t a = js.find("push(") + 5, b = js.rfind(");");
  const nlohmann::json j = nlohmann::json::parse(js.substr(a, b - a));
  EXPECT_EQ(j["every"], kSaveEvery);
  const std::string bytes = unbase64(j["variants"][0]["positions"]);
  ASSERT_EQ(bytes.size(), size_t(kFrames * kRobots * 4));
  const double q = j["quantum"], ox = j["origin"][0], oy = j["origin"][1];
  for (int f = 0; f < kFrames; ++f)
    for (int i = 0; i < kRobots; ++i)
      for (int c = 0; c < 2; ++c) {
        const size_t k = (size_t(f) * kRobots + i) * 4 + c * 2;
        const auto v = static_cast<std::int16_t>(static_cast<std::uint8_t>(bytes[k]) |
                                                 (static_cast<std::uint8_t>(bytes[k + 1]) << 8));
        EXPECT_NEAR((c ? oy : ox) + q * v, frames(2 * i + c, f), q / 2 + 1e-12) << f << " " << i << " " << c;
      }
  // A budget that holds 4 of the 11 frames (each 3 robots x 4 bytes, 16 base64 characters): S grows to
  // keep the file under it.
  in.budget = d.js.size() - (kFrames - 4) * 16;
  const PlayerData small = player_data(in);
  EXPECT_LE(small.js.size(), in.budget);
  EXPECT_GT(small.every, kSaveEvery);
  EXPECT_EQ(small.every % kSaveEvery, 0);
}

// The deadlock mode is offered when one variant holds deadlock.npy's frames: that variant's bytes are 255
// where a robot is in an escape and 0 elsewhere (one scale, as polywall render's), the other's null (drawn
// plain).
TEST(PlayerData, TheDeadlockModeIsOfferedForTheVariantsThatHoldIt) {
  Scenario sc;
  sc.name = "t";
  constexpr int kRobots = 2, kFrames = 3;
  Eigen::MatrixXd frames = Eigen::MatrixXd::Constant(2 * kRobots, kFrames, 1.0);
  RunResult plain, live;
  for (RunResult* r : {&plain, &live}) {
    r->steps = kFrames - 1;
    r->save_every = 1;
    r->trajectory = Trajectory(frames);
  }
  live.deadlock.setZero(kRobots, kFrames);
  live.deadlock(1, 2) = 1;  // robot 2 deadlocked at the last frame
  PlayerInput in{"t", "player-1", &sc, {{"without", &plain}, {"with", &live}}};
  const std::string js = player_data(in).js;
  const size_t a = js.find("push(") + 5, b = js.rfind(");");
  const nlohmann::json j = nlohmann::json::parse(js.substr(a, b - a));
  ASSERT_TRUE(j["colours"].contains("deadlock"));
  const nlohmann::json& c = j["colours"]["deadlock"];
  EXPECT_EQ(c["max"], 1);
  EXPECT_TRUE(c["values"][0].is_null());
  const std::string bytes = unbase64(c["values"][1]);
  ASSERT_EQ(bytes.size(), size_t(kRobots * kFrames));
  for (int f = 0; f < kFrames; ++f)
    for (int i = 0; i < kRobots; ++i)
      EXPECT_EQ(static_cast<std::uint8_t>(bytes[f * kRobots + i]), f == 2 && i == 1 ? 255 : 0) << f << i;
}

}  // namespace
}  // namespace polywall::report
