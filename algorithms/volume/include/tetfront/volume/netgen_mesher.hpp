// Netgen's volume mesher as a comparison mesher, through nglib (libnglib-dev). It keeps the
// input surface: the input's points and triangles are Netgen's surface mesh, and the result is
// checked to be bounded by exactly those triangles.
#pragma once

#include "tetfront/volume/result.hpp"

namespace tetfront {

struct NetgenOptions {
  double maxh = 0;       ///< the largest element size; 0: the input's mean edge length
  double fineness = 0.5; ///< Netgen's mesh density, 0..1 (nglib's default)
  double grading = 0.3;  ///< Netgen's grading, 0..1 (nglib's default)
  int optsteps = 3;      ///< volume optimisation steps (nglib's default); 0: none
  bool verbose = false;  ///< Netgen's messages on stdout
};

/// Meshes the volume bounded by a closed, outward surface. Netgen keeps global state: calls are
/// serialised by a mutex. Throws std::invalid_argument for a bad surface or options,
/// std::runtime_error when Netgen fails.
VolumeResult mesh_netgen(const TriangleSoup& surface, const NetgenOptions& options);

}  // namespace tetfront
