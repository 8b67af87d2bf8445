// Geometry recovery (Algorithm 4) on its own: where it splits the input edges.

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <random>

#include "recovery.hpp"
#include "tetfront/mesh/io.hpp"

namespace tetfront::delaunay_detail {
namespace {

// Two input edges from one vertex at an angle of 1e-6 radians, of lengths 1 and 0.77 (the
// shape of mpi_triang.off's needle face and its neighbour), among random points that make
// recovery split both. A point on one edge lies within 1e-6 of the other. Split by halving,
// the points of the two edges do not lie side by side, and each is in the way of the other
// edge's subsegment around it, down to lengths of about 1e-6: about 2,000 edge points here.
// Split where the point in the way lies, at its distance from the common vertex, they pair up.
TEST(Recovery, NearlyCollinearEdgesAreSplitOnCommonSpheres) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {0.77, 0.77e-6, 0}, {0.5, -0.3, 0.2}, {0.4, 0.3, -0.2}};
    const std::vector<std::array<u32, 3>> faces = {{0, 1, 3}, {0, 2, 4}};
    for (int i = 0; i < 200; ++i) pts.push_back({0.5 + 0.7 * u(rng), 0.5 * u(rng), 0.5 * u(rng)});
    Recovery r(pts, faces, DelaunayMeshOptions{});
    ASSERT_NO_THROW(r.recover()) << "seed " << seed;
    EXPECT_LT(r.steiner_edges(), 100u) << "seed " << seed;
    EXPECT_LT(r.steiner_faces(), 20u) << "seed " << seed;
  }
}

// 54 faces of mpi.off around a thin face that lies along its long edge (2e-5 wide, 10 long).
struct ThinFaceExcerpt {
  std::vector<Point3> pts;
  std::vector<std::array<u32, 3>> faces;
};
ThinFaceExcerpt read_thin_face_excerpt() {
  ThinFaceExcerpt x;
  std::ifstream in(std::string(TETFRONT_TEST_DATA) + "/recovery/mpi_thin_face.txt");
  std::string line;
  while (in.peek() == '#') std::getline(in, line);
  std::size_t nv = 0, nf = 0;
  in >> nv >> nf;
  x.pts.resize(nv);
  for (auto& p : x.pts) in >> p.x >> p.y >> p.z;
  x.faces.resize(nf);
  for (auto& f : x.faces) in >> f[0] >> f[1] >> f[2];
  if (!in) x.faces.clear();
  return x;
}

// Face points on the thin face, where edges cross it, lie next to its long edge, in the way of
// the subsegment beside them; its split puts an edge across the face again right there, and so
// on: one face took 650 points in 1000 rounds, and recovery failed. Once a face has taken
// onto_edges_after points, recovery starts again with such points put onto the subsegment.
TEST(Recovery, FacePointsNearlyOnAnEdgeGoOntoIt) {
  const auto [pts, faces] = read_thin_face_excerpt();
  ASSERT_EQ(faces.size(), 54u);

  DelaunayMeshOptions never;
  never.onto_edges_after = 1u << 30;
  never.max_rounds = 300;
  Recovery stuck(pts, faces, never);
  EXPECT_THROW(stuck.recover(), std::runtime_error);
  EXPECT_GT(stuck.max_face_points(), 100u);

  DelaunayMeshOptions from_start;
  from_start.onto_edges_after = 0;
  Recovery r(pts, faces, from_start);
  ASSERT_NO_THROW(r.recover());
  EXPECT_LT(r.rounds(), 100);
  EXPECT_LT(r.max_face_points(), 20u);

  // The default: the first way until a face has taken 64 points, then the second.
  DelaunayMeshOptions o;
  Recovery first(pts, faces, o);
  EXPECT_THROW(first.recover(), FacePointsOnEdges);
  EXPECT_EQ(first.max_face_points(), o.onto_edges_after + 1);
  Recovery second(pts, faces, o, true);
  ASSERT_NO_THROW(second.recover());
  EXPECT_EQ(second.rounds(), r.rounds());
  EXPECT_EQ(second.steiner_edges() + second.steiner_faces(), r.steiner_edges() + r.steiner_faces());
}

