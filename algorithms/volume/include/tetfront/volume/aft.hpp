// The 3D advancing front technique (the paper's Algorithm 3).
//
// The front is a closed set of oriented faces, each with its outward normal pointing out of the
// region still to be meshed. The smallest unvisited face F = abc is taken from a heap; an ideal
// point P is placed on the inward normal through its barycentre at the height h of the size
// field (with coarsening, h is also raised to the mean h of the front faces around F, so that a
// small face where fronts met does not start a cascade of ever smaller tets); the candidates for
// the fourth vertex are P (unless a front point lies within `vicinity * h` of it: the finiteness
// rule) and the front points near it, tried in order of the quality of the tet they make (a new
// point's quality counted at `new_point_weight`, so existing points are preferred) or of
// distance. A tet is suitable when it is positively oriented, of quality at least the round's
// threshold, in conflict with no front face near it (exact or failsafe intersection tests,
// shared vertices understood), and leaves no front dihedral angle below
// `min_front_dihedral_deg`. The front is then updated: faces of the new tet that are in the
// front leave it, the others enter it inverted. A face with no suitable tet is marked visited;
// when every face is visited the marks are cleared and another round starts with a lower
// threshold, down to min_quality, then a closing stage with more new-point candidates.
//
// Beyond the paper: when the front is stuck, (1) each small piece of it that is star-shaped from
// one point (one of its vertices, or a new point placed by a pattern search for the best worst
// quality) is closed by that star, every tet checked exactly; (2) repair cycles take the tets
// next to what is left out of the mesh again (across the leftover faces first, then whole vertex
// balls, wider after each cycle that did not shrink the leftover) and mesh the larger cavity
// afresh. No tet below min_quality is ever made, except on faces of the input whose own shape
// caps the quality of every tet on them (shape_scale).
#pragma once

#include "tetfront/kernel/intersection.hpp"
#include <memory>

#include "tetfront/volume/background_size.hpp"
#include "tetfront/volume/result.hpp"

