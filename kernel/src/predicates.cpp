// The exact layers of the predicates: expansion arithmetic, then GMP integers.
//
// Each determinant is written once as a template over the number type and instantiated for
// Expansion and for mpz_class.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <gmpxx.h>

#include "expansion.hpp"
#include "integers.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

using detail::Expansion;

// ---- the determinants, once for every number type ----

template <class NT>
NT orient2d_formula(const NT& bax, const NT& bay, const NT& cax, const NT& cay) {
  return NT(bax * cay) - NT(bay * cax);
}

template <class NT>
NT orient3d_formula(const NT& bax, const NT& bay, const NT& baz, const NT& cax, const NT& cay,
                    const NT& caz, const NT& dax, const NT& day, const NT& daz) {
  const NT m1 = NT(cay * daz) - NT(caz * day);
  const NT m2 = NT(day * baz) - NT(daz * bay);
  const NT m3 = NT(bay * caz) - NT(baz * cay);
  return NT(NT(bax * m1) + NT(cax * m2)) + NT(dax * m3);
}

template <class NT>
NT incircle_formula(const NT& adx, const NT& ady, const NT& bdx, const NT& bdy, const NT& cdx,
                    const NT& cdy) {
  const NT alift = NT(adx * adx) + NT(ady * ady);
  const NT blift = NT(bdx * bdx) + NT(bdy * bdy);
  const NT clift = NT(cdx * cdx) + NT(cdy * cdy);
  const NT m1 = NT(bdx * cdy) - NT(cdx * bdy);
  const NT m2 = NT(cdx * ady) - NT(adx * cdy);
  const NT m3 = NT(adx * bdy) - NT(bdx * ady);
  return NT(NT(alift * m1) + NT(blift * m2)) + NT(clift * m3);
}

// det of the rows (p - e, |p - e|^2), p = a..d; insphere's sign is the opposite.
template <class NT>
NT insphere_formula(const std::array<NT, 12>& v) {
  const NT &aex = v[0], &aey = v[1], &aez = v[2], &bex = v[3], &bey = v[4], &bez = v[5];
  const NT &cex = v[6], &cey = v[7], &cez = v[8], &dex = v[9], &dey = v[10], &dez = v[11];
  const NT ab = NT(aex * bey) - NT(bex * aey), bc = NT(bex * cey) - NT(cex * bey);
  const NT cd = NT(cex * dey) - NT(dex * cey), da = NT(dex * aey) - NT(aex * dey);
  const NT ac = NT(aex * cey) - NT(cex * aey), bd = NT(bex * dey) - NT(dex * bey);
  const NT abc = NT(NT(aez * bc) - NT(bez * ac)) + NT(cez * ab);
  const NT bcd = NT(NT(bez * cd) - NT(cez * bd)) + NT(dez * bc);
  const NT cda = NT(NT(cez * da) + NT(dez * ac)) + NT(aez * cd);
  const NT dab = NT(NT(dez * ab) + NT(aez * bd)) + NT(bez * da);
  const NT alift = NT(NT(aex * aex) + NT(aey * aey)) + NT(aez * aez);
  const NT blift = NT(NT(bex * bex) + NT(bey * bey)) + NT(bez * bez);
  const NT clift = NT(NT(cex * cex) + NT(cey * cey)) + NT(cez * cez);
  const NT dlift = NT(NT(dex * dex) + NT(dey * dey)) + NT(dez * dez);
  return NT(NT(dlift * abc) - NT(clift * dab)) + NT(NT(blift * cda) - NT(alift * bcd));
}

// ---- input range of the expansion layer ----

// A degree-d determinant in expansion arithmetic is exact when every two-product's error term
// is representable: all components are multiples of 2^(k E) for degree k, E the smallest ulp
// exponent of the nonzero inputs, and the error of a*b is representable when
// exponent(a) + exponent(b) >= -970. So E * d >= -970, i.e. |c| >= 2^(52 - 970/d). Upper: the
// largest partial value, (number of monomials) * (2 max|c|)^d, stays below 2^1023.
struct Range {
  double min_abs, max_abs;
};
constexpr Range expansion_range(int degree) {
  switch (degree) {
    case 2: return {0x1p-433, 0x1p499};
    case 3: return {0x1p-271, 0x1p329};
    case 4: return {0x1p-190, 0x1p249};
    default: return {0x1p-142, 0x1p199};
  }
}

template <std::size_t N>
void require_finite(const std::array<double, N>& c) {
  for (double x : c)
    if (!std::isfinite(x))
      throw std::invalid_argument("tetfront predicate: non-finite coordinate");
}

template <std::size_t N>
bool in_expansion_range(const std::array<double, N>& c, int degree) {
  const Range r = expansion_range(degree);
  for (double x : c) {
    const double a = std::fabs(x);
    if (a != 0 && (a < r.min_abs || a > r.max_abs)) return false;
  }
  return true;
}

Sign sign_of(const Expansion& e) { return static_cast<Sign>(e.sign()); }
Sign sign_of(const mpz_class& z) { return static_cast<Sign>(sgn(z)); }

