// Exact geometric predicates on double coordinates.
//
// Every predicate is layered:
//   1. a semi-static floating-point filter: the determinant in doubles, compared with an error
//      bound eps = C * (product of the per-axis maxima of |coordinate differences|). C is derived
//      below from the unit roundoff, not tuned; guards send inputs whose maxima could underflow or
//      overflow to the exact layers;
//   2. exact evaluation in floating-point expansion arithmetic (kernel/src/expansion.hpp) for
//      inputs whose magnitudes keep every expansion product exact;
//   3. exact evaluation in GMP integers (coordinates scaled to a common power of two) otherwise.
// insphere_sos adds a fourth layer, symbolic perturbation, for cospherical inputs.
//
// Conventions (identical to CGAL's):
//   orient2d(a, b, c)        > 0  iff  a, b, c turn counterclockwise
//   orient3d(a, b, c, d)     > 0  iff  det[b-a, c-a, d-a] > 0 (positively oriented tetrahedron)
//   incircle(a, b, c, d)     > 0  iff  d inside the circle through a, b, c, counterclockwise
//   insphere(a, b, c, d, e)  > 0  iff  e inside the sphere through a, b, c, d, positively oriented
//
// Inputs must be finite; the exact layers throw std::invalid_argument on NaN or infinity.
#pragma once

#include <cmath>

#include "tetfront/kernel/stats.hpp"
#include "tetfront/kernel/types.hpp"

