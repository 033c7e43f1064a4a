// Signed distance: inside and outside, edge and vertex regions, convex and concave, both orientations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenario/geometry.h"

namespace polywall {
namespace {

constexpr double kTol = 1e-12;
using V = Eigen::Vector2d;

std::vector<V> reversed(std::vector<V> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

// An L shape (concave at (1, 1)): the unit square [0,2]x[0,2] minus [1,2]x[1,2].
const std::vector<V> kL = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
const std::vector<V> kSquare = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};

struct Case {
  V p;
  double s;
  V n;
};

void expect_cases(const std::vector<V>& poly, const std::vector<Case>& cases) {
  for (const auto& order : {poly, reversed(poly)})
    for (const Case& c : cases) {
      SignedDistance sd = polygon_signed_distance(order, c.p);
      EXPECT_NEAR(sd.s, c.s, kTol) << "at " << c.p.transpose();
      EXPECT_NEAR((sd.n - c.n).norm(), 0, kTol) << "at " << c.p.transpose() << " n " << sd.n.transpose();
    }
}

TEST(SignedDistance, ConvexSquare) {
  const double h = std::sqrt(0.5);
  expect_cases(kSquare, {
                            {{3, 1}, 1, {1, 0}},               // edge region, outside
                            {{1, -0.5}, 0.5, {0, -1}},         // below the bottom edge
                            {{3, 3}, std::sqrt(2.0), {h, h}},  // vertex region: nearest point is the corner
                            {{-1, -2}, std::sqrt(5.0), V(-1, -2) / std::sqrt(5.0)},
                            {{1.5, 1}, -0.5, {1, 0}},     // inside, nearest edge x = 2
                            {{1, 0.25}, -0.25, {0, -1}},  // inside, nearest edge y = 0
                        });
}

TEST(SignedDistance, ConcaveLShape) {
  const double h = std::sqrt(0.5);
  expect_cases(kL, {
                       {{1.8, 1.7}, 0.7, {0, 1}},               // in the notch, above the edge y = 1
                       {{1.5, 1.2}, 0.2, {0, 1}},               // in the notch, just above y = 1
                       {{1.2, 1.5}, 0.2, {1, 0}},               // in the notch, right of x = 1
                       {{0.7, 1.5}, -0.3, {1, 0}},              // inside the upper arm, nearest x = 1
                       {{1.5, 0.7}, -0.3, {0, 1}},              // inside the lower arm, nearest y = 1
                       {{0.9, 0.9}, -std::sqrt(0.02), {h, h}},  // inside, nearest the reflex vertex (1, 1)
                       {{-0.5, 1}, 0.5, {-1, 0}},               // outside the left edge
                       {{2.3, 1.4}, 0.5, {0.6, 0.8}},           // outside, vertex region of (2, 1)
                   });
}

TEST(SignedDistance, OnTheBoundaryIsZeroWithTheOutwardNormal) {
  for (const auto& order : {kSquare, reversed(kSquare)}) {
    SignedDistance sd = polygon_signed_distance(order, {2, 1});
    EXPECT_NEAR(sd.s, 0, kTol);
    EXPECT_NEAR((sd.n - V(1, 0)).norm(), 0, kTol);
  }
}

TEST(SignedDistance, Circle) {
  SignedDistance out = circle_signed_distance({1, 1}, 2, {4, 5});
  EXPECT_NEAR(out.s, 3, kTol);
  EXPECT_NEAR((out.n - V(0.6, 0.8)).norm(), 0, kTol);
  SignedDistance in = circle_signed_distance({1, 1}, 2, {1, 2});
  EXPECT_NEAR(in.s, -1, kTol);
  EXPECT_NEAR((in.n - V(0, 1)).norm(), 0, kTol);  // inside, grad s still points away from the centre
}

TEST(SignedDistance, PaperDiamondTipIsItsOwnNearestPoint) {
  const double t = 3 * std::sqrt(3.0);
  std::vector<V> diamond = {{59.5 - t, 170}, {59.5, 167}, {59.5 + t, 170}, {59.5, 173}};
  SignedDistance sd = polygon_signed_distance(diamond, {59.5 - t - 0.7, 170});
  EXPECT_NEAR(sd.s, 0.7, kTol);  // straight ahead of the 60-degree tip
  EXPECT_NEAR((sd.n - V(-1, 0)).norm(), 0, kTol);
}

TEST(Polygon, AreaCentroidAndSelfIntersection) {
  EXPECT_NEAR(polygon_signed_area(kSquare), 4, kTol);
  EXPECT_NEAR(polygon_signed_area(reversed(kSquare)), -4, kTol);
  EXPECT_NEAR(polygon_signed_area(kL), 3, kTol);
  EXPECT_NEAR((polygon_area_centroid(kSquare) - V(1, 1)).norm(), 0, kTol);
  // The L's centroid: 2 unit squares at x = 0.5 and 1 at 1.5 (x), and likewise in y: (5/6, 5/6).
  EXPECT_NEAR((polygon_area_centroid(kL) - V(5.0 / 6, 5.0 / 6)).norm(), 0, kTol);
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));  // collinear overlap
}

}  // namespace
}  // namespace polywall
