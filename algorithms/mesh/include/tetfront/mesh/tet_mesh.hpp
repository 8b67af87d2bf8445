// TetMesh: tetrahedra as flat arrays (geogram / HXT style), 0-based typed ids, a region label per
// tet, and the boundary triangles with their labels. Face adjacency is built on demand.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "tetfront/kernel/types.hpp"
#include "tetfront/mesh/ids.hpp"
#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront {

/// A facet (t, i): the face of tet t opposite its local vertex i (CGAL's vocabulary).
struct Facet {
  TetId tet;
  int i = 0;
  friend constexpr bool operator==(const Facet&, const Facet&) = default;
};

/// The local vertices of the face opposite vertex i, ordered so that their normal points out
/// of a positively oriented tet.
constexpr std::array<std::array<int, 3>, 4> kTetFaces{{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

struct TetMesh {
  std::vector<Point3> points;
  std::vector<std::array<VertexId, 4>> tets;
  std::vector<int> region;          ///< one per tet
  std::vector<Triangle> boundary;   ///< boundary faces (outward) with their labels

  std::size_t n_vertices() const { return points.size(); }
  std::size_t n_tets() const { return tets.size(); }
  const Point3& point(VertexId v) const { return points[v.index()]; }
  std::array<VertexId, 3> face(Facet f) const {
    const auto& t = tets[f.tet.index()];
    const auto& l = kTetFaces[f.i];
    return {t[l[0]], t[l[1]], t[l[2]]};
  }
};

/// Neighbours across faces: entry 4t+i is the facet on the other side of facet (t, i), or an
/// invalid TetId on the boundary. Faces shared by three or more tets are listed in non_manifold.
struct Adjacency {
  std::vector<Facet> opposite;
  std::vector<Facet> non_manifold;  ///< facets whose face is shared by three or more tets
};
Adjacency build_adjacency(const TetMesh& m);

}  // namespace tetfront
