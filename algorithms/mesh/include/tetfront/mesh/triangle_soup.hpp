// Triangles on a shared point array: what readers produce, what the surface checks inspect,
// and, as Front, the hand-over from surface to volume meshing.
#pragma once

#include <array>
#include <vector>

#include "tetfront/kernel/types.hpp"
#include "tetfront/mesh/ids.hpp"

namespace tetfront {

struct Triangle {
  std::array<VertexId, 3> v;
  int label = 0;  ///< boundary label (the paper's face "material")
};

struct TriangleSoup {
  std::vector<Point3> points;
  std::vector<Triangle> triangles;

  const Point3& point(VertexId v) const { return points[v.index()]; }
  std::size_t size() const { return triangles.size(); }
};

/// The front of a volume mesher: oriented faces bounding the region still to be meshed, each
/// with its outward normal (b - a) x (c - a) pointing out of that region. Initially the closed,
/// outward oriented input surface; empty when the volume is meshed.
using Front = TriangleSoup;

}  // namespace tetfront
