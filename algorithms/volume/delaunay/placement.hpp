// Where conformity recovery puts a point it moves off the surface: inside the kernel of its new
// star, at the best worst quality (a linear program for the start, then a pattern search).
// Internal to algorithms/volume/delaunay/.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront::delaunay_detail {

/// A position x for a point whose star is the cones from x to the faces `opp` (indices into
/// points, oriented so that the tet (f, x) is positive when orient3d(f[0], f[1], f[2], x) is),
/// every such tet positive under the exact orient3d, chosen for the best worst quality:
/// from the deepest point of the faces' half-spaces (the box of the faces' distance to `from`
/// around `from`), a pattern search. With q_floor > 0, false unless the worst quality reaches it
/// (an upper bound rejects most points first). False where the faces have no common inside.
bool best_position(const std::vector<Point3>& points, const std::vector<std::array<std::uint32_t, 3>>& opp,
                   const Point3& from, double q_floor, Point3& out);

}  // namespace tetfront::delaunay_detail
