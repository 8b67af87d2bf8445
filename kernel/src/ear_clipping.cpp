#include "tetfront/kernel/ear_clipping.hpp"

#include <algorithm>
#include <cmath>

#include "tetfront/kernel/predicates.hpp"

namespace tetfront {

bool ear_clip(std::span<const Point2> p, Sign sense, std::vector<std::array<std::uint32_t, 3>>& out) {
  if (p.size() < 3) return false;
  auto turn = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const Sign t = orient2d(p[a], p[b], p[c]);
    return t == Sign::Zero ? 0 : t == sense ? 1 : -1;
  };
  auto min_angle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const Point2 q[3] = {p[a], p[b], p[c]};
    double m = INFINITY;
    for (int i = 0; i < 3; ++i) {
      const double ux = q[(i + 1) % 3].x - q[i].x, uy = q[(i + 1) % 3].y - q[i].y;
      const double wx = q[(i + 2) % 3].x - q[i].x, wy = q[(i + 2) % 3].y - q[i].y;
      m = std::min(m, std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy));
    }
    return m;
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

}  // namespace tetfront
