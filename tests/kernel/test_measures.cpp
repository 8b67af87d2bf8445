#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tetfront/kernel/measures.hpp"

namespace tetfront {
namespace {

const Point3 A{1, 1, 1}, B{1, -1, -1}, C{-1, 1, -1}, D{-1, -1, 1};  // regular, edge 2 sqrt 2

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
