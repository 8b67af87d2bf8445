// The Delaunay method of the paper's Section 3, and the paper's pipeline: AFT, then the Delaunay
// method on what the AFT left.
//
// mesh_delaunay(surface) meshes the volume a closed, outward triangle surface bounds (several
// components, nested ones bounding cavities, components touching at vertices or edges) and keeps
// that surface exactly:
//   1. the Delaunay triangulation of the surface's vertices (Delaunay3, exact);
//   2. geometry recovery (Algorithm 4): every surface edge missing from the triangulation is
//      split by a Steiner point on it (at the midpoint, or at a power of two from an input vertex
//      so that splits near small angles stop), then every surface triangle not covered by
//      triangulation faces gets a Steiner point where a crossing triangulation edge meets it (the
//      exact intersection, rounded once); Delaunay insertion each time, repeated until every
//      surface edge and triangle is a union of triangulation edges and faces. The cells are
//      classified by the surface's orientation (exact orient3d against the input triangle) and
//      those outside are dropped;
//   3. boundary conformity recovery (Algorithm 5): each Steiner point on a surface edge, then
//      each on a surface triangle, is taken off the surface: the fan of boundary faces around it
//      on each input triangle is re-triangulated without it (ear clipping, exact orient2d in the
//      triangle's projection plane), new tets join those triangles to the point, and the point
//      moves into the domain to the position that maximises the worst quality of its tets (a
//      pattern search, every tet then checked positive with exact orient3d). Where the point's
//      tets fall into separate wedges (the domain touches itself along the edge), each wedge
//      gets its own copy of the point. Where no valid position is found the point stays where it
//      is, the mesh stays valid, and the result says surface_kept = false.
// The mesh is never returned invalid: the caller certifies it (certificate.hpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "tetfront/volume/aft.hpp"
#include "tetfront/volume/result.hpp"

