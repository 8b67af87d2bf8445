// Topological improvement and smoothing of a tet mesh that keep its boundary: the slivers a
// Delaunay method leaves (four well-spaced points nearly on one plane) are taken out by flips and
// by moving the vertices inside the domain.
//
// improve_mesh works on the tets of quality q_T below `target`, worst first, in passes (and
// then on those below `focus_target` alone, in more passes), trying on each, in this order:
//   - edge collapse: a vertex on no boundary face removed, its tets joined to a neighbour
//     (first: an inner point that smoothing moves a little each pass would stay; on tets of
//     q_T at least `collapse_first`, after smoothing instead);
//   - edge removal (Shewchuk's n -> 2n-4 flips for an inner edge with n = 3..10 tets around it,
//     the 3-2 flip at n = 3 and the 4-4 at n = 4): the triangulation of the ring that maximises
//     the worst new tet, by dynamic programming;
//   - the 2-3 flip of an inner face;
//   - smoothing: a vertex on no boundary face moved to where the worst tet on it is best (a
//     pattern search);
//   - vertex insertion: the tet and its neighbours (one layer, then two) replaced by the cones
//     from a new point, placed by the same search, to their boundary; then, on a tet with a
//     boundary face, a point between its apex and the face's best apex, with the cavity that
//     point must see (a flat face's best tet has its apex far above it; the inner vertices
//     in the cavity go).
// A change is made only when every new tet is positive under the exact orient3d and the worst
// quality of the tets it makes is strictly above the worst of those it takes, so the mesh's q_min
// never drops. The boundary (faces on one tet), every vertex on it, and the tets' region labels
// stay as they are: a mesh that kept its surface still does. Deterministic.
#pragma once

#include <cstddef>

#include "tetfront/mesh/tet_mesh.hpp"

namespace tetfront {

struct ImproveOptions {
  double target = 0.05;  ///< tets of q_T below this are worked on
  int max_passes = 24;   ///< passes over them (stops after one that changed nothing)
  /// Then up to focus_passes more over the tets below focus_target alone (0: none).
  double focus_target = 1e-3;
  int focus_passes = 76;
  bool flips = true;     ///< edge removal and 2-3 flips
  bool smooth = true;    ///< moving inner vertices
  bool collapse = true;  ///< inner vertices collapsed onto a neighbour
  /// Collapse is tried first on the tets below this quality, after smoothing on the others. At
  /// 1 (first everywhere) a mesh keeps fewer of its inner points: on the corpus 2.05 million
  /// tets instead of 3.0, q_min >= 1e-4 on 78 models (75 at 1e-2, 70 at 0: collapse last).
  double collapse_first = 1;
  bool insert = true;    ///< new inner vertices
};

struct ImproveStats {
  std::size_t edge_removals = 0;  ///< of them 3-2 flips: the edges with 3 tets around them
  std::size_t flips32 = 0;
  std::size_t flips23 = 0;
  std::size_t smoothed = 0;  ///< vertex moves
  std::size_t collapsed = 0;  ///< inner vertices removed by collapse
  std::size_t inserted = 0;   ///< new vertices
  std::size_t inserted_above = 0;  ///< of them above a boundary face
  int passes = 0;
  int focus_passes = 0;  ///< passes over the tets below focus_target, after those
  std::size_t bad_before = 0;  ///< tets below the target at the start
  std::size_t attempts = 0;    ///< tets worked on (over all passes)
  double q_before = 0, q_after = 0;  ///< q_min
};

/// Improves m in place (inner points move, new ones are appended, tets change; the boundary
/// stays).
/// m.boundary is left as it was (the same faces bound the result).
ImproveStats improve_mesh(TetMesh& m, const ImproveOptions& options = {});

}  // namespace tetfront
