// The geometric half of check_surface (private to surface_check.cpp):
//   - self-intersections: candidate pairs from CGAL's box intersection, each decided by the
//     kernel's exact, shared-vertex-aware triangle_triangle_conflict;
//   - the sign of the enclosed volume: a floating-point sum with an error bound derived like the
//     predicates' filters, and an exact rational sum when that bound cannot decide the sign.
#pragma once

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

#include "tetfront/kernel/construction.hpp"
#include "tetfront/kernel/intersection.hpp"
#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront::surface_check_detail {

// ---------------------------------------------------------------------------------------------
// Self-intersections.

/// A triangle's bounding box whose CGAL id is the triangle index. CGAL's ID_EXPLICIT would
/// number boxes from a process-wide counter; the index keeps the run free of shared state and
/// lets the callback recover the triangle without a lookup.
class TriangleBox
    : public CGAL::Box_intersection_d::Box_d<double, 3, CGAL::Box_intersection_d::ID_NONE> {
 public:
  using Base = CGAL::Box_intersection_d::Box_d<double, 3, CGAL::Box_intersection_d::ID_NONE>;
  using ID = std::size_t;
  TriangleBox(const CGAL::Bbox_3& b, std::uint32_t triangle) : Base(b), triangle_(triangle) {}
  ID id() const { return triangle_; }
  std::uint32_t triangle() const { return triangle_; }

 private:
  std::uint32_t triangle_;
};

struct TrianglePair {
  std::uint32_t first, second;  ///< first < second
  friend constexpr auto operator<=>(const TrianglePair&, const TrianglePair&) = default;
};

struct SelfIntersections {
  std::size_t count = 0;               ///< every conflicting pair
  std::vector<TrianglePair> smallest;  ///< the lexicographically smallest `cap` pairs, sorted
};

inline Vertex vertex_of(const TriangleSoup& s, VertexId v) { return {s.point(v), v.value}; }

/// The projection of p along `axis` (0: onto (y, z), 1: onto (z, x), 2: onto (x, y)).
inline Point2 drop_axis(const Point3& p, int axis) {
  return axis == 0 ? Point2{p.y, p.z} : axis == 1 ? Point2{p.z, p.x} : Point2{p.x, p.y};
}

/// Some edge line of x separates y from x: every vertex of y is strictly on the far side of
/// the line or is an end of that edge (a shared vertex). Then x and y meet at most in shared
/// vertices, so they do not conflict. Points are projected, already, to a plane in which x is
/// not degenerate.
inline bool edge_line_separates(const std::array<Point2, 3>& x, const std::array<VertexId, 3>& xv,
                                const std::array<Point2, 3>& y, const std::array<VertexId, 3>& yv) {
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const Sign own = orient2d(x[k], x[k1], x[k2]);  // x's side of the line
    bool separates = true;
    for (int j = 0; j < 3 && separates; ++j)
      separates = yv[j] == xv[k] || yv[j] == xv[k1] || orient2d(x[k], x[k1], y[j]) == -own;
    if (separates) return true;
  }
  return false;
}

/// An exact early "no conflict" for two coplanar triangles that share at most one vertex: on a
/// flat face of a fine surface (a CAD face, a refined box) most candidate pairs are such
/// neighbours. The kernel's triangle test takes them through up to six coplanar segment-triangle
/// tests (about 1 us a pair, most of the time on a 10^6-triangle box); two coplanar triangles
/// with disjoint interiors are separated by a line through an edge of one of them (the
/// separating axis theorem for convex polygons), which costs at most 18 orient2d here. Pairs
/// that touch, or are separated only weakly (a vertex of one on the other's edge line), are
/// left to the kernel. True only when the pair certainly does not conflict; false means "ask
/// the kernel"; SurfaceCheck.SelfIntersectionsMatchBruteForce checks the two agree.
inline bool coplanar_and_separated(const TriangleSoup& s, const std::array<VertexId, 3>& p,
                                   const std::array<VertexId, 3>& q) {
  int shared = 0;
  for (const VertexId a : p)
    for (const VertexId b : q) shared += a == b;
  if (shared >= 2) return false;  // the kernel's shared-edge test is one or two predicates
  const Point3 &a0 = s.point(p[0]), &a1 = s.point(p[1]), &a2 = s.point(p[2]);
  for (const VertexId b : q)
    if (b != p[0] && b != p[1] && b != p[2] && orient3d(a0, a1, a2, s.point(b)) != Sign::Zero)
      return false;
  // In the common plane; project along an axis that keeps p non-degenerate, which is then
  // one-to-one on the plane, so separation in the projection is separation in space.
  for (const int axis : {2, 0, 1}) {
    const std::array<Point2, 3> x{drop_axis(a0, axis), drop_axis(a1, axis), drop_axis(a2, axis)};
    if (orient2d(x[0], x[1], x[2]) == Sign::Zero) continue;
    const std::array<Point2, 3> y{drop_axis(s.point(q[0]), axis), drop_axis(s.point(q[1]), axis),
                                  drop_axis(s.point(q[2]), axis)};
    return edge_line_separates(x, p, y, q) || edge_line_separates(y, q, x, p);
  }
  return false;  // unreachable for a non-degenerate p
}

