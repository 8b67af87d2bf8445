// What the comparison meshers share (internal to tetfront_volume): the input checks, the mean
// edge length that default sizes derive from, and the conversion of a foreign mesher's output
// (its points and tets, in its own numbering) into a VolumeResult on the input's vertices.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tetfront/volume/result.hpp"

namespace tetfront::compare {

/// Throws std::invalid_argument, prefixed with `who`, unless the soup is a closed, edge-manifold,
/// consistently oriented triangle surface that encloses a positive volume (outward).
void check_closed_outward(const TriangleSoup& s, const std::string& who);

/// The mean edge length over the triangles' edges (each interior edge counted twice).
double mean_edge_length(const TriangleSoup& s);

/// A foreign mesher's output: points and tets (0-based into `points`), any orientation.
struct ForeignMesh {
  std::vector<Point3> points;
  std::vector<std::array<std::uint32_t, 4>> tets;
};

/// The output on the input's vertices. Output points at the bit-exact coordinates of an input
/// point become that input vertex (the input's points come first, in input order, then the new
/// points in output order; unused output points are dropped); a second output point at the same
/// coordinates is kept as a separate vertex and counted (stats "duplicate_vertices"), so a crack
/// shows in the certificate instead of being glued shut. Tets are oriented positively by the
/// exact orient3d (stats "swapped_tets" counts the swaps); flat tets are kept and counted
/// ("flat_tets"), never dropped. surface_kept is set by checking: the faces with one tet are
/// exactly the input's triangles, with the input's orientation. Then the boundary lists the
/// input's triangles with their labels; otherwise the faces with one tet, label 0, and stats
/// "missing_boundary_faces" / "extra_boundary_faces" say how far off it is.
VolumeResult to_volume_result(const TriangleSoup& surface, const ForeignMesh& out,
                              const std::string& who);

}  // namespace tetfront::compare