namespace tetfront {

namespace filter {

// Error analysis (docs/kernel.md has the long form). With u = 2^-53 and gamma_n = n u/(1 - n u),
// a floating-point expression whose exact value is a signed sum of monomials t_i, where each t_i
// passes through at most n roundings, is computed with |error| <= gamma_n * sum |t_i|.
// Each monomial is a product of coordinate differences; |exact diff| <= |computed diff|/(1-u),
// so with m computed per-axis maxima a degree-d monomial is at most prod(m)/(1-u)^d. Evaluating
// eps itself costs k more roundings, paid by a further 1/(1-u)^k. The slack (1 + 64u) covers the
// rounding of these constant expressions and the underflow terms that the guards keep below u*eps.
constexpr double u = 0x1p-53;
constexpr double gamma(int n) { return n * u / (1 - n * u); }
constexpr double inv_one_minus_u_pow(int k) {
  double r = 1;
  for (int i = 0; i < k; ++i) r /= (1 - u);
  return r;
}
constexpr double slack = 1 + 64 * u;

// orient2d: 2 monomials, 4 roundings each (2 diffs, product, subtraction); degree 2, eps in 2 ops.
constexpr double orient2d_c = 2 * gamma(4) * inv_one_minus_u_pow(2 + 2) * slack;
// orient3d: 6 monomials, 8 roundings (3 diffs, 2 products, minor, sum of three); degree 3, eps 3.
constexpr double orient3d_c = 6 * gamma(8) * inv_one_minus_u_pow(3 + 3) * slack;
// incircle: 12 monomials each <= mx*my*mall^2, 11 roundings; degree 4, eps in 4 ops.
constexpr double incircle_c = 12 * gamma(11) * inv_one_minus_u_pow(4 + 4) * slack;
// insphere: 72 monomials each <= mx*my*mz*mall^2, 16 roundings; degree 5, eps in 5 ops.
constexpr double insphere_c = 72 * gamma(16) * inv_one_minus_u_pow(5 + 5) * slack;

// Guards on the per-axis maxima. Lower: C * lo^d stays above 2^-1074 / u so eps is a normal
// number and each underflowed product (absolute error <= 2^-1075) stays below u * eps. Upper:
// (number of monomials) * hi^d stays below 2^1023, so nothing overflows.
constexpr double orient2d_lo = 0x1p-480, orient2d_hi = 0x1p500;
constexpr double orient3d_lo = 0x1p-320, orient3d_hi = 0x1p330;
constexpr double incircle_lo = 0x1p-240, incircle_hi = 0x1p250;
constexpr double insphere_lo = 0x1p-190, insphere_hi = 0x1p200;

/// The result of a filter: a certain sign, or "uncertain" (the exact value may be anything in
/// [det - eps, det + eps], or the guards refused the input).
enum class Filtered : signed char { Negative = -1, Zero = 0, Positive = 1, Uncertain = 2 };

inline Filtered classify(double det, double eps) {
  if (det > eps) return Filtered::Positive;
  if (det < -eps) return Filtered::Negative;
  return Filtered::Uncertain;
}

// Plain comparisons, not std::fmax: without -ffast-math GCC calls the library's fmax. A NaN may
// be dropped from a maximum here, but it reaches det, which then fails both comparisons in
// classify(), so NaN input always goes to the exact layers (which reject it).
inline double max2(double a, double b) { return a > b ? a : b; }
inline double max3(double a, double b, double c) { return max2(max2(a, b), c); }
inline double max4(double a, double b, double c, double d) { return max2(max2(a, b), max2(c, d)); }

// Each filter returns Zero only when the determinant is exactly zero, Uncertain when the exact
// layers must decide. A determinant of the coordinate differences is exactly zero, whatever
// their values, when its pattern of zero entries leaves no term of its expansion nonzero: a
// column of zeros (an axis with all differences zero), or, for orient2d and orient3d, rows of
// zeros within too few columns (a point equal to the first; two difference vectors along the
// same coordinate axis, i.e. three points on a line parallel to it, as on the edges of a box).
// The zero entries are exact: a rounded difference is zero only when the coordinates are
// equal. The rows' pattern is looked at only where the bound alone leaves the sign uncertain.

/// The nonzero entries of a difference vector, one bit per axis.
inline unsigned nonzero_axes(double x, double y, double z) {
  return static_cast<unsigned>(x != 0) | static_cast<unsigned>(y != 0) << 1 |
         static_cast<unsigned>(z != 0) << 2;
}
/// Whether a 3 x 3 determinant with rows' nonzero axes r0, r1, r2 is zero by its pattern: no
/// permutation picks a nonzero entry in every row (Hall: some set of rows has its nonzeros in
/// fewer columns than rows).
inline bool singular_pattern(unsigned r0, unsigned r1, unsigned r2) {
  auto two = [](unsigned m) { return (m & (m - 1)) != 0; };
  return r0 == 0 || r1 == 0 || r2 == 0 || !two(r0 | r1) || !two(r0 | r2) || !two(r1 | r2) ||
         (r0 | r1 | r2) != 7;
}

inline Filtered orient2d(const Point2& a, const Point2& b, const Point2& c) {
  const double bax = b.x - a.x, bay = b.y - a.y;
  const double cax = c.x - a.x, cay = c.y - a.y;
  const double det = bax * cay - bay * cax;
  const double mx = max2(std::fabs(bax), std::fabs(cax));
  const double my = max2(std::fabs(bay), std::fabs(cay));
  const double lo = mx < my ? mx : my, hi = mx < my ? my : mx;
  Filtered f;
  if (!(lo >= orient2d_lo && hi <= orient2d_hi)) {
    if (lo == 0) return Filtered::Zero;
    f = Filtered::Uncertain;
  } else {
    f = classify(det, orient2d_c * mx * my);
  }
  if (f == Filtered::Uncertain && ((bax == 0 && bay == 0) || (cax == 0 && cay == 0)))
    return Filtered::Zero;  // b or c equal to a
  return f;
}

/// orient3d's guards and bound, given det and the per-axis maxima of the differences.
inline Filtered classify_orient3d(double det, double mx, double my, double mz) {
  double lo = mx, hi = mx;
  if (my < lo) lo = my;
  if (mz < lo) lo = mz;
  if (my > hi) hi = my;
  if (mz > hi) hi = mz;
  if (!(lo >= orient3d_lo && hi <= orient3d_hi)) {
    if (lo == 0) return Filtered::Zero;
    return Filtered::Uncertain;
  }
  return classify(det, orient3d_c * mx * my * mz);
}

inline Filtered orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const double bax = b.x - a.x, bay = b.y - a.y, baz = b.z - a.z;
  const double cax = c.x - a.x, cay = c.y - a.y, caz = c.z - a.z;
  const double dax = d.x - a.x, day = d.y - a.y, daz = d.z - a.z;
  const double det = bax * (cay * daz - caz * day) + cax * (day * baz - daz * bay) +
                     dax * (bay * caz - baz * cay);
  const double mx = max3(std::fabs(bax), std::fabs(cax), std::fabs(dax));
  const double my = max3(std::fabs(bay), std::fabs(cay), std::fabs(day));
  const double mz = max3(std::fabs(baz), std::fabs(caz), std::fabs(daz));
  const Filtered f = classify_orient3d(det, mx, my, mz);
  if (f == Filtered::Uncertain &&
      singular_pattern(nonzero_axes(bax, bay, baz), nonzero_axes(cax, cay, caz), nonzero_axes(dax, day, daz)))
    return Filtered::Zero;
  return f;
}

/// orient3d(p, q, r, .) with the part that does not depend on the fourth point computed once:
/// the differences u = q - p, v = r - p, the minors of u and v, and their per-axis maxima.
/// orient3d(plane, x) is then det(u, v, x - p) = (x - p) . (u x v), the same monomials as above,
/// each through the same 8 roundings (3 differences, a product, the minor, the product with
/// the difference of x, the sum of three), and with the same per-axis maxima: the bound
/// orient3d_c * mx * my * mz and the guards hold as they are. (The value may differ from
/// orient3d(p, q, r, x)'s in the last bits, so an uncertain answer of one may be certain in the
/// other; a certain answer of either is the true sign.)
struct Plane {
  Point3 p;
  double nx, ny, nz;  ///< the minors: u x v as computed
  double mx, my, mz;  ///< max(|u_axis|, |v_axis|)
  unsigned nu, nv;    ///< nonzero_axes of u and of v
};

inline Plane plane(const Point3& p, const Point3& q, const Point3& r) {
  const double ux = q.x - p.x, uy = q.y - p.y, uz = q.z - p.z;
  const double vx = r.x - p.x, vy = r.y - p.y, vz = r.z - p.z;
  return {p,
          uy * vz - uz * vy,
          uz * vx - ux * vz,
          ux * vy - uy * vx,
          max2(std::fabs(ux), std::fabs(vx)),
          max2(std::fabs(uy), std::fabs(vy)),
          max2(std::fabs(uz), std::fabs(vz)),
          nonzero_axes(ux, uy, uz),
          nonzero_axes(vx, vy, vz)};
}

inline Filtered orient3d(const Plane& s, const Point3& x) {
  const double wx = x.x - s.p.x, wy = x.y - s.p.y, wz = x.z - s.p.z;
  const double det = wx * s.nx + wy * s.ny + wz * s.nz;
  const double mx = max2(s.mx, std::fabs(wx));
  const double my = max2(s.my, std::fabs(wy));
  const double mz = max2(s.mz, std::fabs(wz));
  const Filtered f = classify_orient3d(det, mx, my, mz);
  if (f == Filtered::Uncertain && singular_pattern(s.nu, s.nv, nonzero_axes(wx, wy, wz)))
    return Filtered::Zero;
  return f;
}

inline Filtered incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
                     clift * (adx * bdy - bdx * ady);
  const double mx = max3(std::fabs(adx), std::fabs(bdx), std::fabs(cdx));
  const double my = max3(std::fabs(ady), std::fabs(bdy), std::fabs(cdy));
  const double lo = mx < my ? mx : my, hi = mx < my ? my : mx;
  if (!(lo >= incircle_lo && hi <= incircle_hi)) {
    if (lo == 0) return Filtered::Zero;
    return Filtered::Uncertain;
  }
  return classify(det, incircle_c * mx * my * hi * hi);
}