/// The conflicting pairs among `candidates` (valid, finite, non-degenerate triangles). Only the
/// smallest `cap` pairs are kept, so the report does not depend on the order in which CGAL
/// enumerates boxes, and memory stays bounded however badly a surface overlaps itself.
inline SelfIntersections find_self_intersections(const TriangleSoup& s,
                                                 const std::vector<std::uint32_t>& candidates,
                                                 std::size_t cap) {
  std::vector<TriangleBox> boxes;
  boxes.reserve(candidates.size());
  for (const std::uint32_t t : candidates) {
    const auto& v = s.triangles[t].v;
    const Point3 &a = s.point(v[0]), &b = s.point(v[1]), &c = s.point(v[2]);
    // Min and max of doubles are exact, so the boxes contain the triangles.
    boxes.emplace_back(CGAL::Bbox_3(std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}),
                                    std::min({a.z, b.z, c.z}), std::max({a.x, b.x, c.x}),
                                    std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})),
                       t);
  }

  SelfIntersections result;
  std::priority_queue<TrianglePair> kept;  // max-heap: the largest kept pair is evicted first
  auto on_boxes = [&](const TriangleBox& x, const TriangleBox& y) {
    const auto& p = s.triangles[x.triangle()].v;
    const auto& q = s.triangles[y.triangle()].v;
    // Vertex indices as ids: triangles of one surface may touch exactly in their shared
    // vertices and edges, and anywhere else is a self-intersection.
    if (coplanar_and_separated(s, p, q)) return;
    const bool conflict = triangle_triangle_conflict<Exact>(vertex_of(s, p[0]), vertex_of(s, p[1]),
                                                            vertex_of(s, p[2]), vertex_of(s, q[0]),
                                                            vertex_of(s, q[1]), vertex_of(s, q[2]));
    if (!conflict) return;
    ++result.count;
    const TrianglePair pair{std::min(x.triangle(), y.triangle()),
                            std::max(x.triangle(), y.triangle())};
    if (kept.size() < cap) {
      kept.push(pair);
    } else if (cap > 0 && pair < kept.top()) {
      kept.pop();
      kept.push(pair);
    }
  };
  // CLOSED topology: boxes that only touch are reported too, as triangles touching in a point
  // have such boxes. The complete (self) variant reports each unordered pair once. The cutoff
  // (below which CGAL scans instead of splitting) is the one CGAL's own
  // Polygon_mesh_processing::self_intersections uses: on 1.3M sphere triangles it runs the
  // boxes in a third of the time of the default 10.
  constexpr std::ptrdiff_t cutoff = 2000;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), on_boxes, cutoff,
                                CGAL::Box_intersection_d::CLOSED);

  result.smallest.reserve(kept.size());
  for (; !kept.empty(); kept.pop()) result.smallest.push_back(kept.top());
  std::reverse(result.smallest.begin(), result.smallest.end());
  return result;
}

/// A point of the intersection of two conflicting triangles, for the report: where an edge of
/// one crosses the other, constructed exactly; the mean of the two centroids when the contact
/// is coplanar (an overlap or touching within one plane).
inline Point3 intersection_witness(const TriangleSoup& s, std::uint32_t i, std::uint32_t j) {
  const auto& ti = s.triangles[i].v;
  const auto& tj = s.triangles[j].v;
  for (int side = 0; side < 2; ++side) {
    const auto& e = side == 0 ? ti : tj;  // edges of this triangle
    const auto& f = side == 0 ? tj : ti;  // against this one
    const Vertex a = vertex_of(s, f[0]), b = vertex_of(s, f[1]), c = vertex_of(s, f[2]);
    for (int k = 0; k < 3; ++k) {
      const Vertex p = vertex_of(s, e[k]), q = vertex_of(s, e[(k + 1) % 3]);
      if (!segment_triangle_conflict<Exact>(p, q, a, b, c)) continue;
      const Sign sp = orient3d(a.p, b.p, c.p, p.p), sq = orient3d(a.p, b.p, c.p, q.p);
      if (sp == Sign::Zero && sq == Sign::Zero) continue;  // coplanar: no single crossing
      return segment_plane_intersection(p.p, q.p, a.p, b.p, c.p);
    }
  }
  Point3 m{0, 0, 0};
  for (const auto* t : {&ti, &tj})
    for (const VertexId v : *t) {
      m.x += s.point(v).x / 6;
      m.y += s.point(v).y / 6;
      m.z += s.point(v).z / 6;
    }
  return m;
}

