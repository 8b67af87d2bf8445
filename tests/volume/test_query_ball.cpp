// The AFT's query ball: the smallest ball holding two balls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "front_state.hpp"  // dist2
#include "query_ball.hpp"

namespace tetfront::aft {
namespace {

double distance(const Point3& p, const Point3& q) { return std::sqrt(dist2(p, q)); }

// Every point of ball (c, r) lies in s: the farthest one, on the line through the centres, in
// double precision (its error far below the 1e-12 growth).
bool holds(const Sphere& s, const Point3& c, double r) { return distance(s.c, c) + r <= s.r; }

TEST(QueryBall, HoldsBothBallsAndIsTheSmallest) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-1, 1), radius(0, 2), exponent(-6, 6);
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::pow(10.0, exponent(rng));
    const Point3 a{scale * coord(rng), scale * coord(rng), scale * coord(rng)};
    Point3 b{scale * coord(rng), scale * coord(rng), scale * coord(rng)};
    if (i % 7 == 0) b = {a.x + scale * 1e-9 * coord(rng), a.y, a.z};  // nearly concentric
    const double ra = scale * radius(rng), rb = i % 11 == 0 ? 0.0 : scale * radius(rng);
    const Sphere s = enclosing_ball(a, ra, b, rb);
    ASSERT_TRUE(holds(s, a, ra)) << i;
    ASSERT_TRUE(holds(s, b, rb)) << i;
    // No ball holding both is smaller than half their span along the line of the centres (nor
    // than either ball).
    const double span = std::max({0.5 * (distance(a, b) + ra + rb), ra, rb});
    ASSERT_LE(s.r, span * (1 + 1e-9)) << i;
  }
}

TEST(QueryBall, ABallInsideTheOtherGivesTheOther) {
  const Point3 a{0, 0, 0}, b{0.5, 0, 0};
  const Sphere s = enclosing_ball(a, 2, b, 1);
  EXPECT_EQ(s.r, 2);
  EXPECT_EQ(s.c.x, 0);
  const Sphere t = enclosing_ball(b, 1, a, 2);
  EXPECT_EQ(t.r, 2);
  EXPECT_EQ(t.c.x, 0);
  const Sphere u = enclosing_ball(a, 1, a, 1);  // the same ball twice
  EXPECT_EQ(u.r, 1);
}

TEST(QueryBall, DisjointBallsSpanTheLineOfCentres) {
  const Sphere s = enclosing_ball({0, 0, 0}, 1, {4, 0, 0}, 1);
  EXPECT_NEAR(s.r, 3, 1e-11);
  EXPECT_NEAR(s.c.x, 2, 1e-12);
  EXPECT_EQ(s.c.y, 0);
  // Unequal radii: from -1 to 7, so the centre is at 3.
  const Sphere t = enclosing_ball({0, 0, 0}, 1, {4, 0, 0}, 3);
  EXPECT_NEAR(t.r, 4, 1e-11);
  EXPECT_NEAR(t.c.x, 3, 1e-12);
}

}  // namespace
}  // namespace tetfront::aft
