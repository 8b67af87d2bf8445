// What a volume mesher hands on: the tets, the front it could not mesh, and statistics.
#pragma once

#include <map>
#include <string>

#include "tetfront/mesh/tet_mesh.hpp"
#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront {

struct VolumeResult {
  TetMesh mesh;            ///< positively oriented tets; boundary triangles listed with labels
  Front leftover;          ///< unmeshed remainder, closed and outward of it (empty when done)
  bool surface_kept = true;  ///< false for meshers that remesh the input surface
  /// With surface_kept false: the surface is kept but for Steiner points left on it, so the
  /// mesh's boundary refines it (certify_refinement).
  bool surface_split = false;
  std::map<std::string, double> stats;  ///< mesher-specific counters and timings
};

}  // namespace tetfront