namespace tetfront {

struct DelaunayMeshOptions {
  std::size_t max_steiner = 0;  ///< cap on recovery's Steiner points (0: default_steiner_cap(N_V))
  int max_rounds = 1000;        ///< cap on recovery rounds
  /// Geometry recovery inserts a face's Steiner point where an edge crosses it. Once an input
  /// face has taken more than this many, recovery starts again with such points put onto the
  /// face's subsegment instead where they lie nearly on one (0: that way from the start). On a
  /// thin face, whose points all lie next to its long edge, each face point puts that edge's
  /// subsegment out of the triangulation and its split puts an edge across the face again right
  /// beside it: mpi.off's whole domain took 646 points on one face in 1000 rounds, and failed.
  /// On the corpus's recoveries that finish, no face takes more than 49. Should one take more
  /// that way too, recovery gives up.
  std::uint32_t onto_edges_after = 64;
  /// Where a face's Steiner point (a crossing, or its centroid where nothing crosses) is a
  /// vertex already, recovery puts one into a hole of the face's cover instead (beside a
  /// subsegment the cover misses, or an edge it holds once or thrice), at most this many in one
  /// recovery; beyond, it gives up. CAD planes off the axes make such faces: their triangles
  /// coplanar only to rounding, a face's centroid is asked for again and again. 16: the rotated
  /// TR12J_OCC takes 9; without a cap (and before recovery's needle rule, in_cover()), the 17
  /// rotated models that fail still failed, in 2.6-54 s instead of 0.8-12 (0: none, the first
  /// collision ends the recovery).
  std::uint32_t max_hole_points = 16;
  /// The same where recovery runs again with the faces coplanar to rounding joined into
  /// patches (after it failed face by face). 200: on the corpus turned off the axes lever,
  /// hinge, part1, rotor_small and turbine then mesh (they take 1-187), none at 16; the
  /// rotated models that still fail take 2-6x longer to fail (anchor 2.7 -> 16 s).
  std::uint32_t max_hole_points_in_patches = 200;
  /// Delaunay refinement after recovery: circumcentres of inside tets with q_T below this are
  /// inserted where they take no surface face or edge (0: none, the paper's method).
  double refine_quality = 0.2;
  std::size_t max_refine_points = 0;  ///< cap on refinement points (0: N_V + 1000, then 4 N_V + 1000 where points stay on the surface)
  /// Boundary conformity recovery: the Steiner points are first moved off the surface only
  /// where the worst of their new tets reaches this, then a tenth of it, and so on down to
  /// 1e-15, then wherever their tets are valid, so that the points with room go before those
  /// that would be put next to the surface and leave their neighbours flat; and, as a last
  /// resort, the interior points around a point that cannot move are moved to make room for
  /// it. 0: wherever valid at once, and no room made (the recovery as it was before both).
  double placement_floor = 1e-3;
  /// Sliver removal, the method's last step: tets of q_T below this are improved by flips and
  /// by moving the method's inner points (improve.hpp), the surface and every point on it kept
  /// (0: none, the paper's method).
  double improve_quality = 0.05;
  int improve_passes = 24;  ///< passes of sliver removal
  /// Then up to improve_focus_passes more over the tets below improve_focus_quality alone.
  double improve_focus_quality = 1e-3;
  int improve_focus_passes = 76;
  /// Sliver removal tries collapse first on the tets below this (ImproveOptions::collapse_first;
  /// 0: collapse last, as before bae51a2, keeping more inner points).
  double improve_collapse_first = 1;
  /// aft+delaunay: where the cavity the AFT left cannot be meshed with its surface kept, the
  /// cavity grown by one layer of the AFT's tets after another is tried, up to this many, and
  /// then the whole domain (the Delaunay method on the input alone).
  int max_layers = 4;
  int min_layers = 0;  ///< aft+delaunay: layers of AFT tets taken into the cavity from the start
  /// aft+delaunay: a merged mesh with q_min below accept_quality is kept while up to
  /// quality_layers more layers are tried; the best is returned.
  double accept_quality = 1e-3;
  int quality_layers = 2;
  /// aft+delaunay: when no attempt keeps the surface, return the valid mesh of the attempt with
  /// the fewest Steiner points left on it (surface_split; its boundary refines the surface,
  /// certify_refinement) instead of failing. Attempts that leave points on the cavity's faces
  /// between it and the AFT's tets (the merged mesh would not conform there) are none.
  bool split_surface = false;
  /// aft+delaunay: when the AFT stopped over its work budget (ever smaller tets, or a front that
  /// tests on without advancing), the whole domain is tried first, and kept if it keeps the
  /// surface.
  bool whole_first_over_budget = true;
  /// aft+delaunay: the whole domain's attempt is made on a second thread from the start, beside
  /// the AFT, and taken where the attempts' order (above) comes to it; cancelled where it does
  /// not (the AFT closes the front, or a cavity's attempt is kept). The result is the one made
  /// in turn, bit for bit; the time where the whole domain is kept is the larger of the AFT's
  /// and its, not their sum (lever.stl: 1.25 -> 0.7 s). Off, or on one core, the attempt is made
  /// in turn.
  bool whole_in_parallel = true;
};

/// Recovery's default cap on Steiner points for n surface vertices: 200 n + 10^4, but not above
/// 2 * 10^6 unless 20 n + 1000 is (the cap before, kept for large inputs: memory). Fans of
/// needle triangles need many: prisms over 128 random points on a circle 26-41 n, over 256
/// points 58 n, over 512 points 108 n (the cap before, 20 n + 1000, refused them all).
inline std::size_t default_steiner_cap(std::size_t n) {
  return std::min<std::size_t>(200 * n + 10000, std::max<std::size_t>(20 * n + 1000, 2000000));
}

/// The Delaunay method on the whole input. Throws std::invalid_argument on a surface it cannot
/// use (fewer than four affinely independent points, repeated points) and std::runtime_error when
/// recovery exceeds its caps.
VolumeResult mesh_delaunay(const TriangleSoup& surface, const DelaunayMeshOptions& options = {});

/// The paper's pipeline: mesh_aft, then mesh_delaunay on the leftover front (all its cavities at
/// once), the two meshes merged. A cavity mesh is accepted only when it keeps the cavity's
/// surface and passes the certificate; otherwise the cavity grown by a layer of the AFT's tets is
/// tried (up to max_layers), then the whole domain (first, when the AFT stopped over its work
/// budget), then std::runtime_error (or, with split_surface, the valid mesh
/// with Steiner points left on the surface). Statistics: the AFT's, the kept attempt's as
/// delaunay_*, and where the time went over every attempt: aft_seconds (all AFT runs),
/// fallback_attempts and fallback_seconds (the Delaunay method's runs, kept or discarded, each
/// its own run time), and whole_in_parallel = 1 where the whole domain's attempt was taken from
/// the thread that made it beside the AFT (DelaunayMeshOptions::whole_in_parallel; the times then
/// overlap, and the sum may exceed `seconds`).
VolumeResult mesh_aft_delaunay(const TriangleSoup& surface, const AftOptions& aft,
                               const DelaunayMeshOptions& delaunay = {});

}  // namespace tetfront
