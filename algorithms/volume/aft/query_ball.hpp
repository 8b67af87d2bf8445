// The ball in which an AFT step queries the front. Internal to algorithms/volume/aft/.
#pragma once

#include <cmath>

#include "tetfront/kernel/types.hpp"

namespace tetfront::aft {

struct Sphere {
  Point3 c;
  double r;
};

/// The smallest ball holding the balls (a, ra) and (b, rb) (ra, rb >= 0), its radius grown by
/// 1e-12 of itself where its centre is computed, so that both stay inside after rounding.
inline Sphere enclosing_ball(const Point3& a, double ra, const Point3& b, double rb) {
  const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (ra >= d + rb) return {a, ra};
  if (rb >= d + ra) return {b, rb};
  const double r = 0.5 * (d + ra + rb);
  const double t = (r - ra) / d;  // d > 0 here: d = 0 is one of the cases above
  return {{a.x + t * dx, a.y + t * dy, a.z + t * dz}, r * (1 + 1e-12)};
}

}  // namespace tetfront::aft
