// CGAL Mesh_3 as a comparison mesher. It remeshes the input surface (its boundary is a new
// triangulation approximating the input), so results report surface_kept = false and are
// certified against their own boundary.
#pragma once

#include "tetfront/volume/result.hpp"

namespace tetfront {

struct CgalMesh3Options {
  double facet_angle = 25;            ///< degrees, lower bound on surface triangle angles
  double facet_size = 0;              ///< upper bound on surface triangle radius; 0: from input
  double facet_distance = 0;          ///< surface approximation; 0: from input
  double cell_radius_edge_ratio = 3;  ///< upper bound on tet radius-edge ratio
  double cell_size = 0;               ///< upper bound on tet circumradius; 0: from input
  bool features = true;               ///< protect sharp edges (angle > 60 degrees) of the input
};

/// Meshes the domain bounded by a closed, outward surface. Deterministic (CGAL's default seed).
VolumeResult mesh_cgal_mesh3(const TriangleSoup& surface, const CgalMesh3Options& options);

}  // namespace tetfront
