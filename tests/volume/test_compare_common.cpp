// The conversion every comparison mesher's output goes through: it orients tets, matches the
// output to the input by exact coordinates and decides surface_kept by checking. Fed known
// meshes (the Kuhn cube) with the defects a foreign mesher could have, it must report each.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "common.hpp"
#include "support/meshes.hpp"
#include "tetfront/mesh/certificate.hpp"

namespace tetfront {
namespace {

/// The Kuhn cube as a foreign mesher's output: shuffled point order (reversed), every tet
/// negatively oriented, and the surface it must keep.
struct Case {
  TriangleSoup surface;
  compare::ForeignMesh out;
};

Case kuhn_case(int n) {
  const TetMesh m = test::kuhn_cube(n);
  Case c;
  c.surface = boundary_of(m);
  const std::uint32_t np = std::uint32_t(m.points.size());
  c.out.points.assign(m.points.rbegin(), m.points.rend());
  for (const auto& t : m.tets)
    c.out.tets.push_back({np - 1 - t[0].value, np - 1 - t[1].value, np - 1 - t[3].value,
                          np - 1 - t[2].value});
  return c;
}

TEST(CompareCommon, OrientsAndMatchesByCoordinates) {
  const Case c = kuhn_case(2);
  const VolumeResult r = compare::to_volume_result(c.surface, c.out, "test");
  EXPECT_TRUE(r.surface_kept);
  EXPECT_EQ(r.stats.at("swapped_tets"), 48.0);
  EXPECT_EQ(r.stats.at("inserted_vertices"), 0.0);
  EXPECT_EQ(r.stats.count("flat_tets"), 0u);
  const Certificate cert = certify(r.mesh, c.surface);
  EXPECT_TRUE(cert.valid) << (cert.problems.empty() ? "" : cert.problems.front());
}

TEST(CompareCommon, AMissingTetMeansTheSurfaceWasNotKept) {
  Case c = kuhn_case(2);
  c.out.tets.erase(c.out.tets.begin() + 5);
  const VolumeResult r = compare::to_volume_result(c.surface, c.out, "test");
  EXPECT_FALSE(r.surface_kept);
  EXPECT_GT(r.stats.at("extra_boundary_faces"), 0.0);
  // Still a valid mesh of its own boundary, as the runner certifies a remeshed surface.
  EXPECT_TRUE(certify(r.mesh, boundary_of(r.mesh)).valid);
}

TEST(CompareCommon, ADuplicatedVertexIsACrackNotGluedShut) {
  Case c = kuhn_case(2);
  // Give one tet its own copy of a boundary vertex, as HXT with two threads did.
  c.out.points.push_back(c.out.points[c.out.tets[0][0]]);
  c.out.tets[0][0] = std::uint32_t(c.out.points.size() - 1);
  const VolumeResult r = compare::to_volume_result(c.surface, c.out, "test");
  EXPECT_FALSE(r.surface_kept);
  EXPECT_EQ(r.stats.at("duplicate_vertices"), 1.0);
  EXPECT_GT(r.stats.at("extra_boundary_faces"), 0.0);
}

TEST(CompareCommon, AFlatTetIsReportedAndFailsTheCertificate) {
  Case c = kuhn_case(1);
  c.out.tets.push_back({0, 1, 2, 3});  // four corners of one face of the cube: coplanar
  const VolumeResult r = compare::to_volume_result(c.surface, c.out, "test");
  EXPECT_EQ(r.stats.at("flat_tets"), 1.0);
  EXPECT_FALSE(certify(r.mesh, boundary_of(r.mesh)).valid);
}

TEST(CompareCommon, AnOutOfRangeIndexIsAnError) {
  Case c = kuhn_case(1);
  c.out.tets[0][2] = 99;
  EXPECT_THROW(compare::to_volume_result(c.surface, c.out, "test"), std::runtime_error);
}

}  // namespace
}  // namespace tetfront
