// Ear clipping of a simple polygon in the plane, on the exact orient2d: every triangle is turned
// the polygon's way (`sense`: Positive for counterclockwise) and holds no other polygon vertex
// (closed test), so no triangle is flat. The ear with the largest smallest angle goes first
// (polygons of more than 64 vertices take the first ear: quadratic instead of cubic), so that
// thin polygons are not cut into needles. Used for the fans the Delaunay method's conformity
// step re-triangulates; the polygon faces of surface files take triangulate_best.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// Appends the triangles of the polygon p[0], p[1], ... (indices into p) to out; false (with
/// out holding what was cut so far) when no ear is left: a self-overlapping or degenerate polygon.
bool ear_clip(std::span<const Point2> p, Sign sense, std::vector<std::array<std::uint32_t, 3>>& out);

/// Polygons of up to this many vertices get the best triangulation (below); larger ones ear_clip's.
inline constexpr std::size_t kBestTriangulationMax = 128;

/// Of all triangulations of the simple polygon p by its diagonals, the one whose smallest angle
/// is largest (dynamic programming over the sub-polygons between two vertices, O(n^3): greedy
/// ears can leave a cap of three nearly collinear vertices at the end where another order has
/// none). A diagonal is one inside the polygon that touches its boundary only at its ends, by
/// exact orient2d; every triangle is turned the polygon's way. Appends to out; false (out
/// unchanged) for a polygon with none (self-overlapping, or all its vertices on one line). Over
/// kBestTriangulationMax vertices: ear_clip.
bool triangulate_best(std::span<const Point2> p, Sign sense, std::vector<std::array<std::uint32_t, 3>>& out);

/// The smallest angle of the triangle abc, in radians (0 for a degenerate one).
double smallest_angle(const Point2& a, const Point2& b, const Point2& c);

}  // namespace tetfront
