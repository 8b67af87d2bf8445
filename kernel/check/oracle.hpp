// Exact oracles for the predicates, independent of tetfront's own exact layers: CGAL's
// Exact_predicates_exact_constructions_kernel, and a GMP rational determinant for the
// symbolic perturbation.
#pragma once

#include <array>

#include "tetfront/kernel/types.hpp"

namespace tetfront::check {

Sign oracle_orient2d(const Point2& a, const Point2& b, const Point2& c);
Sign oracle_orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d);
Sign oracle_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
Sign oracle_insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                     const Point3& e);

/// insphere under the lifting perturbation |p|^2 + delta^(rank(p)+1), delta = 2^-400, from the
/// 5x5 determinant of rows (x, y, z, lift, 1) in rationals. Valid for inputs whose cofactors are
/// far below 2^400 (small integer coordinates).
Sign oracle_insphere_sos(const std::array<Point3, 5>& p);

}  // namespace tetfront::check
