// Gmsh's 3D Delaunay and HXT as comparison meshers, through its C++ API (libgmsh-dev). They
// keep the input surface: it is given to Gmsh as a discrete surface (the input's own nodes and
// triangles), and the result is checked to be bounded by exactly those triangles.
#pragma once

#include "tetfront/volume/result.hpp"

namespace tetfront {

struct GmshOptions {
  enum class Algorithm { Delaunay = 1, Hxt = 10 };  ///< Gmsh's Mesh.Algorithm3D values
  Algorithm algorithm = Algorithm::Delaunay;
  bool optimize = true;   ///< Mesh.Optimize (Gmsh's default: on): tet quality optimisation
  bool verbose = false;   ///< Gmsh's messages on the terminal (General.Terminal)
};

/// Meshes the volume bounded by a closed, outward surface with one thread. Gmsh is a
/// process-wide singleton: calls are serialised by a mutex, each initialises and finalises it.
/// Throws std::invalid_argument for a bad surface, std::runtime_error when Gmsh fails.
VolumeResult mesh_gmsh(const TriangleSoup& surface, const GmshOptions& options);

}  // namespace tetfront
