#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "check/generators.hpp"
#include "check/oracle.hpp"
#include "support/random.hpp"
#include "tetfront/kernel/measures.hpp"

namespace tetfront {
namespace {

const Point3 A{1, 1, 1}, B{1, -1, -1}, C{-1, 1, -1}, D{-1, -1, 1};  // regular, edge 2 sqrt 2

// Random points at a random scale (2^-30 to 2^30), and points nearly in a triangle's plane.
struct ScaledPoints {
  explicit ScaledPoints(std::uint64_t salt) : rng(test::seeded_rng(salt)) {}
  void rescale() { scale = std::ldexp(1.0, e(rng)); }
  Point3 point() { return {scale * u(rng), scale * u(rng), scale * u(rng)}; }
  Point3 near(const Point3& a, const Point3& b, const Point3& c) {
    const double s = u(rng), t = u(rng), off = std::ldexp(u(rng), -40);
    return {a.x + s * (b.x - a.x) + t * (c.x - a.x) + off * scale,
            a.y + s * (b.y - a.y) + t * (c.y - a.y), a.z + s * (b.z - a.z) + t * (c.z - a.z)};
  }
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{-1, 1};
  std::uniform_int_distribution<int> e{-30, 30};
  double scale = 1;
};

TEST(Measures, FaceQualityIsQualityToTheLastBitInOneLaneOrTwo) {
  ScaledPoints r(0xface);
  for (int trial = 0; trial < 2000; ++trial) {
    r.rescale();
    const Point3 a = r.point(), b = r.point(), c = r.point();
    const FaceQuality f(a, b, c), g(b, c, a);
    for (int k = 0; k < 8; ++k) {
      // Anywhere, nearly in the face's plane, and on a corner.
      for (const Point3& x : {r.point(), r.near(a, b, c), a}) {
        const double want = quality(a, b, c, x), got = f.at(x);
        ASSERT_EQ(std::memcmp(&want, &got, sizeof want), 0)
            << "trial " << trial << ": " << want << " vs " << got;
        // Two faces in two lanes: each lane is the one face's value, either way round.
        const double want_g = quality(b, c, a, x);
        double qf, qg;
        FaceQuality::at2(f, g, x, qf, qg);
        ASSERT_EQ(std::memcmp(&want, &qf, sizeof want), 0) << "trial " << trial << ": " << want << " vs " << qf;
        ASSERT_EQ(std::memcmp(&want_g, &qg, sizeof want), 0) << "trial " << trial << ": " << want_g << " vs " << qg;
        FaceQuality::at2(g, f, x, qg, qf);
        ASSERT_EQ(std::memcmp(&want, &qf, sizeof want), 0) << "trial " << trial;
        ASSERT_EQ(std::memcmp(&want_g, &qg, sizeof want), 0) << "trial " << trial;
      }
    }
  }

  // A face and point all in one place: no edge, q 0 (not a NaN), in either form.
  const Point3 p{0.5, -2, 3};
  const FaceQuality z(p, p, p), f(p, {1, 0, 0}, {0, 1, 0});
  EXPECT_EQ(z.at(p), 0.0);
  double qz, qf;
  FaceQuality::at2(z, f, p, qz, qf);
  EXPECT_EQ(qz, 0.0);
  EXPECT_EQ(qf, quality(p, {1, 0, 0}, {0, 1, 0}, p));
}

TEST(Measures, QualityFromCubesIsQualityToTheLastBit) {
  ScaledPoints r(0xc0be);
  for (int trial = 0; trial < 20000; ++trial) {
    r.rescale();
    const Point3 a = r.point(), b = r.point(), c = r.point();
    // Anywhere, and nearly in abc's plane (a sliver).
    const Point3 d = trial % 2 ? r.point() : r.near(a, b, c);
    // Each edge measured either way round: the cube is the same.
    const bool flip = trial % 3 == 0;
    auto cube = [&](const Point3& p, const Point3& q) { return flip ? edge_cube(q, p) : edge_cube(p, q); };
    const double want = quality(a, b, c, d);
    const double got = quality_from_cubes(
        a, b, c, d, {cube(a, b), cube(a, c), cube(a, d), cube(b, c), cube(b, d), cube(c, d)});
    ASSERT_EQ(std::memcmp(&want, &got, sizeof want), 0)
        << "trial " << trial << ": " << want << " vs " << got;
  }
  EXPECT_EQ(quality_from_cubes(A, A, A, A, {0, 0, 0, 0, 0, 0}), 0.0);
}

TEST(Measures, RegularTetrahedron) {
  const double v = signed_volume(A, B, C, D);
  EXPECT_NEAR(std::fabs(v), 8.0 / 3.0, 1e-14);
  const Point3& b = v > 0 ? B : C;
  const Point3& c = v > 0 ? C : B;
  EXPECT_NEAR(quality(A, b, c, D), 1.0, 1e-14);
  EXPECT_NEAR(radius_ratio(A, b, c, D), 1.0, 1e-14);
  for (double angle : dihedral_angles(A, b, c, D)) EXPECT_NEAR(angle, std::acos(1.0 / 3.0), 1e-14);
}

TEST(Measures, InvertedAndFlat) {
  const double q = quality(A, B, C, D);
  EXPECT_NEAR(std::fabs(q), 1.0, 1e-14);
  EXPECT_NEAR(quality(A, C, B, D), -q, 1e-14);  // one swap inverts
  EXPECT_LT(radius_ratio(A, C, B, D) * radius_ratio(A, B, C, D), 0);
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{1, 1, 0};
  EXPECT_EQ(quality(a, b, c, d), 0.0);
  EXPECT_EQ(radius_ratio(a, b, c, d), 0.0);
  EXPECT_EQ(quality(a, a, a, a), 0.0);
}

// Near-flat tetrahedra (points on a plane up to rounding, some perturbed by ulps): the
// floating-point volume gets the orientation wrong on some, quality_exact_sign never.
TEST(Measures, QualityExactSignFollowsTheOracle) {
  auto rng = test::seeded_rng(21);
  std::size_t wrong_fp = 0, wrong_exact = 0, magnitude = 0, zeros = 0, out_of_range = 0;
  for (int i = 0; i < 100000; ++i) {
    const auto p = check::finish(rng, check::near_plane(rng, 4));
    const Sign truth = check::oracle_orient3d(p[0], p[1], p[2], p[3]);
    const double q = quality(p[0], p[1], p[2], p[3]);
    const double qe = quality_exact_sign(p[0], p[1], p[2], p[3]);
    // The generator also scales to 1e-150 and 1e150, where q itself under- or overflows.
    if (truth != Sign::Zero && !(std::isfinite(q) && q != 0)) {
      ++out_of_range;
      continue;
    }
    const Sign fp = q > 0 ? Sign::Positive : q < 0 ? Sign::Negative : Sign::Zero;
    const Sign ex = qe > 0 ? Sign::Positive : qe < 0 ? Sign::Negative : Sign::Zero;
    wrong_fp += fp != truth;
    wrong_exact += ex != truth;
    zeros += truth == Sign::Zero;
    magnitude += truth != Sign::Zero && std::fabs(qe) != std::fabs(q);
  }
  EXPECT_EQ(wrong_exact, 0u);
  EXPECT_EQ(magnitude, 0u);
  EXPECT_GT(wrong_fp, 0u) << "the generator should make tets whose rounded volume has the wrong sign";
  EXPECT_GT(zeros, 0u);
  EXPECT_LT(out_of_range, 50000u);
}

TEST(Measures, RightCornerTetrahedron) {
  const Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  EXPECT_NEAR(signed_volume(o, x, y, z), 1.0 / 6.0, 1e-16);
  // q = 36 sqrt2 (1/6) / (3 * 1 + 3 * 2 sqrt 2)
  EXPECT_NEAR(quality(o, x, y, z), 6 * std::sqrt(2.0) / (3 + 6 * std::sqrt(2.0)), 1e-15);
  const auto ang = dihedral_angles(o, x, y, z);
  // Edges at the corner meet at right angles; the others at acos(1/sqrt 3).
  for (int k : {0, 1, 2}) EXPECT_NEAR(ang[k], std::numbers::pi / 2, 1e-15);
  for (int k : {3, 4, 5}) EXPECT_NEAR(ang[k], std::acos(1 / std::sqrt(3.0)), 1e-15);
  // The dihedral angles of a tetrahedron sum to more than 2 pi and less than 3 pi.
  double sum = 0;
  for (double a : ang) sum += a;
  EXPECT_GT(sum, 2 * std::numbers::pi);
  EXPECT_LT(sum, 3 * std::numbers::pi);
}

}  // namespace
}  // namespace tetfront
