// The checks a surface must pass before volume meshing: closed, edge-manifold, consistently
// and outward oriented, no duplicate vertices or triangles, no zero-area triangles, no
// self-intersections (exact). Each problem names the elements and a position.
#pragma once

#include <string>
#include <vector>

#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront {

struct SurfaceProblem {
  enum class Kind {
    InvalidIndex,        ///< a triangle refers to a vertex that does not exist, or repeats one
    NonFinite,           ///< a NaN or infinite coordinate
    DuplicateVertex,     ///< two vertices with the same coordinates
    DuplicateTriangle,   ///< two triangles on the same three vertices
    ZeroArea,            ///< three collinear vertices (exact)
    BoundaryEdge,        ///< an edge with one triangle: the surface is open
    NonManifoldEdge,     ///< an edge with three or more triangles
    InconsistentOrientation,  ///< two triangles traverse their shared edge the same way
    NonManifoldVertex,   ///< the triangles around a vertex form more than one fan
    SelfIntersection,    ///< two triangles meet beyond their shared vertices (exact)
    InwardOrientation,   ///< the enclosed volume is negative: the triangles face inward
  };
  Kind kind;
  std::vector<std::size_t> triangles;  ///< triangle indices involved
  std::vector<std::size_t> vertices;   ///< vertex indices involved
  Point3 where{};                      ///< a position to look at
  std::string message;                 ///< one line, human readable, with the ids
};

const char* name(SurfaceProblem::Kind k);

struct SurfaceReport {
  std::size_t n_vertices = 0, n_triangles = 0, n_edges = 0, n_components = 0;
  double enclosed_volume = 0;  ///< sum of signed tet volumes against the centroid, if closed
  std::vector<SurfaceProblem> problems;
  std::size_t problems_total = 0;  ///< may exceed problems.size() when capped
  bool valid() const { return problems_total == 0; }
};

struct SurfaceCheckOptions {
  std::size_t max_problems_per_kind = 20;  ///< report at most this many of each kind
  bool self_intersections = true;
};

SurfaceReport check_surface(const TriangleSoup& s, const SurfaceCheckOptions& o = {});

}  // namespace tetfront
