// The Delaunay method's third stage, boundary conformity recovery (Algorithm 5): the Steiner
// points the geometry recovery put on the surface are taken off it again (delaunay_mesh.hpp
// describes how). Internal to algorithms/volume/delaunay/.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "recovery.hpp"
#include "tetfront/mesh/tet_mesh.hpp"

namespace tetfront::delaunay_detail {

/// Why points could not be taken off the surface (counted over all attempts).
struct ConformityFailures {
  std::size_t fan = 0, polygon = 0, position = 0, fit = 0;
};

struct Conformed {
  TetMesh mesh;                 ///< on the recovery's vertices, then the copies made for wedges
  std::size_t left = 0;         ///< Steiner points that stay on the surface
  std::size_t copies = 0;       ///< points copied for a second wedge
  std::size_t collapsed = 0;    ///< points collapsed onto a neighbour on the surface
  std::size_t remeshed = 0;     ///< points whose star was meshed afresh without them
  std::size_t smoothed = 0;     ///< stars whose interior points moved to make room for a point
  ConformityFailures failures;
};

/// Takes every Steiner point off the surface of the inside tets that can be; boundary faces are
/// labelled with labels[input face]. floor: DelaunayMeshOptions::placement_floor.
Conformed conform(const Recovery& r, std::vector<std::array<u32, 4>> inside, const std::vector<int>& labels,
                  double floor);

}  // namespace tetfront::delaunay_detail
