// Tetrahedron measures: volume, the paper's quality q_T, dihedral angles, radius ratio.
// Floating point: these measure, they do not decide (decisions use the predicates).
#pragma once

#include <array>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// Signed volume det[b-a, c-a, d-a] / 6: positive for a positively oriented tetrahedron.
/// (Inline, as quality() and edge_cube() are: sliver removal rates millions of tets with them.)
inline double signed_volume(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  // (b - a) . ((c - a) x (d - a))
  const double ux = c.x - a.x, uy = c.y - a.y, uz = c.z - a.z;
  const double wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  const double kx = uy * wz - uz * wy, ky = uz * wx - ux * wz, kz = ux * wy - uy * wx;
  return ((b.x - a.x) * kx + (b.y - a.y) * ky + (b.z - a.z) * kz) / 6.0;
}

/// The cube of |q - p|, as quality() measures an edge (the same in either direction).
inline double edge_cube(const Point3& p, const Point3& q) {
  const double dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
  const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
  return l * l * l;
}

/// The paper's quality q_T = 36 sqrt(2) V / sum_{i<j} l_ij^3, with V the signed volume:
/// 1 for the regular tetrahedron, 0 for a flat one, negative for an inverted one.
inline double quality(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const double sum = edge_cube(a, b) + edge_cube(a, c) + edge_cube(a, d) + edge_cube(b, c) +
                     edge_cube(b, d) + edge_cube(c, d);
  if (sum == 0) return 0;
  return 36.0 * std::sqrt(2.0) * signed_volume(a, b, c, d) / sum;
}

/// quality(a, b, c, d) from its six edge cubes (edge_cube of ab, ac, ad, bc, bd, cd, in that
/// order), summed as quality() sums them: the value is quality()'s to the last bit. For
/// callers that rate many tets over a few points, such as the triangulations of an edge's ring.
inline double quality_from_cubes(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                                 const std::array<double, 6>& cubes) {
  const double sum = cubes[0] + cubes[1] + cubes[2] + cubes[3] + cubes[4] + cubes[5];
  if (sum == 0) return 0;
  return 36.0 * std::sqrt(2.0) * signed_volume(a, b, c, d) / sum;
}

/// quality(a, b, c, x) for one face abc and many points x, with the face's three edges
/// measured once: the same operations in the same order, so the value is quality()'s to the
/// last bit (a search can compare it with the q_T of existing tets). Inline, with a two-face
/// form in SSE2's lanes (at2): it is the conformity search's innermost loop.
class FaceQuality {
 public:
  FaceQuality(const Point3& a, const Point3& b, const Point3& c)
      : a_(a), ba_{b.x - a.x, b.y - a.y, b.z - a.z}, ca_{c.x - a.x, c.y - a.y, c.z - a.z},
        b_(b), c_(c), ab3_(edge_cube(a, b)), ac3_(edge_cube(a, c)), bc3_(edge_cube(b, c)) {}

  double at(const Point3& x) const {
    // In quality()'s order: ab, ac, ax, bc, bx, cx.
    return quality_from_cubes(a_, b_, c_, x,
                              {ab3_, ac3_, edge_cube(a_, x), bc3_, edge_cube(b_, x), edge_cube(c_, x)});
  }

  /// f.at(x) and g.at(x), each to its last bit: the operations of edge_cube() and
  /// quality_from_cubes(), in the same order, in two lanes (b - a and c - a kept per face).
  static void at2(const FaceQuality& f, const FaceQuality& g, const Point3& x, double& qf, double& qg) {
#if !defined(__SSE2__)
    qf = f.at(x);
    qg = g.at(x);
#else
    auto pair = [](double lo, double hi) { return _mm_set_pd(hi, lo); };
    const __m128d xx = _mm_set1_pd(x.x), xy = _mm_set1_pd(x.y), xz = _mm_set1_pd(x.z);
    auto cube2 = [&](const Point3& p, const Point3& q) {  // |x - p| and |x - q|, cubed
      const __m128d dx = _mm_sub_pd(xx, pair(p.x, q.x)), dy = _mm_sub_pd(xy, pair(p.y, q.y)),
                    dz = _mm_sub_pd(xz, pair(p.z, q.z));
      const __m128d l = _mm_sqrt_pd(
          _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz)));
      return _mm_mul_pd(_mm_mul_pd(l, l), l);
    };
    __m128d sum = _mm_add_pd(pair(f.ab3_, g.ab3_), pair(f.ac3_, g.ac3_));
    sum = _mm_add_pd(sum, cube2(f.a_, g.a_));
    sum = _mm_add_pd(sum, pair(f.bc3_, g.bc3_));
    sum = _mm_add_pd(sum, cube2(f.b_, g.b_));
    sum = _mm_add_pd(sum, cube2(f.c_, g.c_));
    const __m128d wx = _mm_sub_pd(xx, pair(f.a_.x, g.a_.x)), wy = _mm_sub_pd(xy, pair(f.a_.y, g.a_.y)),
                  wz = _mm_sub_pd(xz, pair(f.a_.z, g.a_.z));
    const __m128d ux = pair(f.ca_.x, g.ca_.x), uy = pair(f.ca_.y, g.ca_.y), uz = pair(f.ca_.z, g.ca_.z);
    const __m128d cx = _mm_sub_pd(_mm_mul_pd(uy, wz), _mm_mul_pd(uz, wy)),
                  cy = _mm_sub_pd(_mm_mul_pd(uz, wx), _mm_mul_pd(ux, wz)),
                  cz = _mm_sub_pd(_mm_mul_pd(ux, wy), _mm_mul_pd(uy, wx));
    const __m128d d = _mm_add_pd(_mm_add_pd(_mm_mul_pd(pair(f.ba_.x, g.ba_.x), cx),
                                            _mm_mul_pd(pair(f.ba_.y, g.ba_.y), cy)),
                                 _mm_mul_pd(pair(f.ba_.z, g.ba_.z), cz));
    const __m128d v = _mm_div_pd(d, _mm_set1_pd(6.0));
    const __m128d q = _mm_div_pd(_mm_mul_pd(_mm_set1_pd(36.0 * std::sqrt(2.0)), v), sum);
    // 0 where the sum is 0 (a NaN sum compares unequal and keeps its NaN, as at() does).
    const __m128d r = _mm_and_pd(_mm_cmpneq_pd(sum, _mm_setzero_pd()), q);
    qf = _mm_cvtsd_f64(r);
    qg = _mm_cvtsd_f64(_mm_unpackhi_pd(r, r));
#endif
  }

 private:
  Point3 a_, ba_, ca_, b_, c_;  ///< a corner, the edges from it, the other corners
  double ab3_, ac3_, bc3_;      ///< the cubes of the face's edge lengths
};

/// q_T with its sign decided exactly (orient3d): the magnitude is quality()'s, the sign is
/// the true orientation's, and a flat tetrahedron gives exactly 0. For reports of a mesh, where
/// a valid flat sliver must not show as inverted because its volume rounded below zero.
double quality_exact_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// The six interior dihedral angles in radians, at the edges ab, ac, ad, bc, bd, cd.
/// A degenerate tetrahedron gives angles of 0 or pi at its flat edges.
std::array<double, 6> dihedral_angles(const Point3& a, const Point3& b, const Point3& c,
                                      const Point3& d);

/// 3 r_in / r_circ: 1 for the regular tetrahedron, 0 for a degenerate one; negative when
/// inverted (the sign of the volume).
double radius_ratio(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

}  // namespace tetfront
