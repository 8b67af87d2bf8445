// Ear clipping of a simple polygon in the plane, on the exact orient2d: every triangle is turned
// the polygon's way (`sense`: Positive for counterclockwise) and holds no other polygon vertex
// (closed test), so no triangle is flat. The ear with the largest smallest angle goes first
// (polygons of more than 64 vertices take the first ear: quadratic instead of cubic), so that
// thin polygons are not cut into needles. Used for the polygon faces of surface files and for
// the fans the Delaunay method's conformity step re-triangulates.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// Appends the triangles of the polygon p[0], p[1], ... (indices into p) to out; false (with
/// out holding what was cut so far) when no ear is left: a self-overlapping or degenerate polygon.
bool ear_clip(std::span<const Point2> p, Sign sense, std::vector<std::array<std::uint32_t, 3>>& out);

}  // namespace tetfront
