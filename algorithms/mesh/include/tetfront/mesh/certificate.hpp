// The validity certificate every tet mesh must pass, and the quality report.
//
// certify(tets, surface) holds when
//   - every tet is positively oriented under the exact orient3d;
//   - every face is shared by at most two tets, and two tets sharing a face traverse it in
//     opposite directions (they lie on opposite sides);
//   - the faces with one tet are exactly the surface's triangles, oriented outward: same vertex
//     coordinates bit for bit (vertices are matched by coordinates, not by index);
//   - the tet volumes sum to the volume the surface encloses, within 1e-12 relative;
//   - if the mesh lists its boundary triangles, they are those faces, with the surface's labels.
// certify_partial(tets, front, surface) is the same for an unfinished mesh: the tets and the
// leftover front together bound the surface (as oriented chains, faces shared by a tet and the
// front cancel), the front is closed and consistently oriented, and the tet volumes plus the
// volume the front encloses make the surface's volume.
// certify_refinement(tets, surface) is for a mesh that keeps the surface except for Steiner
// points left on it (the Delaunay method where no valid interior position exists): certify()
// against the mesh's own boundary, and that boundary refines the surface: every surface vertex
// is a mesh vertex, every boundary face lies on one surface triangle (its vertices within 1e-10
// of the bounding box's diagonal of the triangle, its normal the same way), and on every surface
// triangle the faces' areas sum to its area (1e-9 relative), so the same volume is enclosed.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "tetfront/mesh/tet_mesh.hpp"
#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront {

struct Certificate {
  bool valid = true;
  std::size_t inverted = 0;            ///< tets with orient3d <= 0
  std::size_t overshared_faces = 0;    ///< faces of three or more tets
  std::size_t same_side_faces = 0;     ///< faces of two tets with equal orientation
  std::size_t missing_boundary = 0;    ///< surface triangles that no tet (or front face) covers
  std::size_t extra_boundary = 0;      ///< boundary faces that are not surface triangles
  std::size_t unmatched_vertices = 0;  ///< surface vertices absent from the mesh
  std::size_t open_front_edges = 0;    ///< partial: front edges not closed and oriented
  std::size_t label_mismatches = 0;    ///< listed boundary triangles with a wrong label
  std::size_t off_surface = 0;         ///< refinement: boundary faces on no surface triangle
  std::size_t uncovered = 0;           ///< refinement: surface triangles not exactly covered
  std::size_t split_triangles = 0;     ///< refinement: surface triangles split by Steiner points
  double volume = 0;                   ///< sum of tet volumes
  double front_volume = 0;             ///< partial: volume enclosed by the front
  double enclosed_volume = 0;          ///< volume enclosed by the surface
  double volume_error = 0;             ///< |volume + front_volume - enclosed| / enclosed
  std::vector<std::string> problems;   ///< the first problems of each kind, with element ids
};

Certificate certify(const TetMesh& tets, const TriangleSoup& surface);
Certificate certify_partial(const TetMesh& tets, const Front& front, const TriangleSoup& surface);
Certificate certify_refinement(const TetMesh& tets, const TriangleSoup& surface);

/// The faces of the tets that belong to one tet only, outward, as a surface on the mesh's points,
/// labelled as in the mesh's listed boundary triangles (0 where not listed).
TriangleSoup boundary_of(const TetMesh& tets);

/// The volume a closed, oriented triangle surface encloses (compensated summation).
double enclosed_volume(const TriangleSoup& s);

struct QualityReport {
  std::size_t n_vertices = 0, n_tets = 0;
  double q_min = 0, q_mean = 0;
  /// counts of tets with q > 1e-1, 1e-2, ..., 1e-8 (the paper's histogram columns)
  std::array<std::size_t, 8> above{};
  double min_dihedral_deg = 0, max_dihedral_deg = 0;
};

QualityReport quality_report(const TetMesh& m);

}  // namespace tetfront