namespace tetfront {

struct SizeField {
  enum class Kind {
    Coarsening,  ///< h from the face: cbrt((a^3 + b^3 + c^3) / 3) * k * sqrt(2/3)
    Constant,    ///< h = h0
    Graded,      ///< h = h0 + gradient * |x - centre|
    Background,  ///< h from a background mesh (mean edge lengths, interpolated)
  };
  Kind kind = Kind::Coarsening;
  double k = 1.0;
  double h0 = 0;
  double gradient = 0;
  Point3 centre{};
  std::shared_ptr<const BackgroundSize> background;  ///< for Kind::Background
};

enum class CandidateOrder { Distance, Quality };

struct AftOptions {
  PolicyKind predicates = PolicyKind::Exact;
  SizeField size;
  CandidateOrder order = CandidateOrder::Quality;
  /// The heap: faces by classes of area within this factor, along a Morton curve within a
  /// class (<= 1: strictly smallest area first, the paper's order).
  double heap_area_class = 1.2;
  double min_quality = 1e-2;            ///< never accept tets of lower q_T (degenerate)
  /// The quality demanded in the first round; each round that follows demands `relax` times
  /// less, down to min_quality (good tets first leave a better front for the hard places).
  /// 0.05 rather than 0.1: on cube_u_m107 the first stage then leaves 1,130 faces instead of
  /// 4,188, the repairs take out 8,552 tets instead of 36,027, and the whole method takes
  /// 13.8 instead of 17.1 us per tet, with q_min 0.052 and 99.86% of tets above 0.1.
  double first_round_quality = 0.05;
  double relax = 0.3;
  /// Faces whose shape caps the quality of any tet on them: the best tet on a needle or a cap
  /// of quality q_tri (4 sqrt(3) area / sum of squared edges) has q_T about 0.9 q_tri. An input
  /// face, or a face whose shortest edge is an input edge, with shape_scale * q_tri below
  /// kShapeReference has every quality threshold (rounds, min_quality, stars) scaled by
  /// shape_scale * q_tri / kShapeReference, so that its floor is min_quality / kShapeReference
  /// = 1/10 of q_tri with the defaults: its good tets are made where an absolute threshold
  /// would leave it to the fallback (0: absolute thresholds only). Measured on the corpus, 0.7
  /// gives a better q_min on some models but keeps fewer meshed than 1.
  double shape_scale = 1.0;
  /// The quality the shape scale is relative to (the first round's threshold when it was 0.1;
  /// kept apart from it so that the needles are treated as before).
  static constexpr double kShapeReference = 0.1;
  double vicinity = 1.0;                ///< finiteness rule, as a fraction of h
  /// Quality order: a new point's tet counts this fraction of its quality (existing points are
  /// preferred: fewer points, a front that closes).
  double new_point_weight = 0.6;
  /// When no candidate fits, new points at 1, 0.7 and 0.45 h on the normal are tried, kept off
  /// the front points by this fraction of h (0: no such fallback).
  double fallback_keep = 0.4;
  /// The search ball: the ideal tet's about its centre, this many times as large; the front is
  /// queried in the smallest ball holding it and the keep-off ball around the ideal point, and
  /// every front point in that ball is a candidate.
  double search_radius = 1.6;
  double min_front_dihedral_deg = 8;    ///< front check against acute front dihedral angles
  /// After the lowest threshold, a closing stage: no front dihedral check, new points nearer
  /// the face and at the centre of the points around, kept off only by rho.
  bool closing = true;
  int max_rounds = 50;                  ///< per advancing stage
  /// Work budget: the method stops (leaving the front it has) once it holds more than
  /// B = max_tets_per_face * N_F + 10^4 tets or has made more than 10 B + 10^7 conflict tests, so
  /// that a cascade of ever smaller tets (inputs whose face sizes differ by 10^4 and more) or a
  /// front that cannot advance ends instead of running on (0: no budget). Deterministic.
  double max_tets_per_face = 200;
  /// With the budget on, two signs of the same end come earlier:
  /// - testing without advancing: more than rate_after_tests conflict tests, at more than
  ///   max_tests_per_step per step on average (0: off). On the corpus the AFT closes, at most
  ///   90 per step; where it ran over the budget, 130 to 2,900 (cheese 1,060, turbine 206).
  ///   Of the models the AFT closes or stops within the budget, those past 6 * 10^6 tests
  ///   (bunny00, refined_elephant, armadillo) make at most 46 per step; at 6 * 10^6 instead of
  ///   10^7, turbine, sh2 and rotor stop 4 * 10^6 tests sooner, with the same meshes.
  double max_tests_per_step = 100;
  double rate_after_tests = 6e6;
  /// - the same, earlier and steeper: more than early_rate_after_tests conflict tests at more
  ///   than early_max_tests_per_step per step (0: off). No corpus model whose AFT closes or
  ///   stops within the budget passes it (shape.stl: 219 per step over its whole run); 15 that
  ///   ran to the budget do, 1-2.5 s sooner. aft+delaunay runs the AFT again without it (nor
  ///   max_repair_growth, nor skip_stalled_strict) where the whole domain then fails.
  double early_max_tests_per_step = 250;
  double early_rate_after_tests = 3e6;
  /// - ever smaller tets: with the coarsening size, a front of more than this many times N_F
  ///   + 10^4 faces (0: off, the default). Elsewhere on the corpus the front never grew past
  ///   2.5 N_F; in such cascades it reached 14-120 N_F (dino, femur, hand, mpi). At 4 the AFT
  ///   stops after 2.1 s instead of 8.1 s on hand and 7.9 s instead of 15.8 s on femur, but mpi's
  ///   fallback then fails (recovery runs out of rounds on the 10,722-face front it leaves), so
  ///   it is off. A size function may ask for a finer mesh than the surface, so the test is for
  ///   the coarsening size only.
  double max_front_per_face = 0;
  /// - a cascade in a repair cycle: a front of more than max_repair_growth times the faces of
  ///   the cavity the cycle opened, plus repair_growth_slack faces (max_repair_growth 0: off).
  ///   On the corpus (86 models) a cycle's front grew to at most 3.0 times its cavity
  ///   (armadillo, 114 -> 344 faces) where the AFT went on to close or to stop within the
  ///   budget; in the relaxed cycles that cascaded it grew 17-408 times (TR12J_OCC, dino,
  ///   femur, mpi, hand) and ran on to the budget, for up to 10 s of work that the fallback then
  ///   discards (it meshes the whole domain). aft+delaunay runs the AFT again without this
  ///   limit where that whole-domain attempt fails (mpi.off: see mesh_aft_delaunay).
  double max_repair_growth = 4;
  double repair_growth_slack = 1000;
  /// - repairs that keep failing: a repair cycle starts only while the cycles before it have
  ///   taken out at most max_removed_per_face * N_F + removed_slack tets (max_removed_per_face
  ///   0: off). On the corpus, where the AFT went on to close or to stop within the budget, the
  ///   repairs took out at most 12,431 tets (spool, N_F 1,294; armadillo 30,553 of N_F 52,000);
  ///   TR12J_OCC's took out 187,583 in 17 cycles and 10 s before its cascade, which the fallback
  ///   then discards (it meshes the whole domain). At 1 and 20,000 the AFT stops there after 7
  ///   cycles (4.3 s), dino after 13, homer after 9, with the same meshes from aft+delaunay,
  ///   which treats it as it treats a cascade (see max_repair_growth).
  double max_removed_per_face = 1;
  double removed_slack = 20000;
  /// Coarsening: a face's h is at least this fraction of the mean h of the front faces that
  /// share a vertex with it (0: the face's own h only).
  double size_smoothing = 1.0;
  /// Repair cycles when the front is stuck: the tets around the leftover are taken out and the
  /// larger cavity meshed again (0: the plain method, which stops where it is stuck). After
  /// the strict cycles, a cycle at the widest opening that repeats the one before (the same
  /// cavity opened, the same front left, by coordinates) ends them: the next would repeat it.
  int repairs = 24;
  /// In the first `strict_repairs` cycles (and the stage before them) no tet below
  /// first_round_quality is made; after them the thresholds relax down to min_quality.
  int strict_repairs = 16;
  /// A strict cycle at the widest opening that repeats the one before ends the strict cycles:
  /// the relaxed ones follow at once (false: all strict_repairs cycles are made).
  bool skip_stalled_strict = true;
  int max_repair_layers = 1;  ///< the widest opening: tets within this many layers of the front
  /// Pieces of a stuck front with at most this many faces are closed by a star from one point
  /// (one of their vertices, or a new point placed for the best worst quality) when every tet
  /// of it passes the exact checks (0: never).
  int star_faces = 256;
  bool profile = false;                 ///< time the phases (octree, intersections, updates)
};

/// Meshes the region bounded by a closed, outward front. The result's leftover front is closed
/// and outward of what is left; mesh.boundary lists the input faces the tets took, with their
/// labels. Statistics: tets, rounds, candidates, rejections by cause, predicate layers.
VolumeResult mesh_aft(const Front& front, const AftOptions& options);

}  // namespace tetfront
