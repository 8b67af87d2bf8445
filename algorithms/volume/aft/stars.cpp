#include "stars.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "tetfront/improve/pattern_search.hpp"
#include "tetfront/kernel/measures.hpp"

namespace tetfront::aft {

std::vector<std::vector<std::uint32_t>> front_components(const FrontState& front, std::size_t points) {
  std::vector<std::uint32_t> parent(points);
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::uint32_t> live;
  front.for_each_live([&](std::uint32_t g) {
    const FaceRec& f = front.face(g);
    live.push_back(g);
    parent[root(f.v[1])] = root(f.v[0]);
    parent[root(f.v[2])] = root(f.v[0]);
  });
  std::unordered_map<std::uint32_t, std::size_t> index;
  std::vector<std::vector<std::uint32_t>> out;
  for (std::uint32_t g : live) {
    const auto [it, fresh] = index.try_emplace(root(front.face(g).v[0]), out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(g);
  }
  return out;
}

std::optional<StarApex> star_apex(const FrontState& front, const std::vector<Point3>& points,
                                  const std::vector<std::uint32_t>& comp, double floor, double rho,
                                  double new_point_weight) {
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::vector<double> scales;
  std::vector<std::uint32_t> verts;
  for (std::uint32_t g : comp) {
    faces.push_back(front.face(g).v);
    scales.push_back(front.face(g).scale);
    for (std::uint32_t v : faces.back()) verts.push_back(v);
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  // The worst quality of the cones from x over the faces not on `apex`, each relative to its
  // face's threshold scale; or, once it is known to be <= bound, any value <= bound (the
  // searches below only ask whether a point beats the best so far). The cone that last ended
  // an evaluation early is tried first. A point that beats the bound gets its exact worst, so
  // the apex, the new point and their qualities are those of the full evaluation.
  std::size_t first = 0;
  auto worst = [&](const Point3& x, std::uint32_t apex, double bound) {
    double w = INFINITY;
    const std::size_t n = faces.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = first + k < n ? first + k : first + k - n;
      const auto& f = faces[i];
      if (f[0] == apex || f[1] == apex || f[2] == apex) continue;
      const double q = quality(points[f[0]], points[f[2]], points[f[1]], x) / scales[i];
      if (q < w) {
        w = q;
        if (w <= bound) {
          first = i;
          return w;
        }
      }
    }
    return w;
  };
  std::uint32_t best_apex = FrontState::kNone;
  double best = -INFINITY;
  for (std::uint32_t v : verts) {
    const double w = worst(points[v], v, best);
    if (w > best) best = w, best_apex = v;
  }
  // A new point: pattern search from the centroid of the piece's vertices.
  Point3 x{0, 0, 0};
  for (std::uint32_t v : verts) x = {x.x + points[v].x, x.y + points[v].y, x.z + points[v].z};
  x = {x.x / verts.size(), x.y / verts.size(), x.z / verts.size()};
  double step = 0;
  for (std::uint32_t v : verts) step = std::max(step, std::sqrt(dist2(x, points[v])));
  step *= 0.25;
  double wx = worst(x, FrontState::kNone, -INFINITY);
  x = pattern_search(x, wx, step, 1e-4 * rho, 200,
                     [&](const Point3& y, double bound) { return worst(y, FrontState::kNone, bound); },
                     [](const Point3&, double, double, std::vector<Point3>&) {});
  // Prefer an existing vertex unless the new point is clearly better.
  const bool use_new = wx * new_point_weight > best;
  const double q = use_new ? wx : best;
  if (!(q >= floor)) return std::nullopt;
  if (!use_new) return StarApex{best_apex, points[best_apex], false};
  for (std::uint32_t v : verts)
    if (4 * dist2(x, points[v]) < rho * rho) return std::nullopt;
  return StarApex{static_cast<std::uint32_t>(points.size()), x, true};
}

}  // namespace tetfront::aft
