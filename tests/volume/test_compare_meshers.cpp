// Gmsh (Delaunay, HXT), Netgen and TetGen as comparison meshers: they keep the input surface,
// so each result must pass the full certificate against the input (every tet positive, faces
// matched, the boundary exactly the input's triangles bit for bit, the volume within 1e-12);
// the same input gives the same mesh; bad input, options and programs are clear errors.

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/gmsh_mesher.hpp"
#include "tetfront/volume/netgen_mesher.hpp"
#include "tetfront/volume/tetgen_mesher.hpp"

namespace tetfront {
namespace {

using Mesher = std::function<VolumeResult(const TriangleSoup&)>;

struct Named {
  const char* name;
  const char* time_stat;
  Mesher mesh;
};

std::vector<Named> meshers() {
  GmshOptions delaunay, hxt;
  hxt.algorithm = GmshOptions::Algorithm::Hxt;
  return {
      {"gmsh-delaunay", "gmsh_time_s",
       [delaunay](const TriangleSoup& s) { return mesh_gmsh(s, delaunay); }},
      {"gmsh-hxt", "gmsh_time_s", [hxt](const TriangleSoup& s) { return mesh_gmsh(s, hxt); }},
      {"netgen", "netgen_time_s", [](const TriangleSoup& s) { return mesh_netgen(s, {}); }},
      {"tetgen", "tetgen_time_s", [](const TriangleSoup& s) { return mesh_tetgen(s, {}); }},
  };
}

/// The checks every result must pass on `surface`.
void expect_certified(const Named& m, const VolumeResult& r, const TriangleSoup& surface) {
  SCOPED_TRACE(m.name);
  std::cout << "[ compare  ] " << m.name << ": " << r.mesh.n_tets() << " tets, "
            << r.mesh.n_vertices() << " vertices (" << r.stats.at("inserted_vertices")
            << " inserted), " << r.stats.at(m.time_stat) << " s\n";
  EXPECT_TRUE(r.surface_kept);
  EXPECT_TRUE(r.leftover.triangles.empty());
  ASSERT_GT(r.mesh.n_tets(), 0u);
  EXPECT_EQ(r.mesh.region.size(), r.mesh.n_tets());
  EXPECT_EQ(r.stats.at("tets"), double(r.mesh.n_tets()));
  EXPECT_EQ(r.stats.at("vertices"), double(r.mesh.n_vertices()));
  EXPECT_GE(r.stats.at(m.time_stat), 0.0);
  EXPECT_EQ(r.stats.count("flat_tets"), 0u);
  EXPECT_EQ(r.stats.count("duplicate_vertices"), 0u);
  EXPECT_EQ(r.stats.count("missing_boundary_faces"), 0u);
  // The input's points come first, unchanged.
  ASSERT_GE(r.mesh.n_vertices(), surface.points.size());
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(r.mesh.points[i].x),
              std::bit_cast<std::uint64_t>(surface.points[i].x));
  const Certificate c = certify(r.mesh, surface);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_EQ(c.inverted, 0u);
  EXPECT_EQ(c.missing_boundary, 0u);
  EXPECT_EQ(c.extra_boundary, 0u);
  EXPECT_NEAR(c.volume, enclosed_volume(surface), 1e-12 * enclosed_volume(surface));
}

TEST(CompareMeshers, BoxIsCertifiedWithTheSurfaceKept) {
  const TriangleSoup box = make_box(4);
  for (const Named& m : meshers()) expect_certified(m, m.mesh(box), box);
}

TEST(CompareMeshers, SphereIsCertifiedWithTheSurfaceKept) {
  const TriangleSoup sphere = make_icosphere(2);
  for (const Named& m : meshers()) {
    const VolumeResult r = m.mesh(sphere);
    expect_certified(m, r, sphere);
    // A sphere of 320 triangles has room inside: every mesher inserts points.
    EXPECT_GT(r.stats.at("inserted_vertices"), 0.0) << m.name;
  }
}

void expect_identical(const TetMesh& a, const TetMesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[i].x), std::bit_cast<std::uint64_t>(b.points[i].x));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[i].y), std::bit_cast<std::uint64_t>(b.points[i].y));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[i].z), std::bit_cast<std::uint64_t>(b.points[i].z));
  }
  EXPECT_TRUE(a.tets == b.tets);
}

// Not HXT: in one process, consecutive HXT calls on the same input give different meshes
// (box(5): 170, 172, 169, 170, 173 vertices), although the sequence is the same in every
// process, with one thread and HXT's "reproducible" flag (which Gmsh sets). Some state in
// libgmsh survives gmsh::finalize(); it is not libc's rand().
TEST(CompareMeshers, Deterministic) {
  const TriangleSoup box = make_box(5);
  for (const Named& m : meshers()) {
    if (std::string(m.name) == "gmsh-hxt") continue;
    SCOPED_TRACE(m.name);
    expect_identical(m.mesh(box).mesh, m.mesh(box).mesh);
  }
}

