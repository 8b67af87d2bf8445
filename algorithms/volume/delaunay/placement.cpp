#include "placement.hpp"

#include <algorithm>
#include <cmath>

#include "deepest_point.hpp"
#include "recovery.hpp"
#include "tetfront/improve/pattern_search.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront::delaunay_detail {

bool best_position(const std::vector<Point3>& points, const std::vector<std::array<u32, 3>>& opp,
                   const Point3& from, double q_floor, Point3& out) {
  // The worst quality at x, or, as soon as it is known to be <= floor, some value <= floor
  // (the search only asks whether a point beats the best so far). The face that was the
  // worst last time is tried first: the minimum does not depend on the order.
  std::size_t first = 0;
  std::vector<FaceQuality> fq;  // quality(f, x) with f's edges measured once
  fq.reserve(opp.size());
  for (const auto& f : opp) fq.emplace_back(points[f[0]], points[f[1]], points[f[2]]);
  auto worst = [&](const Point3& x, double floor = -INFINITY) {
    double q = fq[first].at(x);
    if (q <= floor) return q;
    // The others two at a time (FaceQuality::at2, the same values).
    constexpr std::size_t kNo = std::size_t(-1);
    std::size_t held = kNo;
    for (std::size_t i = 0; i < fq.size(); ++i) {
      if (i == first) continue;
      if (held == kNo) {
        held = i;
        continue;
      }
      double qh, qi;
      FaceQuality::at2(fq[held], fq[i], x, qh, qi);
      if (qh < q) q = qh;
      if (qi < q) q = qi;
      if (q <= floor) {
        first = qh <= qi ? held : i;
        return q;
      }
      held = kNo;
    }
    if (held != kNo) {
      const double qh = fq[held].at(x);
      if (qh < q) q = qh;
      if (q <= floor) first = held;
    }
    return q;
  };
  // Start from the deepest point of the half-spaces (the kernel of the new star), then
  // improve the worst quality by a pattern search along the axes.
  std::vector<std::pair<Point3, Point3>> planes;
  double R = 0;
  for (const auto& f : opp) {
    const Point3 &a = points[f[0]], &b = points[f[1]], &c = points[f[2]];
    Point3 n = normal(a, b, c);
    const double l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(l > 0)) return false;
    planes.push_back({{n.x / l, n.y / l, n.z / l}, a});
    for (u32 x : f) R = std::max(R, dist(points[x], from));
  }
  Point3 x;
  if (q_floor > 0) {
    // At a floor, first an upper bound of the worst quality any position can reach: with A
    // the area of the opposite face and S the sum of its edges' cubes, q_T <= 12 sqrt(2) A h / S
    // at height h above it, so the deepest point of the half-spaces weighted by
    // 12 sqrt(2) A / S bounds it. Most points that fail a floor fail it here, without the
    // search.
    std::vector<std::pair<Point3, Point3>> weighted;
    double cmax = 0;
    for (std::size_t i = 0; i < opp.size(); ++i) {
      const Point3 &a = points[opp[i][0]], &b = points[opp[i][1]], &c = points[opp[i][2]];
      const Point3 n = normal(a, b, c);
      const double l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      const double ab = dist(a, b), bc = dist(b, c), ca = dist(c, a);
      const double w = 6 * std::sqrt(2.0) * l / (ab * ab * ab + bc * bc * bc + ca * ca * ca);
      cmax = std::max(cmax, w);
      weighted.push_back({{w * planes[i].first.x, w * planes[i].first.y, w * planes[i].first.z}, a});
    }
    for (auto& [n, p] : weighted) n = {n.x / cmax, n.y / cmax, n.z / cmax};
    if (!(cmax * deepest_point(weighted, from, R, x) >= q_floor)) return false;
  }
  const double depth = deepest_point(planes, from, R, x);
  if (!(depth > 0)) return false;
  auto positive = [&](const Point3& y) {
    for (const auto& f : opp)
      if (orient3d(points[f[0]], points[f[1]], points[f[2]], y) != Sign::Positive)
        return false;
    return true;
  };
  // A depth within the planes' rounding (about 1e-16 R) is hardly a kernel: on hinge.stl 89%
  // of these failed the exact test after the whole search (which took 85% of the time of the
  // conformity step). Test the deepest point alone: no tet on it can be better than 1e-14.
  if (!(depth > 1e-14 * R)) {
    if (q_floor > 0) return false;  // below any floor
    if (!positive(x)) return false;
    out = x;
    return true;
  }
  double wx = worst(x);
  double step = INFINITY;
  for (const auto& f : opp)
    for (u32 y : f) step = std::min(step, dist(points[y], x));
  step *= 0.25;
  x = pattern_search(x, wx, step, step * 1e-4, 200, worst,
                     [](const Point3&, double, double, std::vector<Point3>&) {});
  if (q_floor > 0 && !(worst(x) >= q_floor)) return false;  // conformity's passes at a floor
  if (!positive(x)) return false;
  out = x;
  return true;
}

}  // namespace tetfront::delaunay_detail