// Evaluate a determinant of coordinate differences: `pairs` lists (minuend, subtrahend) indices
// into the coordinate array; the formula takes the differences in that order.
template <std::size_t N, std::size_t D, class Formula>
Sign exact_sign(const std::array<double, N>& c, const std::array<std::array<int, 2>, D>& pairs,
                int degree, Formula formula, Layer& layer) {
  require_finite(c);
  if (in_expansion_range(c, degree)) {
    try {
      std::array<Expansion, D> d;
      for (std::size_t i = 0; i < D; ++i) d[i] = Expansion::diff(c[pairs[i][0]], c[pairs[i][1]]);
      const Sign s = sign_of(formula(d));
      layer = Layer::Expansion;
      return s;
    } catch (const detail::ExpansionCapacity&) {
      // fall through to GMP
    }
  }
  const auto z = detail::to_integers(c);
  std::array<mpz_class, D> d;
  for (std::size_t i = 0; i < D; ++i) d[i] = z[pairs[i][0]] - z[pairs[i][1]];
  layer = Layer::Gmp;
  return sign_of(formula(d));
}

// Coordinate layouts: 2D points (x, y) at 2i; 3D points (x, y, z) at 3i.
constexpr std::array<std::array<int, 2>, 4> kOrient2dPairs{{{2, 0}, {3, 1}, {4, 0}, {5, 1}}};
constexpr std::array<std::array<int, 2>, 9> kOrient3dPairs{
    {{3, 0}, {4, 1}, {5, 2}, {6, 0}, {7, 1}, {8, 2}, {9, 0}, {10, 1}, {11, 2}}};
constexpr std::array<std::array<int, 2>, 6> kIncirclePairs{
    {{0, 6}, {1, 7}, {2, 6}, {3, 7}, {4, 6}, {5, 7}}};
constexpr std::array<std::array<int, 2>, 12> kInspherePairs{{{0, 12},
                                                             {1, 13},
                                                             {2, 14},
                                                             {3, 12},
                                                             {4, 13},
                                                             {5, 14},
                                                             {6, 12},
                                                             {7, 13},
                                                             {8, 14},
                                                             {9, 12},
                                                             {10, 13},
                                                             {11, 14}}};

Sign orient3d_exact_layer(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                          Layer& layer) {
  const std::array<double, 12> v{a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z};
  return exact_sign(v, kOrient3dPairs, 3, [](const auto& x) {
    return orient3d_formula(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]);
  }, layer);
}

Sign insphere_exact_layer(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                          const Point3& e, Layer& layer) {
  const std::array<double, 15> v{a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z,
                                 d.x, d.y, d.z, e.x, e.y, e.z};
  return -exact_sign(v, kInspherePairs, 5, [](const auto& x) { return insphere_formula(x); },
                     layer);
}

}  // namespace

Sign orient2d_exact(const Point2& a, const Point2& b, const Point2& c) {
  const std::array<double, 6> v{a.x, a.y, b.x, b.y, c.x, c.y};
  Layer layer;
  const Sign s = exact_sign(v, kOrient2dPairs, 2, [](const auto& x) {
    return orient2d_formula(x[0], x[1], x[2], x[3]);
  }, layer);
  detail::count(PredicateKind::Orient2d, layer);
  return s;
}

Sign orient3d_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  Layer layer;
  const Sign s = orient3d_exact_layer(a, b, c, d, layer);
  detail::count(PredicateKind::Orient3d, layer);
  return s;
}

Sign incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const std::array<double, 8> v{a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  Layer layer;
  const Sign s = exact_sign(v, kIncirclePairs, 4, [](const auto& x) {
    return incircle_formula(x[0], x[1], x[2], x[3], x[4], x[5]);
  }, layer);
  detail::count(PredicateKind::Incircle, layer);
  return s;
}

Sign insphere_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                    const Point3& e) {
  Layer layer;
  const Sign s = insphere_exact_layer(a, b, c, d, e, layer);
  detail::count(PredicateKind::Insphere, layer);
  return s;
}

Sign insphere_sos_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                        const Point3& e) {
  Layer layer;
  const Sign s = insphere_exact_layer(a, b, c, d, e, layer);
  if (s != Sign::Zero) {
    detail::count(PredicateKind::InsphereSos, layer);
    return s;
  }
  detail::count(PredicateKind::InsphereSos, Layer::Perturbation);
  // Lift each point p by eps_p; with M(eps) the matrix of rows (p - e, |p - e|^2 + eps_p - eps_e),
  //   det M(eps) = det M + sum_p eps_p * coef_p,
  // where coef_p is the cofactor of p's lift entry (the orientation of the other three with e,
  // signed by the position) and coef_e = -(sum of the four cofactors) = orient3d(a, b, c, d).
  // insphere = -sign det M(eps): the first point in perturbation order whose coefficient is not
  // zero decides.
  struct Term {
    const Point3* p;
    int which;
  };
  std::array<Term, 5> order{{{&a, 0}, {&b, 1}, {&c, 2}, {&d, 3}, {&e, 4}}};
  std::sort(order.begin(), order.end(),
            [](const Term& x, const Term& y) { return lex_less(*x.p, *y.p); });
  for (const Term& t : order) {
    Sign coef = Sign::Zero;
    switch (t.which) {
      case 0: coef = -orient3d(e, b, c, d); break;
      case 1: coef = orient3d(e, a, c, d); break;
      case 2: coef = -orient3d(e, a, b, d); break;
      case 3: coef = orient3d(e, a, b, c); break;
      default: coef = orient3d(a, b, c, d); break;
    }
    if (coef != Sign::Zero) return -coef;
  }
  return Sign::Zero;
}

}  // namespace tetfront