TEST(CompareMeshers, GmshCallsFromTwoThreadsAreSerialised) {
  const TriangleSoup box = make_box(4);
  GmshOptions o;
  o.algorithm = GmshOptions::Algorithm::Hxt;
  VolumeResult results[2];
  std::thread a([&] { results[0] = mesh_gmsh(box, o); });
  std::thread b([&] { results[1] = mesh_gmsh(box, o); });
  a.join();
  b.join();
  for (const VolumeResult& r : results) expect_certified({"gmsh-hxt", "gmsh_time_s", {}}, r, box);
}

TEST(CompareMeshers, GmshWithoutOptimisationIsStillCertified) {
  const TriangleSoup box = make_box(4);
  GmshOptions o;
  o.optimize = false;
  expect_certified({"gmsh-delaunay, no optimisation", "gmsh_time_s", {}}, mesh_gmsh(box, o), box);
}

TEST(CompareMeshers, NetgenMaxhControlsTheSize) {
  const TriangleSoup box = make_box(4);
  NetgenOptions fine;
  fine.maxh = 0.1;
  const VolumeResult coarse = mesh_netgen(box, {}), dense = mesh_netgen(box, fine);
  expect_certified({"netgen, maxh 0.1", "netgen_time_s", {}}, dense, box);
  // By default maxh is the mean edge length: box(4)'s triangles have two legs of 0.25 and a
  // diagonal.
  EXPECT_NEAR(coarse.stats.at("maxh"), (0.5 + std::sqrt(0.125)) / 3, 1e-12);
  EXPECT_GT(dense.mesh.n_tets(), 2 * coarse.mesh.n_tets());
}

TEST(CompareMeshers, RejectBadSurfaces) {
  TriangleSoup open = make_box(3);
  open.triangles.pop_back();
  TriangleSoup inward = make_box(2);
  for (Triangle& t : inward.triangles) std::swap(t.v[1], t.v[2]);
  for (const Named& m : meshers()) {
    SCOPED_TRACE(m.name);
    EXPECT_THROW(m.mesh(open), std::invalid_argument);
    EXPECT_THROW(m.mesh(inward), std::invalid_argument);
    EXPECT_THROW(m.mesh(TriangleSoup{}), std::invalid_argument);
  }
}

TEST(CompareMeshers, NetgenRejectsBadOptions) {
  NetgenOptions o;
  o.fineness = 2;
  EXPECT_THROW(mesh_netgen(make_box(2), o), std::invalid_argument);
  o = {};
  o.optsteps = -1;
  EXPECT_THROW(mesh_netgen(make_box(2), o), std::invalid_argument);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(CompareMeshers, TetgenErrorsAreClear) {
  const TriangleSoup box = make_box(2);
  TetgenOptions o;
  o.binary = "/nonexistent/tetgen";
  EXPECT_NE(error_of([&] { mesh_tetgen(box, o); })
                .find("'/nonexistent/tetgen' does not exist or is not executable"),
            std::string::npos);
  o.binary = "no-such-tetgen-program";
  EXPECT_NE(error_of([&] { mesh_tetgen(box, o); }).find("not found on PATH"), std::string::npos);
  // A program that fails: its exit status is reported.
  o.binary = "false";
  EXPECT_NE(error_of([&] { mesh_tetgen(box, o); }).find("exited with status 1"), std::string::npos);
  // Switches: one word, starting with '-', with p, without N or E.
  for (const char* bad : {"pYq1.4Q", "-pY q1.4", "-Yq1.4Q", "-pYNQ", ""}) {
    o = {};
    o.switches = bad;
    EXPECT_THROW(mesh_tetgen(box, o), std::invalid_argument) << bad;
  }
}

TEST(CompareMeshers, TetgenFailureQuotesItsMessage) {
  // Two overlapping boxes: closed and outward, but self-intersecting; TetGen refuses it.
  TriangleSoup two = make_box(2);
  const TriangleSoup other = make_box(2);
  const std::uint32_t base = std::uint32_t(two.points.size());
  for (const Point3& p : other.points) two.points.push_back({p.x + 0.5, p.y + 0.25, p.z + 0.125});
  for (Triangle t : other.triangles) {
    for (VertexId& v : t.v) v = VertexId(v.value + base);
    two.triangles.push_back(t);
  }
  const std::string err = error_of([&] { mesh_tetgen(two, {}); });
  std::cout << "[ tetgen   ] " << err << "\n";
  EXPECT_NE(err.find("signal"), std::string::npos) << err;
  EXPECT_NE(err.find("ntersect"), std::string::npos) << err;  // its message survived
}

}  // namespace
}  // namespace tetfront