// The determinant of the rows (p - e, |p - e|^2), p = a, b, c, d. Its sign is the opposite of
// insphere()'s (the rows' orientation is det[a-e, b-e, c-e]-based, which is -orient3d(a,b,c,d)
// for the same tetrahedron), so insphere returns the negated classification.
inline Filtered insphere_det(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                             const Point3& e) {
  const double aex = a.x - e.x, aey = a.y - e.y, aez = a.z - e.z;
  const double bex = b.x - e.x, bey = b.y - e.y, bez = b.z - e.z;
  const double cex = c.x - e.x, cey = c.y - e.y, cez = c.z - e.z;
  const double dex = d.x - e.x, dey = d.y - e.y, dez = d.z - e.z;
  const double ab = aex * bey - bex * aey, bc = bex * cey - cex * bey;
  const double cd = cex * dey - dex * cey, da = dex * aey - aex * dey;
  const double ac = aex * cey - cex * aey, bd = bex * dey - dex * bey;
  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;
  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;
  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
  const double mx = max4(std::fabs(aex), std::fabs(bex), std::fabs(cex), std::fabs(dex));
  const double my = max4(std::fabs(aey), std::fabs(bey), std::fabs(cey), std::fabs(dey));
  const double mz = max4(std::fabs(aez), std::fabs(bez), std::fabs(cez), std::fabs(dez));
  double lo = mx, hi = mx;
  if (my < lo) lo = my;
  if (mz < lo) lo = mz;
  if (my > hi) hi = my;
  if (mz > hi) hi = mz;
  if (!(lo >= insphere_lo && hi <= insphere_hi)) {
    if (lo == 0) return Filtered::Zero;
    return Filtered::Uncertain;
  }
  return classify(det, insphere_c * mx * my * mz * hi * hi);
}

