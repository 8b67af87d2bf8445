// The exact layers of the predicates: expansion arithmetic, then GMP integers.
//
// Each determinant is written once as a template over the number type and instantiated for
// Expansion and for mpz_class.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <gmpxx.h>

#include "expansion.hpp"
#include "integers.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

using detail::Expansion;
using detail::two_product;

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

// No adaptive layer (orient2d, incircle).
struct NoRounded {};

// Evaluate a determinant of coordinate differences: `pairs` lists (minuend, subtrahend) indices
// into the coordinate array; the formula takes the differences in that order. `rounded`, when
// given, is the adaptive layer: rounded(d, t, exact, sign) gets the rounded differences d, their
// tails t and whether all tails are zero, and returns true when it decided the determinant's sign.
template <std::size_t N, std::size_t D, class Formula, class Rounded = NoRounded>
Sign exact_sign(const std::array<double, N>& c, const std::array<std::array<int, 2>, D>& pairs,
                int degree, Formula formula, Layer& layer, Rounded rounded = {}) {
  require_finite(c);
  if (in_expansion_range(c, degree)) {
    if constexpr (!std::is_same_v<Rounded, NoRounded>) {
      std::array<double, D> d, t;
      bool exact = true;
      for (std::size_t i = 0; i < D; ++i) {
        detail::two_diff(c[pairs[i][0]], c[pairs[i][1]], d[i], t[i]);
        exact &= t[i] == 0;
      }
      int sign = 0;
      if (rounded(d, t, exact, sign)) {
        layer = Layer::Adaptive;
        return static_cast<Sign>(sign);
      }
    }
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

// ---- the adaptive layer: determinants from the rounded differences (Shewchuk's stages B
// and C, our own error bounds) ----

// A value with its first-order perturbation: the formulas evaluated on these give, in .t, the
// directional derivative (forward differentiation) of the determinant along the tails.
struct Dual {
  double v, t;
  Dual operator+(const Dual& o) const { return {v + o.v, t + o.t}; }
  Dual operator-(const Dual& o) const { return {v - o.v, t - o.t}; }
  Dual operator*(const Dual& o) const { return {v * o.v, t * o.v + v * o.t}; }
};

// Whether the expansion h (length len) is certainly farther from zero than bound: |value| >=
// |top| - (sum of the other components' magnitudes); len <= 1200 keeps the sum's rounding
// below 2^-40 relative.
bool expansion_decides(const double* h, int len, double bound) {
  if (len == 0) return false;
  double rest = 0;
  for (int i = 0; i + 1 < len; ++i) rest += std::fabs(h[i]);
  return std::fabs(h[len - 1]) * (1 - 0x1p-40) > bound + rest * (1 + 0x1p-40);
}

// Stage C's decision: the sign of det~ (an expansion of n <= 1152 components) plus the
// first-order term, when that sum is farther from zero than bound.
bool corrected_decides(const double* det, int n, double first, double bound, int& sign) {
  double corrected[1153];
  corrected[0] = 0;  // (written by expansion_sum; GCC cannot see that through the loops)
  const int nc = detail::expansion_sum(det, n, &first, first == 0 ? 0 : 1, corrected);
  if (!expansion_decides(corrected, nc, bound)) return false;
  sign = corrected[nc - 1] > 0 ? 1 : -1;
  return true;
}

// a*b exactly, as a zero-free expansion of at most 2 components (expansion_sum wants them so).
int product_expansion(double a, double b, double* h) {
  double hi, lo;
  two_product(a, b, hi, lo);
  if (hi == 0) return 0;
  if (lo == 0) {
    h[0] = hi;
    return 1;
  }
  h[0] = lo;
  h[1] = hi;
  return 2;
}

// a*b - c*d exactly, as an expansion of at most 4 components.
int two_two_diff(double a, double b, double c, double d, double* h) {
  double p[2], m[2];
  const int np = product_expansion(a, b, p), nm = product_expansion(-c, d, m);
  return detail::expansion_sum(p, np, m, nm, h);
}

// h = sum of s_i * e_i for three expansions e_i of length <= 4 (h holds 24).
int three_scaled(const double* e0, int n0, double s0, const double* e1, int n1, double s1,
                 const double* e2, int n2, double s2, double* h) {
  double t0[8], t1[8], t2[8], u[16];
  const int k0 = detail::expansion_scale(e0, n0, s0, t0);
  const int k1 = detail::expansion_scale(e1, n1, s1, t1);
  const int k2 = detail::expansion_scale(e2, n2, s2, t2);
  const int ku = detail::expansion_sum(t0, k0, t1, k1, u);
  return detail::expansion_sum(u, ku, t2, k2, h);
}

// h = sign * m * (x^2 + y^2 + z^2) for an expansion m of length <= 24 (h holds 288). Both
// factors are compressed first (24 components rarely hold more than 4 nonadjacent ones).
int lifted(double* m, int n, double x, double y, double z, double sign, double* h) {
  double sx[2], sy[2], sz[2], sxy[4], lift[6];
  const int nx = product_expansion(sign * x, x, sx), ny = product_expansion(sign * y, y, sy),
            nz = product_expansion(sign * z, z, sz);
  const int nxy = detail::expansion_sum(sx, nx, sy, ny, sxy);
  const int nl = detail::expansion_compress(lift, detail::expansion_sum(sxy, nxy, sz, nz, lift));
  n = detail::expansion_compress(m, n);
  if (nl == 0 || n == 0) return 0;
  double part[48], acc[2][288];
  int na = detail::expansion_scale(m, n, lift[0], acc[0]);
  int cur = 0;
  for (int i = 1; i < nl; ++i) {
    const int np = detail::expansion_scale(m, n, lift[i], part);
    na = detail::expansion_sum(acc[cur], na, part, np, acc[1 - cur]);
    cur = 1 - cur;
  }
  std::copy(acc[cur], acc[cur] + na, h);
  return na;
}

// The determinant of the rows (p - e, |p - e|^2), p = a..d, evaluated exactly from the rounded
// differences. Each difference a - e rounds to (a - e)(1 + delta), |delta| <= u = 2^-53, so each
// of the 72 degree-5 monomials is off by a factor 1 / prod(1 + delta_i) in [(1+u)^-5, (1-u)^-5]:
// |det - det_rounded| <= ((1-u)^-5 - 1) * P, where P is the sum of the monomials' magnitudes
// (the permanent). The exact value of det_rounded decides when it exceeds that bound, or always
// when no difference was rounded. Returns false when undecided; the caller then evaluates the
// exact differences. Requires the inputs in the expansion range of degree 5 (no underflow).
bool insphere_det_rounded(const std::array<double, 12>& d, const std::array<double, 12>& t,
                          bool exact, int& sign) {
  const double aex = d[0], aey = d[1], aez = d[2], bex = d[3], bey = d[4], bez = d[5];
  const double cex = d[6], cey = d[7], cez = d[8], dex = d[9], dey = d[10], dez = d[11];
  double ab[4], bc[4], cd[4], da[4], ac[4], bd[4];
  const int nab = two_two_diff(aex, bey, bex, aey, ab);
  const int nbc = two_two_diff(bex, cey, cex, bey, bc);
  const int ncd = two_two_diff(cex, dey, dex, cey, cd);
  const int nda = two_two_diff(dex, aey, aex, dey, da);
  const int nac = two_two_diff(aex, cey, cex, aey, ac);
  const int nbd = two_two_diff(bex, dey, dex, bey, bd);
  double abc[24], bcd[24], cda[24], dab[24];
  const int nabc = three_scaled(bc, nbc, aez, ac, nac, -bez, ab, nab, cez, abc);
  const int nbcd = three_scaled(cd, ncd, bez, bd, nbd, -cez, bc, nbc, dez, bcd);
  const int ncda = three_scaled(da, nda, cez, ac, nac, dez, cd, ncd, aez, cda);
  const int ndab = three_scaled(ab, nab, dez, bd, nbd, aez, da, nda, bez, dab);
  double t1[288], t2[288], t3[288], t4[288], s12[576], s34[576], det[1152];
  const int n1 = lifted(abc, nabc, dex, dey, dez, 1, t1);
  const int n2 = lifted(dab, ndab, cex, cey, cez, -1, t2);
  const int n3 = lifted(cda, ncda, bex, bey, bez, 1, t3);
  const int n4 = lifted(bcd, nbcd, aex, aey, aez, -1, t4);
  const int n12 = detail::expansion_sum(t1, n1, t2, n2, s12);
  const int n34 = detail::expansion_sum(t3, n3, t4, n4, s34);
  const int n = detail::expansion_sum(s12, n12, s34, n34, det);
  const int s = n == 0 ? 0 : (det[n - 1] > 0 ? 1 : -1);
  if (exact) {
    sign = s;
    return true;
  }
  // The permanent in floating point: positive terms only, each rounding relative <= u, 8 deep.
  auto perm2 = [](double p, double q, double r, double t) {
    return std::fabs(p * q) + std::fabs(r * t);
  };
  const double pab = perm2(aex, bey, bex, aey), pbc = perm2(bex, cey, cex, bey);
  const double pcd = perm2(cex, dey, dex, cey), pda = perm2(dex, aey, aex, dey);
  const double pac = perm2(aex, cey, cex, aey), pbd = perm2(bex, dey, dex, bey);
  const double pabc = std::fabs(aez) * pbc + std::fabs(bez) * pac + std::fabs(cez) * pab;
  const double pbcd = std::fabs(bez) * pcd + std::fabs(cez) * pbd + std::fabs(dez) * pbc;
  const double pcda = std::fabs(cez) * pda + std::fabs(dez) * pac + std::fabs(aez) * pcd;
  const double pdab = std::fabs(dez) * pab + std::fabs(aez) * pbd + std::fabs(bez) * pda;
  auto lift = [](double x, double y, double z) { return x * x + y * y + z * z; };
  const double permanent = lift(dex, dey, dez) * pabc + lift(cex, cey, cez) * pdab +
                           lift(bex, bey, bez) * pcda + lift(aex, aey, aez) * pbcd;
  // Both bounds below assume no rounding underflows; far below any mesh's scale, leave it to
  // the exact layers.
  if (!(permanent >= 0x1p-900)) return false;
  // Stage B: ((1-u)^-5 - 1) < 5.0001 u; the permanent's own rounding (<= 11 u relative) and
  // that of this bound are covered by rounding the factor up to 6 u.
  if (expansion_decides(det, n, 6 * 0x1p-53 * permanent)) {
    sign = s;
    return true;
  }
  // Stage C: the first-order effect of the tails t = d - d~, |t_i| <= u |d~_i|. Each monomial
  // prod (d~_i + t_i) = prod d~_i + sum_i t_i prod_{k != i} d~_k + r, |r| <= 10.001 u^2 |m~|.
  // The first-order sum L is the formula's derivative in the direction t, evaluated in floating
  // point by forward differentiation: 11 operations deep, so off by <= 11.001 u times the same
  // sum in magnitudes, which is <= 5 u P. In all |det - (det~ + L_fp)| <= 65.02 u^2 P; the
  // factor 80 covers the permanent's rounding.
  std::array<Dual, 12> dual;
  for (int i = 0; i < 12; ++i) dual[i] = {d[i], t[i]};
  return corrected_decides(det, n, insphere_formula(dual).t,
                           80 * 0x1p-106 * permanent + 0x1p-1060, sign);
}

// det[b - a, c - a, d - a] from the rounded differences, the same way as insphere's: exact when
// no difference was rounded; else each of the 6 degree-3 monomials is off by a factor in
// [(1+u)^-3, (1-u)^-3], so |det - det~| <= 3.0001 u P (bound 4 u P with the permanent's
// rounding); else with the first-order tail terms, 7 operations deep: |det - (det~ + L_fp)| <=
// (7.001 * 3 + 3.001) u^2 P, bound 32 u^2 P. False when undecided.
bool orient3d_det_rounded(const std::array<double, 9>& d, const std::array<double, 9>& t,
                          bool exact, int& sign) {
  const double bax = d[0], bay = d[1], baz = d[2], cax = d[3], cay = d[4], caz = d[5];
  const double dax = d[6], day = d[7], daz = d[8];
  double m1[4], m2[4], m3[4], det[24];
  const int n1 = two_two_diff(cay, daz, caz, day, m1);
  const int n2 = two_two_diff(day, baz, daz, bay, m2);
  const int n3 = two_two_diff(bay, caz, baz, cay, m3);
  const int n = three_scaled(m1, n1, bax, m2, n2, cax, m3, n3, dax, det);
  const int s = n == 0 ? 0 : (det[n - 1] > 0 ? 1 : -1);
  if (exact) {
    sign = s;
    return true;
  }
  const double permanent =
      std::fabs(bax) * (std::fabs(cay * daz) + std::fabs(caz * day)) +
      std::fabs(cax) * (std::fabs(day * baz) + std::fabs(daz * bay)) +
      std::fabs(dax) * (std::fabs(bay * caz) + std::fabs(baz * cay));
  if (!(permanent >= 0x1p-900)) return false;
  if (expansion_decides(det, n, 4 * 0x1p-53 * permanent)) {
    sign = s;
    return true;
  }
  std::array<Dual, 9> dual;
  for (int i = 0; i < 9; ++i) dual[i] = {d[i], t[i]};
  const double first = orient3d_formula(dual[0], dual[1], dual[2], dual[3], dual[4], dual[5],
                                        dual[6], dual[7], dual[8]).t;
  return corrected_decides(det, n, first, 32 * 0x1p-106 * permanent + 0x1p-1060, sign);
}

Sign orient3d_exact_layer(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                          Layer& layer) {
  const std::array<double, 12> v{a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z};
  return exact_sign(v, kOrient3dPairs, 3, [](const auto& x) {
    return orient3d_formula(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]);
  }, layer, orient3d_det_rounded);
}

Sign insphere_exact_layer(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                          const Point3& e, Layer& layer) {
  const std::array<double, 15> v{a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z,
                                 d.x, d.y, d.z, e.x, e.y, e.z};
  return -exact_sign(v, kInspherePairs, 5, [](const auto& x) { return insphere_formula(x); },
                     layer, insphere_det_rounded);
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
