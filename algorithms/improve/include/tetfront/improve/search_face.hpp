// The sliver-removal search's objective: the quality q_T of a tet (a, b, c, y) over one face abc
// and many points y, the face's part computed once, and two faces at a time in SSE2's lanes.
// Inline: it is the search's innermost loop.
#pragma once

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// A face abc for search_quality: a corner, the normal (b - a) x (c - a), the sum of the cubes
/// of its edges.
struct SearchFace {
  Point3 a, b, c, n;
  double cubes;
};

/// The distance of p and q (also the search's first steps in improve.cpp).
inline double search_dist(const Point3& p, const Point3& q) {
  return std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
}

inline SearchFace make_search_face(const Point3& a, const Point3& b, const Point3& c) {
  const Point3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
  const double lab = search_dist(a, b), lbc = search_dist(b, c), lca = search_dist(c, a);
  return {a, b, c, {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x},
          lab * lab * lab + lbc * lbc * lbc + lca * lca * lca};
}

/// The quality of (a, b, c, y): 36 sqrt 2 V / sum l^3 as quality() has it up to rounding (the
/// face's own edges summed first, so not to its last bit), 0 where the sum is not positive.
inline double search_quality(const SearchFace& f, const Point3& y) {
  const double la = search_dist(f.a, y), lb = search_dist(f.b, y), lc = search_dist(f.c, y);
  const double sum = f.cubes + la * la * la + lb * lb * lb + lc * lc * lc;
  const double six_v = f.n.x * (y.x - f.a.x) + f.n.y * (y.y - f.a.y) + f.n.z * (y.z - f.a.z);
  return sum > 0 ? 6.0 * std::sqrt(2.0) * six_v / sum : 0.0;
}

/// search_quality for two faces at once, in SSE2's two lanes: the same operations in the same
/// order, each correctly rounded, so each value is search_quality's to the last bit (a test
/// holds them to it: a compiler that fused a multiply and an add in one of them would not).
inline void search_quality2(const SearchFace& f, const SearchFace& g, const Point3& y, double& qf,
                            double& qg) {
#if !defined(__SSE2__)
  qf = search_quality(f, y);
  qg = search_quality(g, y);
#else
  auto pair = [](double lo, double hi) { return _mm_set_pd(hi, lo); };
  const __m128d yx = _mm_set1_pd(y.x), yy = _mm_set1_pd(y.y), yz = _mm_set1_pd(y.z);
  auto len = [&](__m128d px, __m128d py, __m128d pz) {
    const __m128d dx = _mm_sub_pd(px, yx), dy = _mm_sub_pd(py, yy), dz = _mm_sub_pd(pz, yz);
    const __m128d s =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
    const __m128d l = _mm_sqrt_pd(s);
    return _mm_mul_pd(_mm_mul_pd(l, l), l);
  };
  const __m128d ax = pair(f.a.x, g.a.x), ay = pair(f.a.y, g.a.y), az = pair(f.a.z, g.a.z);
  const __m128d la3 = len(ax, ay, az);
  const __m128d lb3 = len(pair(f.b.x, g.b.x), pair(f.b.y, g.b.y), pair(f.b.z, g.b.z));
  const __m128d lc3 = len(pair(f.c.x, g.c.x), pair(f.c.y, g.c.y), pair(f.c.z, g.c.z));
  const __m128d sum = _mm_add_pd(_mm_add_pd(_mm_add_pd(pair(f.cubes, g.cubes), la3), lb3), lc3);
  const __m128d six_v =
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(pair(f.n.x, g.n.x), _mm_sub_pd(yx, ax)),
                            _mm_mul_pd(pair(f.n.y, g.n.y), _mm_sub_pd(yy, ay))),
                 _mm_mul_pd(pair(f.n.z, g.n.z), _mm_sub_pd(yz, az)));
  const __m128d q = _mm_div_pd(_mm_mul_pd(_mm_set1_pd(6.0 * std::sqrt(2.0)), six_v), sum);
  const __m128d r = _mm_and_pd(_mm_cmpgt_pd(sum, _mm_setzero_pd()), q);
  qf = _mm_cvtsd_f64(r);
  qg = _mm_cvtsd_f64(_mm_unpackhi_pd(r, r));
#endif
}

}  // namespace tetfront
