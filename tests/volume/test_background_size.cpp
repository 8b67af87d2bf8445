// The background-mesh size field: vertex sizes are mean edge lengths, interpolated linearly
// inside the background mesh and taken from the nearest vertex outside; the AFT meshes to it.

#include <gtest/gtest.h>

#include <cmath>

#include "tetfront/mesh/certificate.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/aft.hpp"
#include "tetfront/volume/background_size.hpp"

namespace tetfront {
namespace {

/// One tet with its corner at the origin: edges 1, 1, 1, sqrt 2 (x3).
TetMesh corner_tet() {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.tets = {{VertexId(0), VertexId(1), VertexId(2), VertexId(3)}};
  m.region = {1};
  return m;
}

TEST(BackgroundSize, VertexSizesAreMeanEdgeLengths) {
  const BackgroundSize b(corner_tet());
  EXPECT_DOUBLE_EQ(b.vertex_size(0), 1.0);
  const double other = (1 + 2 * std::sqrt(2.0)) / 3;
  for (int v = 1; v < 4; ++v) EXPECT_DOUBLE_EQ(b.vertex_size(v), other);
  EXPECT_NEAR(b.at({0, 0, 0}), 1.0, 1e-15);
  EXPECT_NEAR(b.at({1, 0, 0}), other, 1e-15);
}

TEST(BackgroundSize, InterpolatesLinearlyInsideAndTakesTheNearestVertexOutside) {
  const BackgroundSize b(corner_tet());
  const double other = (1 + 2 * std::sqrt(2.0)) / 3;
  // The centroid: the mean of the four vertex sizes.
  EXPECT_NEAR(b.at({0.25, 0.25, 0.25}), (1 + 3 * other) / 4, 1e-14);
  // Half way along the edge from the origin to (1, 0, 0).
  EXPECT_NEAR(b.at({0.5, 0, 0}), (1 + other) / 2, 1e-14);
  // Outside: nearest vertex.
  EXPECT_NEAR(b.at({-3, -3, -3}), 1.0, 1e-15);
  EXPECT_NEAR(b.at({5, 0.1, 0}), other, 1e-15);
}

TEST(BackgroundSize, RejectsAMeshWithoutTets) {
  TetMesh m = corner_tet();
  m.tets.clear();
  EXPECT_THROW(BackgroundSize{m}, std::invalid_argument);
}

TEST(BackgroundSize, TheAftMeshesToIt) {
  // The background: the AFT's own mesh of a coarse box; the result follows its sizes, is
  // certified and closed.
  const TriangleSoup coarse = make_box(3);
  AftOptions o;
  o.size.k = 1.0;
  const VolumeResult bg = mesh_aft(coarse, o);
  ASSERT_TRUE(bg.leftover.triangles.empty());
  AftOptions f;
  f.size.kind = SizeField::Kind::Background;
  f.size.background = std::make_shared<const BackgroundSize>(bg.mesh);
  const TriangleSoup box = make_box(3);
  const VolumeResult r = mesh_aft(box, f);
  const Certificate c = certify_partial(r.mesh, r.leftover, box);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_TRUE(r.leftover.triangles.empty());
  // Sizes like the background's: tet counts within a factor 2.
  EXPECT_GT(r.mesh.tets.size(), bg.mesh.tets.size() / 2);
  EXPECT_LT(r.mesh.tets.size(), bg.mesh.tets.size() * 2);
  AftOptions missing;
  missing.size.kind = SizeField::Kind::Background;
  EXPECT_THROW(mesh_aft(box, missing), std::invalid_argument);
}

}  // namespace
}  // namespace tetfront
