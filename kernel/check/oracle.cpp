#include "oracle.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <gmpxx.h>

namespace tetfront::check {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
Epeck::Point_2 ep(const Point2& p) { return {p.x, p.y}; }
Epeck::Point_3 ep(const Point3& p) { return {p.x, p.y, p.z}; }
template <class T>
Sign sign_of(T s) {
  return static_cast<Sign>(static_cast<int>(s));
}

}  // namespace

Sign oracle_orient2d(const Point2& a, const Point2& b, const Point2& c) {
  return sign_of(CGAL::orientation(ep(a), ep(b), ep(c)));
}
Sign oracle_orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return sign_of(CGAL::orientation(ep(a), ep(b), ep(c), ep(d)));
}
Sign oracle_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return sign_of(CGAL::side_of_oriented_circle(ep(a), ep(b), ep(c), ep(d)));
}
Sign oracle_insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                     const Point3& e) {
  return sign_of(CGAL::side_of_oriented_sphere(ep(a), ep(b), ep(c), ep(d), ep(e)));
}

Sign oracle_insphere_sos(const std::array<Point3, 5>& p) {
  std::array<int, 5> rank{};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) rank[i] += lex_less(p[j], p[i]);
  std::array<std::array<mpq_class, 5>, 5> m;
  const mpq_class delta(mpz_class(1), mpz_class(1) << 400);
  for (int i = 0; i < 5; ++i) {
    const mpq_class x(p[i].x), y(p[i].y), z(p[i].z);
    mpq_class eps = delta;
    for (int k = 0; k < rank[i]; ++k) eps *= delta;
    m[i] = {x, y, z, mpq_class(x * x + y * y + z * z + eps), 1};
  }
  int sign = 1;
  for (int col = 0; col < 5; ++col) {
    int piv = col;
    while (piv < 5 && m[piv][col] == 0) ++piv;
    if (piv == 5) return Sign::Zero;
    if (piv != col) {
      std::swap(m[piv], m[col]);
      sign = -sign;
    }
    for (int r = col + 1; r < 5; ++r) {
      const mpq_class f = m[r][col] / m[col][col];
      for (int k = col; k < 5; ++k) m[r][k] -= f * m[col][k];
    }
    sign *= sgn(m[col][col]);
  }
  // The 5x5 determinant equals det of the rows (p - e, |p - e|^2); insphere is its negation.
  return static_cast<Sign>(-sign);
}

}  // namespace tetfront::check