// ---------------------------------------------------------------------------------------------
// Enclosed volume.

/// One term of six times the enclosed volume, det[a - r, b - r, c - r] (= orient3d(r, a, b, c)),
/// evaluated exactly like filter::orient3d, with that filter's error bound. eps < 0 when the
/// filter's guards refuse the input (possible underflow or overflow).
struct VolumeTerm {
  double det, eps;
};

inline VolumeTerm volume_term(const Point3& r, const Point3& a, const Point3& b, const Point3& c) {
  const double bax = a.x - r.x, bay = a.y - r.y, baz = a.z - r.z;
  const double cax = b.x - r.x, cay = b.y - r.y, caz = b.z - r.z;
  const double dax = c.x - r.x, day = c.y - r.y, daz = c.z - r.z;
  const double det =
      bax * (cay * daz - caz * day) + cax * (day * baz - daz * bay) + dax * (bay * caz - baz * cay);
  const double mx = filter::max3(std::fabs(bax), std::fabs(cax), std::fabs(dax));
  const double my = filter::max3(std::fabs(bay), std::fabs(cay), std::fabs(day));
  const double mz = filter::max3(std::fabs(baz), std::fabs(caz), std::fabs(daz));
  const double lo = std::min({mx, my, mz}), hi = std::max({mx, my, mz});
  // An axis with all differences zero zeroes every monomial: the computed det is exactly 0.
  if (lo == 0) return {det, 0};
  if (!(lo >= filter::orient3d_lo && hi <= filter::orient3d_hi)) return {det, -1};
  return {det, filter::orient3d_c * mx * my * mz};
}

struct VolumeSign {
  double six_volume;  ///< the floating-point sum, for the report
  Sign sign;          ///< the exact sign of the true sum
};

/// Six times the volume enclosed by `triangles` (all with finite vertices), measured from r,
/// and its exact sign.
///
/// The float sum S of n terms d_i, each within eps_i of its exact value, is within
/// sum eps_i + gamma(n) sum |d_i| of the exact total (recursive summation). Both sums are
/// themselves computed in floating point; the factor (1 + 2 gamma(n + 3)) covers their rounding
/// and the three operations combining them. When |S| exceeds that bound its sign is the exact
/// sign; otherwise (a near-zero volume, or a term the guards refused) the total is summed in
/// exact rationals.
inline VolumeSign enclosed_volume(const TriangleSoup& s,
                                  const std::vector<std::uint32_t>& triangles, const Point3& r) {
  double sum = 0, sum_eps = 0, sum_abs = 0;
  bool guarded = true;
  for (const std::uint32_t t : triangles) {
    const auto& v = s.triangles[t].v;
    const VolumeTerm term = volume_term(r, s.point(v[0]), s.point(v[1]), s.point(v[2]));
    sum += term.det;
    sum_eps += term.eps;
    sum_abs += std::fabs(term.det);
    guarded = guarded && term.eps >= 0;
  }
  if (guarded) {
    const auto gamma = [](double n) { return n * filter::u / (1 - n * filter::u); };
    const double n = static_cast<double>(triangles.size());
    const double bound = (sum_eps + gamma(n) * sum_abs) * (1 + 2 * gamma(n + 3));
    if (sum > bound) return {sum, Sign::Positive};
    if (sum < -bound) return {sum, Sign::Negative};
    if (bound == 0) return {sum, Sign::Zero};  // every term was exactly zero
  }
  using Q = CGAL::Exact_rational;
  Q total = 0;
  const Q rx = r.x, ry = r.y, rz = r.z;
  for (const std::uint32_t t : triangles) {
    const auto& v = s.triangles[t].v;
    const Point3 &a = s.point(v[0]), &b = s.point(v[1]), &c = s.point(v[2]);
    const Q ax = Q(a.x) - rx, ay = Q(a.y) - ry, az = Q(a.z) - rz;
    const Q bx = Q(b.x) - rx, by = Q(b.y) - ry, bz = Q(b.z) - rz;
    const Q cx = Q(c.x) - rx, cy = Q(c.y) - ry, cz = Q(c.z) - rz;
    total += ax * (by * cz - bz * cy) + bx * (cy * az - cz * ay) + cx * (ay * bz - az * by);
  }
  const int sign = CGAL::sign(total);
  return {sum, sign > 0 ? Sign::Positive : sign < 0 ? Sign::Negative : Sign::Zero};
}

}  // namespace tetfront::surface_check_detail
