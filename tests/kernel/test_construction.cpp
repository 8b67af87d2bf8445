// The exact segment-plane intersection point: correctly rounded, checked in rationals.

#include <gmpxx.h>

#include <cmath>

#include <gtest/gtest.h>

#include "check/generators.hpp"
#include "support/random.hpp"
#include "tetfront/kernel/construction.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

using test::seeded_rng;
using check::uniform;
using check::uniform_int;

mpq_class q(double x) { return mpq_class(x); }

/// The exact intersection of segment pq with plane abc, coordinate k, in rationals.
mpq_class exact_coordinate(const Point3& p, const Point3& qq, const Point3& a, const Point3& b,
                           const Point3& c, int k) {
  auto det = [&](const Point3& x) {
    const mpq_class bax = q(b.x) - q(a.x), bay = q(b.y) - q(a.y), baz = q(b.z) - q(a.z);
    const mpq_class cax = q(c.x) - q(a.x), cay = q(c.y) - q(a.y), caz = q(c.z) - q(a.z);
    const mpq_class xax = q(x.x) - q(a.x), xay = q(x.y) - q(a.y), xaz = q(x.z) - q(a.z);
    return mpq_class(bax * (cay * xaz - caz * xay) - bay * (cax * xaz - caz * xax) +
                     baz * (cax * xay - cay * xax));
  };
  const mpq_class dp = det(p), dq = det(qq);
  const double pk = k == 0 ? p.x : k == 1 ? p.y : p.z;
  const double qk = k == 0 ? qq.x : k == 1 ? qq.y : qq.z;
  return mpq_class((dp * q(qk) - dq * q(pk)) / (dp - dq));
}

/// x is the double nearest to v (ties to the even significand).
bool correctly_rounded(double x, const mpq_class& v) {
  const mpq_class err = abs(q(x) - v);
  const double up = std::nextafter(x, INFINITY), down = std::nextafter(x, -INFINITY);
  const mpq_class eu = abs(q(up) - v), ed = abs(q(down) - v);
  if (err > eu || err > ed) return false;
  if (err == eu || err == ed) {  // a tie: x must have an even significand
    int e;
    const double m = std::frexp(x, &e);
    return std::fmod(std::ldexp(m, 53), 2.0) == 0;
  }
  return true;
}

TEST(Construction, SegmentPlaneIntersectionIsCorrectlyRounded) {
  auto rng = seeded_rng(31);
  std::size_t cases = 0, wrong = 0;
  while (cases < 20000) {
    const int e = std::array{0, 0, -500, 480, -1000}[uniform_int(rng, 0, 4)];
    auto pt = [&] {
      return Point3{std::ldexp(uniform(rng, -1, 1), e), std::ldexp(uniform(rng, -1, 1), e),
                    std::ldexp(uniform(rng, -1, 1), e)};
    };
    const Point3 a = pt(), b = pt(), c = pt(), p = pt(), qq = pt();
    const Sign sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, qq);
    if (sp == sq || sp == Sign::Zero || sq == Sign::Zero) continue;
    ++cases;
    const Point3 x = segment_plane_intersection(p, qq, a, b, c);
    const double xs[3] = {x.x, x.y, x.z};
    for (int k = 0; k < 3; ++k)
      if (!correctly_rounded(xs[k], exact_coordinate(p, qq, a, b, c, k)) && ++wrong <= 5)
        ADD_FAILURE() << "coordinate " << k << " not correctly rounded at scale 2^" << e;
  }
  EXPECT_EQ(wrong, 0u);
}

TEST(Construction, EndpointOnThePlaneAndPreconditions) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const Point3 on{0.3, 0.1, 0}, above{0.1, 0.1, 1}, below{0.1, 0.1, -1};
  EXPECT_EQ(segment_plane_intersection(on, above, a, b, c), on);
  EXPECT_EQ(segment_plane_intersection(above, below, a, b, c), (Point3{0.1, 0.1, 0}));
  EXPECT_THROW(segment_plane_intersection(above, above, a, b, c), std::invalid_argument);
  EXPECT_THROW(segment_plane_intersection(on, on, a, b, c), std::invalid_argument);
  EXPECT_THROW(segment_plane_intersection({NAN, 0, 1}, below, a, b, c), std::invalid_argument);
}

// The nearest double, not a double rounding: 1/3 of the way across a tiny, subnormal range.
TEST(Construction, SubnormalResultsRoundOnce) {
  const double t = 0x1p-1070;
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const Point3 p{t, 3 * t, -1}, qq{t, 3 * t, 2};  // crosses z = 0 at one third
  const Point3 x = segment_plane_intersection(p, qq, a, b, c);
  EXPECT_EQ(x.x, t);
  EXPECT_EQ(x.y, 3 * t);
  EXPECT_EQ(x.z, 0.0);
  const Point3 p2{0, 0, -1}, q2{3 * t, 3 * t, 2};  // x = y = t exactly
  const Point3 x2 = segment_plane_intersection(p2, q2, a, b, c);
  EXPECT_EQ(x2.x, t);
  const Point3 p3{0, 0, -1}, q3{0x1p-1074, 0, 2};  // x = 2^-1074 / 3: rounds to 0
  EXPECT_EQ(segment_plane_intersection(p3, q3, a, b, c).x, 0.0);
  const Point3 q4{0x1p-1073, 0, 2};  // 2/3 of the smallest subnormal: rounds up to it
  EXPECT_EQ(segment_plane_intersection(p3, q4, a, b, c).x, 0x1p-1074);
}

}  // namespace
}  // namespace tetfront
