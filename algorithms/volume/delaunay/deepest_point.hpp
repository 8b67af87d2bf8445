// The deepest point of a set of half-spaces, a small linear program: conformity recovery's
// start for a point moved off the surface, and its bound of the quality a point can reach.
// Internal to algorithms/volume/delaunay/.
#pragma once

#include <utility>
#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront::delaunay_detail {

// The point deepest inside the half-spaces n_i . (x - p_i) > 0 within the box
// |x - origin|_inf <= R: a small linear program (maximise t subject to n_i . (x - p_i) >= t),
// solved by the dense simplex method with Bland's rule from the feasible start x = origin.
// Returns the depth t (<= 0 when the half-spaces have no common interior near origin): the
// distance to the nearest plane for unit normals n_i, a weighted one for scaled normals.
double deepest_point(const std::vector<std::pair<Point3, Point3>>& planes, const Point3& origin,
                     double R, Point3& out);

}  // namespace tetfront::delaunay_detail
