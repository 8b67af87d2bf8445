// Geometry recovery (Algorithm 4) on its own: where it splits the input edges.

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tetfront::delaunay_detail
