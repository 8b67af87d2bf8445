// Exact constructions: computed in rationals, rounded once to the nearest double.
#pragma once

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// The point where segment pq crosses the plane of triangle abc, computed exactly in rationals
/// and rounded once, per coordinate, to the nearest double (ties to even). Requires that p and q
/// are not both on the plane and not strictly on the same side (orient3d(a,b,c,p) and
/// orient3d(a,b,c,q) not both zero and not of one strict sign); throws std::invalid_argument
/// otherwise, and on non-finite input. If p or q lies on the plane, that endpoint is returned.
Point3 segment_plane_intersection(const Point3& p, const Point3& q, const Point3& a,
                                  const Point3& b, const Point3& c);

}  // namespace tetfront
