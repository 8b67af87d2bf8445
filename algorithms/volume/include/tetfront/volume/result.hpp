// What a volume mesher hands on: the tets, the front it could not mesh, and statistics.
#pragma once

#include <map>
#include <string>

#include "tetfront/mesh/certificate.hpp"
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

/// The certificate a result must pass: against the surface, with its leftover front, when it
/// keeps the surface; as a refinement of it when split; against its own boundary when remeshed.
inline Certificate certify_result(const VolumeResult& r, const TriangleSoup& surface) {
  if (r.surface_kept) return certify_partial(r.mesh, r.leftover, surface);
  if (r.surface_split) return certify_refinement(r.mesh, surface);
  return certify(r.mesh, boundary_of(r.mesh));
}

}  // namespace tetfront
