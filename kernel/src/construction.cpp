// Exact constructions in GMP rationals, rounded once through MPFR.

#include "tetfront/kernel/construction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <gmpxx.h>
#include <mpfr.h>

#include "integers.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

/// RAII for an mpfr_t of a given precision.
struct Mpfr {
  mpfr_t v;
  explicit Mpfr(mpfr_prec_t prec) { mpfr_init2(v, prec); }
  ~Mpfr() { mpfr_clear(v); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
};

/// The double nearest to q * 2^e2 (ties to even), subnormal results included.
/// Requires the result not to overflow.
double round_to_double(const mpq_class& q, long e2) {
  if (sgn(q) == 0) return 0.0;
  // The exact binary exponent: truncation never changes it.
  Mpfr probe(53);
  mpfr_set_q(probe.v, q.get_mpq_t(), MPFR_RNDZ);
  mpfr_mul_2si(probe.v, probe.v, e2, MPFR_RNDZ);
  const long ex = mpfr_get_exp(probe.v);  // |value| in [2^(ex-1), 2^ex)
  // Significant bits available down to the smallest subnormal 2^-1074.
  const long bits = std::min<long>(53, ex + 1074);
  if (bits <= 0) {
    // |value| < 2^-1074: 0 or the smallest subnormal, whichever is nearer (a tie goes to 0).
    // Compare |q| 2^(e2 + 1075) with 1, i.e. |value| with 2^-1075.
    mpq_class lhs = abs(q);
    mpq_class rhs = 1;
    const long shift = e2 + 1075;
    mpz_class& grow = shift >= 0 ? lhs.get_num() : rhs.get_num();
    mpz_mul_2exp(grow.get_mpz_t(), grow.get_mpz_t(), static_cast<mp_bitcnt_t>(shift >= 0 ? shift : -shift));
    lhs.canonicalize();
    rhs.canonicalize();
    const double tiny = sgn(q) > 0 ? 0x1p-1074 : -0x1p-1074;
    return cmp(lhs, rhs) > 0 ? tiny : (sgn(q) > 0 ? 0.0 : -0.0);
  }
  Mpfr r(bits);
  mpfr_set_q(r.v, q.get_mpq_t(), MPFR_RNDN);
  mpfr_mul_2si(r.v, r.v, e2, MPFR_RNDN);  // exact: a power of two
  return mpfr_get_d(r.v, MPFR_RNDN);      // exact: representable by construction
}

}  // namespace

Point3 segment_plane_intersection(const Point3& p, const Point3& q, const Point3& a,
                                  const Point3& b, const Point3& c) {
  const std::array<double, 15> v{a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z,
                                 p.x, p.y, p.z, q.x, q.y, q.z};
  for (double x : v)
    if (!std::isfinite(x))
      throw std::invalid_argument("segment_plane_intersection: non-finite coordinate");
  const Sign sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
  if (sp == Sign::Zero && sq == Sign::Zero)
    throw std::invalid_argument("segment_plane_intersection: the segment lies in the plane");
  if (sp == sq)
    throw std::invalid_argument("segment_plane_intersection: the segment does not reach the plane");
  if (sp == Sign::Zero) return p;
  if (sq == Sign::Zero) return q;

  // Coordinates as integers times 2^E; D(x) = det[b-a, c-a, x-a] in units of 2^(3E).
  const int e = detail::common_exponent(v);
  const auto z = detail::to_integers(v);
  const mpz_class bax = z[3] - z[0], bay = z[4] - z[1], baz = z[5] - z[2];
  const mpz_class cax = z[6] - z[0], cay = z[7] - z[1], caz = z[8] - z[2];
  const mpz_class nx = bay * caz - baz * cay, ny = baz * cax - bax * caz,
                  nz = bax * cay - bay * cax;
  const mpz_class dp = nx * (z[9] - z[0]) + ny * (z[10] - z[1]) + nz * (z[11] - z[2]);
  const mpz_class dq = nx * (z[12] - z[0]) + ny * (z[13] - z[1]) + nz * (z[14] - z[2]);
  // X = p + dp/(dp - dq) (q - p) = (dp q - dq p) / (dp - dq).
  const mpz_class den = dp - dq;
  Point3 out{};
  double* o[3] = {&out.x, &out.y, &out.z};
  for (int k = 0; k < 3; ++k) {
    mpq_class x(mpz_class(dp * z[12 + k] - dq * z[9 + k]), den);
    x.canonicalize();
    *o[k] = round_to_double(x, e);
  }
  return out;
}

}  // namespace tetfront
