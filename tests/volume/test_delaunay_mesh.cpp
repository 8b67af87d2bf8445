// The Delaunay method (geometry and boundary conformity recovery) and the AFT + Delaunay pipeline:
// every result passes the full certificate against the input (positive tets, faces shared
// properly, the boundary the input triangles bit for bit, the volume), with the surface kept:
// boxes (their square diagonals are never Delaunay edges, so Steiner points go on the edges and
// must come off them again), spheres, a dented box (non-convex), a box with a box-shaped cavity
// (nested surfaces), the Schönhardt polyhedron (no triangulation without Steiner points), and the
// cavities the paper's plain AFT leaves (thin, non-manifold, touching themselves).

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <string>
#include <thread>
#include <type_traits>

#include "support/meshes.hpp"
#include "tetfront/kernel/cancel.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/mesh/io.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/delaunay_mesh.hpp"
#include "tetfront/volume/result.hpp"

namespace tetfront {
namespace {

void expect_certified(const TriangleSoup& s, const VolumeResult& r, const char* what) {
  const Certificate c = certify(r.mesh, s);
  EXPECT_TRUE(c.valid) << what << ": " << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_TRUE(r.surface_kept) << what;
  EXPECT_TRUE(r.leftover.triangles.empty()) << what;
}

/// make_box(n) with the top face's inner vertices pushed down: a non-convex box.
TriangleSoup dented_box(int n, double depth) {
  TriangleSoup s = make_box(n);
  for (Point3& p : s.points)
    if (p.z == 1 && p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1)
      p.z = 1 - depth * std::sin(3.14159265358979 * p.x) * std::sin(3.14159265358979 * p.y);
  return s;
}

/// A box of side 3 around the unit cube, the cube bounding a cavity (inward oriented).
TriangleSoup box_with_cavity() {
  TriangleSoup outer = make_box(3), inner = make_box(2);
  for (Point3& p : outer.points) p = {3 * p.x - 1, 3 * p.y - 1, 3 * p.z - 1};
  const auto offset = static_cast<std::uint32_t>(outer.points.size());
  outer.points.insert(outer.points.end(), inner.points.begin(), inner.points.end());
  for (Triangle t : inner.triangles) {
    std::swap(t.v[1], t.v[2]);
    for (VertexId& v : t.v) v = VertexId(v.value + offset);
    t.label = 7;
    outer.triangles.push_back(t);
  }
  return outer;
}

TEST(DelaunayMesh, BoxesNeedSteinerPointsOnTheirEdgesAndLoseThemAgain) {
  for (int n : {1, 2, 5}) {
    const TriangleSoup s = make_box(n);
    const VolumeResult r = mesh_delaunay(s);
    expect_certified(s, r, "box");
    EXPECT_GT(r.stats.at("steiner_on_edges"), 0) << n;
    EXPECT_EQ(r.stats.at("steiner_left_on_surface"), 0) << n;
    EXPECT_GT(r.mesh.points.size(), s.points.size()) << n;  // they stay, inside
  }
}

TEST(DelaunayMesh, SpheresDentedBoxAndCavity) {
  for (int level : {1, 3}) {
    const TriangleSoup s = make_icosphere(level);
    expect_certified(s, mesh_delaunay(s), "sphere");
  }
  const TriangleSoup dent = dented_box(6, 0.4);
  expect_certified(dent, mesh_delaunay(dent), "dented box");
  const TriangleSoup hole = box_with_cavity();
  const VolumeResult r = mesh_delaunay(hole);
  expect_certified(hole, r, "box with a cavity");
  // The cavity's labels stay on its faces.
  std::size_t inner = 0;
  for (const Triangle& t : r.mesh.boundary) inner += t.label == 7;
  EXPECT_EQ(inner, 48u);
}

TEST(DelaunayMesh, SchoenhardtPolyhedron) {
  const TriangleSoup s = test::schoenhardt();
  ASSERT_EQ(s.triangles.size(), 8u);
  const VolumeResult r = mesh_delaunay(s);
  expect_certified(s, r, "Schoenhardt");
  EXPECT_GT(r.mesh.points.size(), s.points.size());
}

// Fans of needle triangles: the points recovery puts on their edges sit in stars that no one
// point sees (slivers along the edges, the points an ulp off the edges' lines). When moving
// points makes no more progress, such a star is meshed afresh without its point, or the point
// is collapsed onto a neighbour on the same edge; the surface is kept on all 48 prisms (without
// those last resorts and at placement_floor = 0, 3 of them kept Steiner points on their
// surface; at the default floor the last resorts are rarely needed: see the next test).
TEST(DelaunayMesh, FanPrismsKeepTheirSurface) {
  for (int n : {12, 20})
    for (double h : {0.1, 0.5, 2.0})
      for (int seed = 0; seed < 4; ++seed)
        for (double ry : {1.0, 0.4}) {
          const TriangleSoup s = test::fan_prism(n, h, seed, ry);
          const VolumeResult r = mesh_delaunay(s);
          const std::string what = "prism n " + std::to_string(n) + " h " + std::to_string(h) +
                                   " seed " + std::to_string(seed) + " ry " + std::to_string(ry);
          expect_certified(s, r, what.c_str());
        }
}

// Prisms over a regular 7-gon and 8-gon, their caps fans from one vertex, turned off the axes
// (tests/data/recovery/prism{7,8}_turned.off, by the rotation of scripts/transform-corpus with
// other angles): each cap and each side is coplanar only to rounding, and the caps' points are
// cocircular, the sides' four too. Steiner points rounded off those planes leave a face's cover
// with holes and layers that no edge crosses exactly. On the 7-gon a face's point (its
// centroid, no edge crossing it) is asked for again: recovery used to give up there, and now
// puts points into the holes of that face's cover instead. On the 8-gon a needle of three
// points of one edge was counted in a cover (two of its faces then held an edge twice): no
// face on one edge alone is part of a cover now. (Of 84 such prisms, 5- to 16-gons, the
// Delaunay method meshed 39 before those two, 52 with them, and all 84 with the patches below;
// the AFT closes all.)
TEST(DelaunayMesh, PrismsTurnedOffTheAxes) {
  const std::string dir = std::string(TETFRONT_TEST_DATA) + "/recovery/";
  const TriangleSoup p7 = read_surface(dir + "prism7_turned.off");
  ASSERT_EQ(p7.triangles.size(), 24u);
  // (Without points in holes recovery fails on it: Recovery.PointsIntoHolesOfACover.)
  const VolumeResult r7 = mesh_delaunay(p7);
  expect_certified(p7, r7, "7-gon prism");
  EXPECT_GT(r7.stats.at("hole_points"), 0);
  EXPECT_LE(r7.stats.at("hole_points"), DelaunayMeshOptions{}.max_hole_points);
  EXPECT_EQ(r7.stats.at("patch_joins"), 0);
  DelaunayMeshOptions no_holes;
  no_holes.max_hole_points = 0;

  const TriangleSoup p8 = read_surface(dir + "prism8_turned.off");
  ASSERT_EQ(p8.triangles.size(), 28u);
  const VolumeResult r8 = mesh_delaunay(p8, no_holes);
  expect_certified(p8, r8, "8-gon prism");
  EXPECT_EQ(r8.stats.at("hole_points"), 0);
  EXPECT_EQ(r8.stats.at("patch_joins"), 0);

  // The 7-gon turned another way: recovery face by face fails (Recovery.PatchesOfFacesCoplanar
  // ToRounding), and the method recovers again with the faces coplanar to rounding joined into
  // patches: the 7 sides' two triangles each and the caps' 5, 7 + 2 * 4 joins.
  const TriangleSoup q7 = read_surface(dir + "prism7_turned_b.off");
  const VolumeResult rq = mesh_delaunay(q7);
  expect_certified(q7, rq, "7-gon prism, turned the other way");
  EXPECT_EQ(rq.stats.at("patch_joins"), 15);
}

// Both last resorts, a collapse and a star meshed afresh, on a prism where a point has no room
// when the points are moved wherever valid at once (placement_floor = 0); a few points stay on
// the surface there, and the split mesh certifies as a refinement of it. At the default floor
// the points with room go first, neither resort is needed, the surface is kept, and the worst
// tet before sliver removal is better by orders of magnitude (three asked for here). Sliver
// removal then brings it to 4e-3. (fan_prism(20, 2.0, 1, 0.4) until recovery split edges beside
// the point in the way: its points now all find room.)
TEST(DelaunayMesh, LastResortsAndPlacementFloor) {
  const TriangleSoup s = test::fan_prism(32, 3.0, 2, 0.4);
  DelaunayMeshOptions at_once;
  at_once.placement_floor = 0;
  const VolumeResult r0 = mesh_delaunay(s, at_once);
  EXPECT_TRUE(r0.surface_split);
  const Certificate c0 = certify_result(r0, s);
  EXPECT_TRUE(c0.valid) << (c0.problems.empty() ? "" : c0.problems.front());
  EXPECT_EQ(c0.off_surface, 0u);
  EXPECT_GT(r0.stats.at("steiner_collapsed"), 0);
  EXPECT_GT(r0.stats.at("steiner_stars_remeshed"), 0);
  const VolumeResult r = mesh_delaunay(s);
  expect_certified(s, r, "default floor");
  EXPECT_EQ(r.stats.at("steiner_collapsed"), 0);
  EXPECT_EQ(r.stats.at("steiner_stars_remeshed"), 0);
  // (A split result is not given to sliver removal: its mesh is the one before it.)
  EXPECT_EQ(r0.stats.count("q_min_before_improve"), 0u);
  EXPECT_GT(r.stats.at("q_min_before_improve"), 1e3 * quality_report(r0.mesh).q_min);
  EXPECT_GT(quality_report(r.mesh).q_min, 1e-3);
}

// A prism with needles in its caps where some Steiner points stay on the surface and one is
// collapsed. A point the conformity recovery has moved off the surface is interior from then
// on: before, a later collapse could take a neighbour on the same input edge onto it (the
// recovery still had it on that edge), and the boundary got faces off the surface (the
// refinement certificate rejected the result). Now the split result certifies.
// (That is with placement_floor = 0; at the default floor every point comes off. The prism over
// 32 random angles that showed it keeps its surface at floor 0 since recovery splits edges
// beside the point in the way.)
TEST(DelaunayMesh, NothingCollapsesOntoAPointMovedOffTheSurface) {
  const TriangleSoup s = test::fan_prism(40, 1.0, 0, 0.2);
  DelaunayMeshOptions at_once;
  at_once.placement_floor = 0;
  const VolumeResult r = mesh_delaunay(s, at_once);
  EXPECT_TRUE(r.surface_split);
  EXPECT_GT(r.stats.at("steiner_collapsed"), 0);
  const Certificate c = certify_result(r, s);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_EQ(c.off_surface, 0u);
  expect_certified(s, mesh_delaunay(s), "default floor");
}

// The third last resort: the interior points around a point that cannot move are moved to make
// room for it. At the default floor's decades it is rarely needed; with a single floor of 1e-15
// this prism over 32 random angles takes it (sliver removal off, for time). The points it moves
// keep every tet positive: the mesh certifies, its surface kept. (Which prism takes it changes
// with the rest of the method: seed 4 until conformity stopped trying other triangulations of a
// point's polygons at a floor, then 40 angles of seed 1 with refinement's former cap, 4 N_V +
// 1000, until recovery split edges beside the point in the way.)
TEST(DelaunayMesh, RoomMadeAroundAStuckPointKeepsTheMeshValid) {
  const TriangleSoup s = test::random_fan_prism(32, 0.3, 7);
  DelaunayMeshOptions o;
  o.placement_floor = 1e-15;
  o.improve_quality = 0;
  o.max_refine_points = 4 * s.points.size() + 1000;
  const VolumeResult r = mesh_delaunay(s, o);
  EXPECT_GT(r.stats.at("steiner_stars_smoothed"), 0);
  expect_certified(s, r, "room made");
  o.placement_floor = 0;
  EXPECT_EQ(mesh_delaunay(s, o).stats.at("steiner_stars_smoothed"), 0);
}

TEST(DelaunayMesh, RefinementInsideLiftsTheWorstTet) {
  // The paper's method uses only the surface's points: slivers between them stay. Refinement
  // adds circumcentres inside; no surface face is lost (the certificate says so).
  const TriangleSoup s = make_icosphere(3);
  DelaunayMeshOptions paper;
  paper.refine_quality = 0;
  const VolumeResult plain = mesh_delaunay(s, paper), refined = mesh_delaunay(s);
  expect_certified(s, plain, "sphere, no refinement");
  expect_certified(s, refined, "sphere, refined");
  EXPECT_EQ(plain.stats.at("refinement_points"), 0);
  EXPECT_GT(refined.stats.at("refinement_points"), 0);
  const double q0 = quality_report(plain.mesh).q_min, q1 = quality_report(refined.mesh).q_min;
  EXPECT_LT(q0, 0.05);
  EXPECT_GT(q1, 0.1);
}

TEST(DelaunayMesh, Deterministic) {
  const TriangleSoup s = dented_box(5, 0.3);
  const VolumeResult a = mesh_delaunay(s), b = mesh_delaunay(s);
  EXPECT_EQ(a.mesh.points, b.mesh.points);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
}

TEST(DelaunayMesh, RefusesRepeatedVertices) {
  TriangleSoup s = make_box(1);
  s.points.push_back(s.points[0]);
  s.triangles[0].v[0] = VertexId(static_cast<std::uint32_t>(s.points.size() - 1));
  EXPECT_THROW(mesh_delaunay(s), std::invalid_argument);
  EXPECT_THROW(mesh_delaunay(TriangleSoup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                                          {{{VertexId(0), VertexId(1), VertexId(2)}, 0}}}),
               std::invalid_argument);
}

TEST(AftDelaunay, MeshesWhatThePlainAftLeaves) {
  AftOptions plain;  // the paper's method alone: it leaves cavities
  plain.repairs = 0;
  plain.star_faces = 0;
  plain.size.k = 1.2;
  for (const TriangleSoup& s : {make_box(13), make_icosphere(4), dented_box(10, 0.4)}) {
    const VolumeResult aft = mesh_aft(s, plain);
    ASSERT_GT(aft.leftover.triangles.size(), 0u) << "the test needs a leftover";
    const VolumeResult r = mesh_aft_delaunay(s, plain);
    expect_certified(s, r, "aft+delaunay");
    EXPECT_GT(r.stats.at("delaunay_tets"), 0);
    // The AFT's tets that were not taken back are in the result unchanged.
    EXPECT_GE(r.mesh.tets.size(), r.stats.at("delaunay_tets"));
  }
}

// The pipeline's last attempt is the Delaunay method on the input as given, so it fails only
// where the method alone fails: on small prisms one layer of the AFT's tets already is the whole
// domain, and the same surface renumbered by the cavity code lost the prism n = 12, h = 0.1,
// seed 2, ry = 0.4 (Steiner points left on its surface). (All 48 prisms of the sweep above are
// meshed; four here, the AFT on needle caps takes a second each.)
TEST(AftDelaunay, FanPrisms) {
  for (int n : {12})
    for (double h : {0.1})
      for (int seed = 0; seed < 4; ++seed)
        for (double ry : {0.4}) {
          const TriangleSoup s = test::fan_prism(n, h, seed, ry);
          const VolumeResult r = mesh_aft_delaunay(s, AftOptions{});
          const std::string what = "prism n " + std::to_string(n) + " h " + std::to_string(h) +
                                   " seed " + std::to_string(seed) + " ry " + std::to_string(ry);
          expect_certified(s, r, what.c_str());
        }
}

// Prisms over random points on a circle: needle fans in the caps, with edges down to 1e-3 of the
// radius. No tet on a needle reaches min_quality, so with absolute thresholds the AFT leaves the
// caps to the Delaunay method, which cannot take its Steiner points off those edges (these
// prisms were refused). With each face's thresholds scaled by its own shape (shape_scale) the
// AFT closes them alone, and the worst tet is about the needles' own quality.
TEST(AftDelaunay, RandomFanPrismsAreClosedByTheAdvancingFront) {
  for (const auto& [n, seed] : {std::pair{40, 2u}, std::pair{64, 2u}}) {
    const TriangleSoup s = test::random_fan_prism(n, 0.5, seed);
    const std::string what = "random prism n " + std::to_string(n) + " seed " + std::to_string(seed);
    if (n == 40) {  // (3 s)
      AftOptions absolute;
      absolute.shape_scale = 0;
      EXPECT_GT(mesh_aft(s, absolute).leftover.triangles.size(), 0u) << what;
    }
    const VolumeResult r = mesh_aft_delaunay(s, AftOptions{});
    expect_certified(s, r, what.c_str());
    EXPECT_EQ(r.stats.at("delaunay_tets"), 0) << what;
    EXPECT_GT(quality_report(r.mesh).q_min, 1e-5) << what;
  }
}

// A prism over 128 random points on a circle: the AFT leaves its needle fans, and recovery
// needs more Steiner points on the fans' edges than the cap of 20 per surface vertex + 1000
// that refused all six seeds 1-6 (now all meshed, 6,644-10,400 points, in 4-7 s each; this
// one needs the fewest).
TEST(AftDelaunay, NeedleFanPrismsOf128PointsAreMeshed) {
  const TriangleSoup s = test::random_fan_prism(128, 0.5, 6);
  const VolumeResult r = mesh_aft_delaunay(s, AftOptions{});
  expect_certified(s, r, "random prism n 128 seed 6");
  EXPECT_GT(r.stats.at("delaunay_steiner_on_edges"), 20 * 256 + 1000);
  EXPECT_LE(r.stats.at("delaunay_steiner_on_edges"), double(default_steiner_cap(256)));
  EXPECT_GT(quality_report(r.mesh).q_min, 1e-5);
}

// A prism with needle fans in its caps (tests/data/io/good/needle_prism.off) that keeps Steiner
// points on its surface in every attempt: refused, or with split_surface a valid mesh whose
// boundary refines the surface.
// (With placement_floor = 0, the recovery without its room-making: at the default an attempt
// keeps the surface. And with the AFT's first round at 0.1, as before 0.05 became the default:
// at 0.05 the AFT leaves a cavity that the recovery at floor 0 can take.)
TEST(AftDelaunay, SplitSurfaceWhereNoAttemptKeepsIt) {
  const TriangleSoup s = test::fan_prism(28, 1.0, 0, 0.2);
  AftOptions aft;
  aft.first_round_quality = 0.1;
  DelaunayMeshOptions at_once;
  at_once.placement_floor = 0;
  EXPECT_THROW(mesh_aft_delaunay(s, aft, at_once), std::runtime_error);
  EXPECT_TRUE(mesh_aft_delaunay(s, aft).surface_kept);
  DelaunayMeshOptions split = at_once;
  split.split_surface = true;
  const VolumeResult r = mesh_aft_delaunay(s, aft, split);
  EXPECT_FALSE(r.surface_kept);
  EXPECT_TRUE(r.surface_split);
  EXPECT_GT(r.stats.at("delaunay_steiner_left_on_surface"), 0);
  const Certificate c = certify_refinement(r.mesh, s);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_GT(c.split_triangles, 0u);
  EXPECT_FALSE(certify(r.mesh, s).valid);
  // The boundary listed with the mesh is its boundary, with the surface's labels.
  EXPECT_EQ(r.mesh.boundary.size(), boundary_of(r.mesh).triangles.size());
  for (const Triangle& t : r.mesh.boundary) EXPECT_EQ(t.label, 1);
}

// A cavity mesh with points left on the cavity's faces between it and the AFT's tets splits
// those faces on one side only: such an attempt is no split candidate (the merged mesh would not
// conform); the pipeline takes another. (The prism over 32 random angles, 1 high, where the
// first split attempt was such a one keeps its surface at floor 0 since recovery splits edges
// beside the point in the way; this prism does not.)
TEST(AftDelaunay, SplitSurfaceOnlyWhereTheMergedMeshConforms) {
  const TriangleSoup s = test::fan_prism(28, 2.0, 3, 0.2);
  DelaunayMeshOptions split;
  split.placement_floor = 0;  // at the default floor an attempt keeps the surface
  split.split_surface = true;
  const VolumeResult r = mesh_aft_delaunay(s, AftOptions{}, split);
  ASSERT_TRUE(r.surface_split);
  const Certificate c = certify_refinement(r.mesh, s);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_EQ(c.off_surface, 0u);
}

// An AFT stopped by its work budget leaves a large ragged front: the whole domain is tried first
// and kept when it keeps the surface. (Here the cavity first, whole_first_over_budget = false,
// takes 42 s: the attempt on the leftover's cavity fails after 40 s, and one layer more is the
// whole domain.)
TEST(AftDelaunay, OverBudgetTriesTheWholeDomainFirst) {
  const TriangleSoup s = make_box(30);  // 10,800 faces: some 30,000 tets
  AftOptions o;
  o.max_tets_per_face = 1e-9;  // the floor of the budget: 10^4 tets
  o.repairs = 0;
  const VolumeResult r = mesh_aft_delaunay(s, o);
  expect_certified(s, r, "over budget");
  EXPECT_EQ(r.stats.at("over_budget"), 1);
  EXPECT_EQ(r.stats.at("delaunay_layers"), 1 << 30);  // the whole domain
  EXPECT_EQ(r.mesh.tets.size(), mesh_delaunay(s).mesh.tets.size());
}

// An AFT stopped early, by a cascade in its repairs (AftOptions::max_repair_growth), by testing
// far more than it advances (early_max_tests_per_step) or by repairs that took out too many tets
// (max_removed_per_face): the whole domain is the first attempt, and kept when it keeps the
// surface (the Delaunay method's own mesh). Where it fails (here recovery is capped at one
// round, too few for the box's edges), the AFT runs again without these rules and the fallback
// takes what that leaves (here nothing: the same mesh as with the rules off).
// With whole_in_parallel (the default) the whole domain's attempt runs on a second thread
// beside the AFT: the same meshes, whether it is taken (and its time overlaps the AFT's) or fails.
TEST(AftDelaunay, AnAftStoppedEarlyTriesTheWholeDomainThenTheAftAgain) {
  const TriangleSoup s = make_box(8);
  const bool two_cores = std::thread::hardware_concurrency() > 1;
  // The time accounted to the AFT and the attempts fits in the run's: side by side, each alone.
  auto times_fit = [](const VolumeResult& r) {
    const double aft = r.stats.at("aft_seconds"), fallback = r.stats.at("fallback_seconds");
    return r.stats.count("whole_in_parallel") ? std::max(aft, fallback) <= r.stats.at("seconds")
                                              : aft + fallback <= r.stats.at("seconds");
  };
  AftOptions off;
  off.size.k = 1.2;
  off.max_repair_growth = 0;
  off.early_max_tests_per_step = 0;
  off.max_removed_per_face = 0;
  AftOptions cascade = off;
  cascade.max_repair_growth = 1;
  cascade.repair_growth_slack = 0;
  AftOptions testing = off;  // box(8) makes some 20 conflict tests per step
  testing.early_max_tests_per_step = 5;
  testing.early_rate_after_tests = 1e4;
  AftOptions removals = off;  // any tet taken out by a repair ends the repairs
  removals.max_removed_per_face = 1e-9;
  removals.removed_slack = 0;
  DelaunayMeshOptions capped;
  capped.max_rounds = 1;
  EXPECT_THROW(mesh_delaunay(s, capped), std::runtime_error);
  const VolumeResult plain = mesh_aft_delaunay(s, off, capped);
  expect_certified(s, plain, "both rules off");
  const VolumeResult whole = mesh_delaunay(s);  // the Delaunay method's own mesh
  for (const bool parallel : {true, false})
    for (const auto& [o, rule] : {std::pair{cascade, "repair_cascade"}, std::pair{testing, "early_test_rate"},
                                  std::pair{removals, "repair_removals"}}) {
      const std::string stat = rule;
      const std::string what = stat + (parallel ? ", whole domain in parallel" : ", in turn");
      DelaunayMeshOptions d, d_capped = capped;
      d.whole_in_parallel = d_capped.whole_in_parallel = parallel;
      const VolumeResult r = mesh_aft_delaunay(s, o, d);
      expect_certified(s, r, what.c_str());
      EXPECT_EQ(r.stats.at(stat), 1) << what;
      EXPECT_EQ(r.stats.at("delaunay_layers"), 1 << 30) << what;  // the whole domain
      EXPECT_TRUE(r.mesh.tets == whole.mesh.tets) << what;
      EXPECT_TRUE(r.mesh.points == whole.mesh.points) << what;
      EXPECT_EQ(r.stats.count("aft_runs"), 0u) << what;
      EXPECT_EQ(r.stats.at("fallback_attempts"), 1) << what;
      EXPECT_EQ(r.stats.count("whole_in_parallel"), parallel && two_cores ? 1u : 0u) << what;
      EXPECT_TRUE(times_fit(r)) << what;

      const VolumeResult again = mesh_aft_delaunay(s, o, d_capped);
      expect_certified(s, again, what.c_str());
      EXPECT_EQ(again.stats.at("aft_runs"), 2) << what;
      // The whole domain (failed), then the rerun's leftover: none, so no attempt.
      EXPECT_EQ(again.stats.at("fallback_attempts"), 1) << what;
      EXPECT_GT(again.stats.at("fallback_seconds"), 0) << what;
      EXPECT_EQ(again.stats.count("whole_in_parallel"), parallel && two_cores ? 1u : 0u) << what;
      EXPECT_TRUE(times_fit(again)) << what;
      EXPECT_EQ(again.stats.at(stat), 0) << what;
      EXPECT_TRUE(again.mesh.tets == plain.mesh.tets) << what;
    }
}

// The whole domain's attempt, started beside the AFT, is cancelled where the AFT leaves nothing
// (or a cavity's attempt is kept): no trace of it in the result.
TEST(AftDelaunay, AWholeDomainNotNeededIsCancelled) {
  const TriangleSoup s = make_box(8);
  DelaunayMeshOptions in_turn;
  in_turn.whole_in_parallel = false;
  const VolumeResult a = mesh_aft_delaunay(s, AftOptions{}), b = mesh_aft_delaunay(s, AftOptions{}, in_turn);
  expect_certified(s, a, "parallel");
  EXPECT_TRUE(a.mesh.tets == b.mesh.tets);
  EXPECT_TRUE(a.mesh.points == b.mesh.points);
  EXPECT_EQ(a.stats.count("whole_in_parallel"), 0u);
  EXPECT_EQ(a.stats.at("fallback_attempts"), b.stats.at("fallback_attempts"));
}

// Cancellation: a thread holding a CancelScope on a set flag stops the Delaunay method with
// Cancelled, which is no std::exception (so the method's own handlers do not take it for a
// failed step); the flag clear, or on a thread without a scope, the method runs as ever.
static_assert(!std::is_base_of_v<std::exception, Cancelled>);
TEST(Cancel, ASetFlagStopsTheDelaunayMethod) {
  const TriangleSoup s = make_box(8);
  const VolumeResult alone = mesh_delaunay(s);
  std::atomic<bool> flag{false};
  bool cancelled = false, same = false;
  std::thread([&] {
    const CancelScope scope(flag);
    same = mesh_delaunay(s).mesh.tets == alone.mesh.tets;  // clear: runs to the end
    flag = true;
    try {
      mesh_delaunay(s);
    } catch (const Cancelled&) {
      cancelled = true;
    }
  }).join();
  EXPECT_TRUE(same);
  EXPECT_TRUE(cancelled);
  EXPECT_NO_THROW(throw_if_cancelled());  // this thread has no scope
  EXPECT_TRUE(mesh_delaunay(s).mesh.tets == alone.mesh.tets);
}

TEST(AftDelaunay, NothingLeftNothingAdded) {
  const TriangleSoup s = make_icosphere(3);
  const VolumeResult aft = mesh_aft(s, AftOptions{});
  ASSERT_EQ(aft.leftover.triangles.size(), 0u);
  const VolumeResult r = mesh_aft_delaunay(s, AftOptions{});
  EXPECT_EQ(r.mesh.tets, aft.mesh.tets);
  EXPECT_EQ(r.stats.at("delaunay_tets"), 0);
  EXPECT_EQ(r.stats.at("fallback_attempts"), 0);
  EXPECT_EQ(r.stats.at("fallback_seconds"), 0);
  EXPECT_GT(r.stats.at("aft_seconds"), 0);
}

}  // namespace
}  // namespace tetfront
