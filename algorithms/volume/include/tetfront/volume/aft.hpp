// The 3D advancing front technique (the paper's Algorithm 3).
//
// The front is a closed set of oriented faces, each with its outward normal pointing out of the
// region still to be meshed. The smallest unvisited face F = abc is taken from a heap; an ideal
// point P is placed on the inward normal through its barycentre at the height h of the size
// field; the candidates for the fourth vertex are P (unless a front point lies within
// `vicinity * h` of it: the finiteness rule) and the front points near it, tried in order of
// distance to P or of the quality of the tet they make. A tet is suitable when it is positively
// oriented, of quality at least `min_quality`, in conflict with no front face near it (exact or
// failsafe intersection tests, shared vertices understood), and leaves no front dihedral angle
// below `min_front_dihedral_deg`. The front is then updated: faces of the new tet that are in
// the front leave it, the others enter it inverted. A face with no suitable tet is marked
// visited; when every face is visited the marks are cleared and another round starts, until the
// front is empty or a whole round at the lowest quality threshold adds nothing.
#pragma once

#include "tetfront/kernel/intersection.hpp"
#include "tetfront/volume/result.hpp"

namespace tetfront {

struct SizeField {
  enum class Kind {
    Coarsening,  ///< h from the face: cbrt((a^3 + b^3 + c^3) / 3) * k * sqrt(2/3)
    Constant,    ///< h = h0
    Graded,      ///< h = h0 + gradient * |x - centre|
  };
  Kind kind = Kind::Coarsening;
  double k = 1.0;
  double h0 = 0;
  double gradient = 0;
  Point3 centre{};
};

enum class CandidateOrder { Distance, Quality };

struct AftOptions {
  PolicyKind predicates = PolicyKind::Exact;
  SizeField size;
  CandidateOrder order = CandidateOrder::Distance;
  double min_quality = 1e-3;            ///< never accept tets of lower q_T (degenerate)
  /// The quality demanded in the first round; each round that follows demands `relax` times
  /// less, down to min_quality (good tets first leave a better front for the hard places).
  double first_round_quality = 0.1;
  double relax = 0.3;
  double vicinity = 0.5;                ///< finiteness rule, as a fraction of h
  double search_radius = 1.6;           ///< candidates within this factor of the tet's radius
  double min_front_dihedral_deg = 8;    ///< front check against acute front dihedral angles
  int max_rounds = 50;
  bool profile = false;                 ///< time the phases (octree, intersections, updates)
};

/// Meshes the region bounded by a closed, outward front. The result's leftover front is closed
/// and outward of what is left; mesh.boundary lists the input faces the tets took, with their
/// labels. Statistics: tets, rounds, candidates, rejections by cause, predicate layers.
VolumeResult mesh_aft(const Front& front, const AftOptions& options);

}  // namespace tetfront
