#include "tetfront/kernel/ear_clipping.hpp"

#include <algorithm>
#include <cmath>

#include "tetfront/kernel/intersection.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {

double smallest_angle(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 q[3] = {a, b, c};
  double m = INFINITY;
  for (int i = 0; i < 3; ++i) {
    const double ux = q[(i + 1) % 3].x - q[i].x, uy = q[(i + 1) % 3].y - q[i].y;
    const double wx = q[(i + 2) % 3].x - q[i].x, wy = q[(i + 2) % 3].y - q[i].y;
    m = std::min(m, std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy));
  }
  return m;
}

namespace {
/// +1 when abc turns the polygon's way (`sense`), -1 the other way, 0 when collinear (exact).
int turn_of(std::span<const Point2> p, Sign sense, std::size_t a, std::size_t b, std::size_t c) {
  const Sign t = orient2d(p[a], p[b], p[c]);
  return t == Sign::Zero ? 0 : t == sense ? 1 : -1;
}
}  // namespace

bool ear_clip(std::span<const Point2> p, Sign sense, std::vector<std::array<std::uint32_t, 3>>& out) {
  if (p.size() < 3) return false;
  auto turn = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { return turn_of(p, sense, a, b, c); };
  auto min_angle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return smallest_angle(p[a], p[b], p[c]);
  };
  std::vector<std::uint32_t> ring(p.size());
  for (std::uint32_t i = 0; i < ring.size(); ++i) ring[i] = i;
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    std::size_t best = n;
    double best_angle = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
      if (turn(a, b, c) <= 0) continue;
      bool empty = true;
      for (std::uint32_t x : ring) {
        if (x == a || x == b || x == c) continue;
        if (turn(a, b, x) >= 0 && turn(b, c, x) >= 0 && turn(c, a, x) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      const double angle = min_angle(a, b, c);
      if (angle > best_angle) best_angle = angle, best = i;
      if (n > 64) break;
    }
    if (best == n) return false;
    out.push_back({ring[(best + n - 1) % n], ring[best], ring[(best + 1) % n]});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (turn(ring[0], ring[1], ring[2]) <= 0) return false;
  out.push_back({ring[0], ring[1], ring[2]});
  return true;
}

bool triangulate_best(std::span<const Point2> p, Sign sense, std::vector<std::array<std::uint32_t, 3>>& out) {
  const std::size_t n = p.size();
  if (n < 3) return false;
  if (n > kBestTriangulationMax) {
    std::vector<std::array<std::uint32_t, 3>> cut;
    if (!ear_clip(p, sense, cut)) return false;
    out.insert(out.end(), cut.begin(), cut.end());
    return true;
  }
  auto turn = [&](std::size_t a, std::size_t b, std::size_t c) { return turn_of(p, sense, a, b, c); };
  // Whether the closed segments ab and cd meet (the kernel's exact test).
  auto meet = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    return intersect_detail::segments_2d<Exact>(p[a], p[b], p[c], p[d]).certain();
  };
  auto prev = [&](std::size_t i) { return (i + n - 1) % n; };
  auto next = [&](std::size_t i) { return (i + 1) % n; };
  // Whether segment ij leaves vertex i into the polygon (strictly inside the angle there).
  auto in_cone = [&](std::size_t i, std::size_t j) {
    const std::size_t a0 = prev(i), a1 = next(i);
    if (turn(a0, i, a1) > 0) return turn(i, j, a0) > 0 && turn(j, i, a1) > 0;  // convex
    return !(turn(i, j, a1) >= 0 && turn(j, i, a0) >= 0);
  };
  // ok[i][j]: ij is a polygon edge or a diagonal.
  std::vector<std::uint8_t> ok(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) ok[i * n + next(i)] = ok[next(i) * n + i] = 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // an edge
      bool d = in_cone(i, j) && in_cone(j, i);
      for (std::size_t k = 0; k < n && d; ++k) {
        const std::size_t l = next(k);
        if (k == i || k == j || l == i || l == j) continue;
        d = !meet(i, j, k, l);
      }
      ok[i * n + j] = ok[j * n + i] = d ? 1 : 0;
    }
  // best[i][j] (i < j): the largest smallest angle of a triangulation of the sub-polygon i, i+1,
  // ..., j (closed by ij), -1 if it has none; split[i][j]: its apex k.
  std::vector<double> best(n * n, -1);
  std::vector<std::uint32_t> split(n * n, 0);
  auto sub = [&](std::size_t i, std::size_t j) { return j == i + 1 ? INFINITY : best[i * n + j]; };
  for (std::size_t len = 2; len < n; ++len)
    for (std::size_t i = 0; i + len < n; ++i) {
      const std::size_t j = i + len;
      if (!ok[i * n + j]) continue;
      double b = -1;
      for (std::size_t k = i + 1; k < j; ++k) {
        if (!ok[i * n + k] || !ok[k * n + j] || turn(i, k, j) <= 0) continue;
        const double left = sub(i, k), right = sub(k, j);
        if (left < 0 || right < 0) continue;
        const double q = std::min({smallest_angle(p[i], p[k], p[j]), left, right});
        if (q > b) b = q, split[i * n + j] = static_cast<std::uint32_t>(k);
      }
      best[i * n + j] = b;
    }
  if (best[n - 1] < 0) return false;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const std::size_t k = split[i * n + j];
    out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(j)});
    if (k > i + 1) stack.push_back({i, k});
    if (j > k + 1) stack.push_back({k, j});
  }
  return true;
}

}  // namespace tetfront