// The 20 of those faces nearest the thin face's spot: here the first way finishes, and the
// second cycles (one face took 250 points in 1000 rounds), so it is not the default from the
// start; and a face with more than onto_edges_after points the second way gives up.
TEST(Recovery, OntoTheEdgesIsNotTheFirstWay) {
  auto [pts, faces] = read_thin_face_excerpt();
  ASSERT_EQ(faces.size(), 54u);
  const Point3 spot{-6.0240855, -10.0290886, -4.51987};
  std::erase_if(faces, [&](const std::array<u32, 3>& f) {
    return std::min({dist(pts[f[0]], spot), dist(pts[f[1]], spot), dist(pts[f[2]], spot)}) >= 5;
  });
  ASSERT_EQ(faces.size(), 20u);
  // Their points alone (each point is a vertex of the triangulation).
  std::vector<u32> local(pts.size(), kNone);
  std::vector<Point3> used;
  for (auto& f : faces)
    for (u32& v : f) {
      if (local[v] == kNone) local[v] = static_cast<u32>(used.size()), used.push_back(pts[v]);
      v = local[v];
    }
  pts = used;
  DelaunayMeshOptions o;
  Recovery first(pts, faces, o);
  ASSERT_NO_THROW(first.recover());
  EXPECT_LT(first.rounds(), 40);
  EXPECT_LE(first.max_face_points(), o.onto_edges_after);

  Recovery second(pts, faces, o, true);
  try {
    second.recover();
    ADD_FAILURE() << "the second way finished";
  } catch (const FacePointsOnEdges&) {
    ADD_FAILURE() << "the second way asked to start again";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gave up"), std::string::npos) << e.what();
  }
  EXPECT_EQ(second.max_face_points(), o.onto_edges_after + 1);
}

struct Prism {
  std::vector<Point3> pts;
  std::vector<std::array<u32, 3>> faces;
};
Prism read_prism(const std::string& name) {
  const TriangleSoup s = read_surface(std::string(TETFRONT_TEST_DATA) + "/recovery/" + name);
  Prism p{s.points, {}};
  for (const Triangle& t : s.triangles) p.faces.push_back({t.v[0].value, t.v[1].value, t.v[2].value});
  return p;
}

// A prism over a regular 7-gon turned off the axes (DelaunayMesh.PrismsTurnedOffTheAxes): a
// face's centroid, no edge crossing it, is asked for a second time. Without points into the
// holes of its cover recovery gives up there; with them it finishes.
TEST(Recovery, PointsIntoHolesOfACover) {
  const auto [pts, faces] = read_prism("prism7_turned.off");
  ASSERT_EQ(faces.size(), 24u);
  DelaunayMeshOptions no_holes;
  no_holes.max_hole_points = 0;
  Recovery stuck(pts, faces, no_holes);
  try {
    stuck.recover();
    ADD_FAILURE() << "recovered without points in holes";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fell on a vertex of input face"), std::string::npos) << e.what();
  }
  Recovery r(pts, faces, DelaunayMeshOptions{});
  ASSERT_NO_THROW(r.recover());
  EXPECT_GT(r.hole_points(), 0u);
  EXPECT_NO_THROW(r.classify());
}

// A prism over a regular 7-gon, its caps fans, turned off the axes: each side and cap is
// coplanar only to rounding. Face by face, a flat cell between a face's points and a
// neighbour's (both within rounding of the plane) counts as no layer, so two layers of the
// face's triangulation are both in its cover, or, the other way, a cell across the edge the
// two share hides the face's part there; the face's centroid is asked for again, and its
// points into holes do not close the cover. With the faces coplanar to rounding joined into
// patches, such cells are flat on the patch, and an edge between patch points across a
// subsegment inside the patch splits it there (in_plane_crossing): recovered.
TEST(Recovery, PatchesOfFacesCoplanarToRounding) {
  const auto [pts, faces] = read_prism("prism7_turned_b.off");
  ASSERT_EQ(faces.size(), 24u);
  const DelaunayMeshOptions o;
  Recovery apart(pts, faces, o);
  EXPECT_EQ(apart.patch_joins(), 0u);
  EXPECT_THROW(apart.recover(), std::runtime_error);
  Recovery joined(pts, faces, o, false, true);
  EXPECT_EQ(joined.patch_joins(), 15u);
  ASSERT_NO_THROW(joined.recover());
  EXPECT_NO_THROW(joined.classify());
  EXPECT_EQ(joined.hole_points(), 0u);

  // Faces bent by more than rounding are not joined: the caps lifted at their centres by
  // 1e-9 of the prism's size (vertex 0 of each fan, the common vertex, moved off the plane).
  std::vector<Point3> bent = pts;
  for (u32 v : {faces[0][0], faces[5][0]}) bent[v].x += 1e-9;
  Recovery few(bent, faces, o, false, true);
  EXPECT_EQ(few.patch_joins(), 7u);
}

}  // namespace
}  // namespace tetfront::delaunay_detail