inline Filtered negate(Filtered f) {
  return f == Filtered::Uncertain ? f : static_cast<Filtered>(-static_cast<int>(f));
}

inline Filtered insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                         const Point3& e) {
  return negate(insphere_det(a, b, c, d, e));
}

}  // namespace filter

// The exact layers (kernel/src/predicates.cpp): they count their own decisions.
Sign orient2d_exact(const Point2& a, const Point2& b, const Point2& c);
Sign orient3d_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d);
Sign incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
Sign insphere_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                    const Point3& e);
/// The exact and perturbation layers of insphere_sos.
Sign insphere_sos_exact(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                        const Point3& e);

namespace detail {
inline bool decided(filter::Filtered f, PredicateKind k, Sign& out) {
  if (f == filter::Filtered::Uncertain) return false;
  count(k, Layer::Filter);
  out = static_cast<Sign>(static_cast<int>(f));
  return true;
}
}  // namespace detail

inline Sign orient2d(const Point2& a, const Point2& b, const Point2& c) {
  Sign s;
  if (detail::decided(filter::orient2d(a, b, c), PredicateKind::Orient2d, s)) return s;
  return orient2d_exact(a, b, c);
}

inline Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  Sign s;
  if (detail::decided(filter::orient3d(a, b, c, d), PredicateKind::Orient3d, s)) return s;
  return orient3d_exact(a, b, c, d);
}

inline Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  Sign s;
  if (detail::decided(filter::incircle(a, b, c, d), PredicateKind::Incircle, s)) return s;
  return incircle_exact(a, b, c, d);
}

inline Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                     const Point3& e) {
  Sign s;
  if (detail::decided(filter::insphere(a, b, c, d, e), PredicateKind::Insphere, s)) return s;
  return insphere_exact(a, b, c, d, e);
}

/// insphere with symbolic perturbation: never Zero for distinct points when a, b, c, d are not
/// coplanar. Each point p is lifted to |p|^2 + eps^(r(p)), r the rank of p in lexicographic
/// (x, y, z) order (the smallest point gets the largest perturbation), so cospherical inputs
/// get a consistent, order-independent answer. When the exact sign is not zero it is returned.
/// Precondition: the five points are pairwise distinct.
inline Sign insphere_sos(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                         const Point3& e) {
  const filter::Filtered f = filter::insphere(a, b, c, d, e);
  if (f == filter::Filtered::Positive || f == filter::Filtered::Negative) {
    detail::count(PredicateKind::InsphereSos, Layer::Filter);
    return static_cast<Sign>(static_cast<int>(f));
  }
  return insphere_sos_exact(a, b, c, d, e);
}

}  // namespace tetfront
