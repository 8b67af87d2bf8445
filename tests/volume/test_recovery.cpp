// Geometry recovery (Algorithm 4) on its own: where it splits the input edges.

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <random>

#include "recovery.hpp"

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

// Recovery of 54 faces of mpi.off around a thin face that lies along its long edge (2e-5 wide,
// 10 long). Face points there, where edges cross it, lie next to the edge, in the way of its
// subsegment; its split puts an edge across the face again right beside it, and so on: one
// face took 650 points in 1000 rounds, and recovery failed. Once a face has taken
// onto_edges_after points, recovery starts again with such points put onto the subsegment.
TEST(Recovery, FacePointsNearlyOnAnEdgeGoOntoIt) {
  std::ifstream in(std::string(TETFRONT_TEST_DATA) + "/recovery/mpi_thin_face.txt");
  ASSERT_TRUE(in.good());
  std::string line;
  while (in.peek() == '#') std::getline(in, line);
  std::size_t nv = 0, nf = 0;
  in >> nv >> nf;
  std::vector<Point3> pts(nv);
  for (auto& p : pts) in >> p.x >> p.y >> p.z;
  std::vector<std::array<u32, 3>> faces(nf);
  for (auto& f : faces) in >> f[0] >> f[1] >> f[2];
  ASSERT_TRUE(in.good());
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
}

}  // namespace
}  // namespace tetfront::delaunay_detail
