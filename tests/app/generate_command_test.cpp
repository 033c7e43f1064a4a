// `polywall generate field` through the real binary. Gaps and containment are checked here with their own
// geometry (boundaries sampled point by point, a crossing-number inside test), not with the generator's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using polywall::testing::Args;
using polywall::testing::run_polywall;
using Point = std::array<double, 2>;

polywall::testing::ProcessResult generate(Args args) {
  args.insert(args.begin(), {"generate", "field"});
  return run_polywall(args);
}

json generated(const Args& args) {
  auto r = generate(args);
  EXPECT_EQ(r.code, 0) << r.output();
  return json::parse(r.out);
}

// Points along an obstacle's boundary, at most `h` apart.
std::vector<Point> boundary(const json& o, double h) {
  std::vector<Point> pts;
  if (o["type"] == "circle") {
    const double cx = o["center"][0], cy = o["center"][1], r = o["radius"];
    const int n = static_cast<int>(std::ceil(2 * M_PI * r / h));
    for (int k = 0; k < n; ++k)
      pts.push_back({cx + r * std::cos(2 * M_PI * k / n), cy + r * std::sin(2 * M_PI * k / n)});
    return pts;
  }
  const json& v = o["vertices"];
  for (size_t i = 0; i < v.size(); ++i) {
    const Point a{v[i][0], v[i][1]}, b{v[(i + 1) % v.size()][0], v[(i + 1) % v.size()][1]};
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / h)));
    for (int k = 0; k < n; ++k) pts.push_back({a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n});
  }
  return pts;
}

bool inside(const json& o, const Point& p) {
  if (o["type"] == "circle")
    return std::hypot(p[0] - o["center"][0].get<double>(), p[1] - o["center"][1].get<double>()) <
           o["radius"].get<double>();
  const json& v = o["vertices"];
  bool in = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const double xi = v[i][0], yi = v[i][1], xj = v[j][0], yj = v[j][1];
    if ((yi > p[1]) != (yj > p[1]) && p[0] < (xj - xi) * (p[1] - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

// The least distance between two sampled boundaries; never below the true gap.
double sampled_gap(const std::vector<Point>& a, const std::vector<Point>& b) {
  double g = INFINITY;
  for (const auto& p : a)
    for (const auto& q : b) g = std::min(g, std::hypot(p[0] - q[0], p[1] - q[1]));
  return g;
}

void expect_separated_and_in_band(const json& sc, double gap, double x0, double x1, double y0, double y1) {
  const json& obs = sc["obstacles"];
  std::vector<std::vector<Point>> b;
  for (const auto& o : obs) b.push_back(boundary(o, 0.05));
  for (size_t i = 0; i < obs.size(); ++i) {
    for (const auto& p : b[i]) {
      EXPECT_TRUE(p[0] >= x0 && p[0] <= x1 && p[1] >= y0 && p[1] <= y1)
          << "obstacle " << i << " leaves the band at (" << p[0] << ", " << p[1] << ")";
    }
    for (size_t k = i + 1; k < obs.size(); ++k) {
      EXPECT_GE(sampled_gap(b[i], b[k]), gap) << "obstacles " << i << " and " << k;
      EXPECT_FALSE(inside(obs[k], b[i][0]) || inside(obs[i], b[k][0]))
          << "one of " << i << ", " << k << " holds the other";
    }
  }
}

TEST(Generate, SameSeedSameBytesOtherSeedOtherFile) {
  auto a = generate({"--seed", "7", "--count", "10"}), b = generate({"--seed", "7", "--count", "10"}),
       c = generate({"--seed", "8", "--count", "10"});
  ASSERT_EQ(a.code, 0) << a.output();
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  // --out writes those same bytes.
  const fs::path dir = polywall::testing::fresh_test_dir("polywall-generate");
  fs::create_directories(dir);
  auto r = generate({"--seed", "7", "--out", dir / "f.json", "--count", "10"});
  ASSERT_EQ(r.code, 0) << r.output();
  EXPECT_EQ(polywall::testing::read_file(dir / "f.json"), a.out);
  r = run_polywall({"validate", dir / "f.json"});
  EXPECT_EQ(r.code, 0) << r.output();
  fs::remove_all(dir);
}

TEST(Generate, DescriptionRecordsTheCommandLine) {
  const json sc = generated({"--seed", "3", "--count", "4", "--gap", "2.5"});
  EXPECT_EQ(sc["description"],
            "4 random obstacles, made by: polywall generate field --seed 3 --count 4 --gap 2.5");
  EXPECT_EQ(sc["obstacles"].size(), 4u);
}

TEST(Generate, ObstaclesKeepTheGapAndStayInTheBand) {
  // The paper's swarm: front x 40, rows y 150.5 .. 189.5. The band: x 50 .. 50 + L, y 145.5 .. 194.5.
  for (int seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    const json sc = generated({"--seed", std::to_string(seed), "--count", "15"});
    ASSERT_EQ(sc["obstacles"].size(), 15u);
    expect_separated_and_in_band(sc, 2.0, 50, 90, 145.5, 194.5);
  }
  const json sc = generated(
      {"--seed", "4", "--count", "8", "--gap", "4", "--size-range", "0.5", "1.5", "--length", "20"});
  expect_separated_and_in_band(sc, 4.0, 50, 70, 145.5, 194.5);
  for (const auto& o : sc["obstacles"]) {
    if (o["type"] == "circle") {
      EXPECT_GE(o["radius"].get<double>(), 0.5);
      EXPECT_LE(o["radius"].get<double>(), 1.5);
    }
    if (o["type"] == "polygon") {
      EXPECT_GE(o["vertices"].size(), 3u);
      EXPECT_LE(o["vertices"].size(), 8u);
    }
  }
}

TEST(Generate, TakesTheSwarmFromABase) {
  // small.json: a 6 x 6 swarm, front x 40, rows y 167.5 .. 172.5: the band is y 162.5 .. 177.5.
  const json sc = generated(
      {"--seed", "5", "--count", "3", "--size-range", "1", "2", "--base", POLYWALL_TEST_DIR "/small.json"});
  EXPECT_EQ(sc["swarm"]["rows"], 6);
  EXPECT_EQ(sc["tracked"], json::parse("[8]"));
  expect_separated_and_in_band(sc, 2.0, 50, 90, 162.5, 177.5);
}

TEST(Generate, BadArgumentsExitTwoWithAReason) {
  auto r = generate({"--seed", "1", "--count", "60", "--size-range", "4", "4"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("no room"), std::string::npos) << r.output();
  r = generate({"--count", "3"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("--seed"), std::string::npos) << r.output();
  r = generate({"--seed", "1", "--count", "3", "--size-range", "4", "1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("0 < A <= B"), std::string::npos) << r.output();
  r = generate({"--seed", "1", "--count", "3", "--length", "3"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("too small"), std::string::npos) << r.output();
  r = generate({"--seed", "1", "--count", "3", "--base", "/nonexistent.json"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output().find("/nonexistent.json: cannot open"), std::string::npos) << r.output();
}

}  // namespace
