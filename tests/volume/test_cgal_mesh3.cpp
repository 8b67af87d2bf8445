// CGAL Mesh_3 as a comparison mesher: valid, positively oriented meshes of the built-in surfaces,
// certified against their own boundary, close in volume to the input, and deterministic.

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/cgal_mesh3.hpp"

namespace tetfront {
namespace {

using Oriented = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, int>;

/// An oriented triangle as a key: rotated so its smallest vertex comes first (rotations keep
/// the orientation, reflections do not), with its label.
Oriented key(const Triangle& t, bool with_label) {
  std::array<std::uint32_t, 3> v{t.v[0].value, t.v[1].value, t.v[2].value};
  std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
  return {v[0], v[1], v[2], with_label ? t.label : 0};
}

std::multiset<Oriented> as_set(const std::vector<Triangle>& ts, bool with_label) {
  std::multiset<Oriented> s;
  for (const Triangle& t : ts) s.insert(key(t, with_label));
  return s;
}

/// FNV-1a over the mesh's bits, printed so that runs in different processes can be compared.
std::uint64_t fingerprint(const TetMesh& m) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t x) {
    for (int i = 0; i < 8; ++i) h = (h ^ ((x >> (8 * i)) & 0xff)) * 1099511628211ull;
  };
  for (const Point3& p : m.points)
    for (double c : {p.x, p.y, p.z}) mix(std::bit_cast<std::uint64_t>(c));
  for (const auto& t : m.tets)
    for (VertexId v : t) mix(v.value);
  for (int r : m.region) mix(std::uint64_t(r));
  for (const Triangle& t : m.boundary) {
    for (VertexId v : t.v) mix(v.value);
    mix(std::uint64_t(t.label));
  }
  return h;
}

VolumeResult timed(const std::string& name, const TriangleSoup& s, const CgalMesh3Options& o) {
  const auto start = std::chrono::steady_clock::now();
  VolumeResult r = mesh_cgal_mesh3(s, o);
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ cgal     ] " << name << ": " << r.mesh.n_tets() << " tets, "
            << r.mesh.n_vertices() << " vertices, " << r.mesh.boundary.size()
            << " boundary faces, make_mesh_3 " << r.stats.at("cgal_time_s") << " s, total "
            << total << " s, volume " << enclosed_volume(boundary_of(r.mesh)) << " (input "
            << enclosed_volume(s) << "), fingerprint " << std::hex << fingerprint(r.mesh)
            << std::dec << "\n";
  return r;
}

/// The checks every result must pass; `expected_volume` is the input's enclosed volume.
void expect_valid(const VolumeResult& r, double expected_volume, double volume_tolerance) {
  const TetMesh& m = r.mesh;
  EXPECT_FALSE(r.surface_kept);
  EXPECT_TRUE(r.leftover.triangles.empty());
  EXPECT_TRUE(r.leftover.points.empty());
  ASSERT_FALSE(m.tets.empty());
  EXPECT_EQ(m.region.size(), m.tets.size());
  EXPECT_EQ(r.stats.at("tets"), double(m.n_tets()));
  EXPECT_EQ(r.stats.at("vertices"), double(m.n_vertices()));
  EXPECT_EQ(r.stats.at("boundary_faces"), double(m.boundary.size()));
  EXPECT_GE(r.stats.at("cgal_time_s"), 0.0);
  // CGAL's cells came positively oriented (no swap needed), and every facet in the complex
  // separates a cell in the complex from one outside.
  EXPECT_EQ(r.stats.count("swapped_cells"), 0u);
  EXPECT_EQ(r.stats.count("interface_facets"), 0u);
  EXPECT_EQ(r.stats.count("orphan_facets"), 0u);

  // Every tet positively oriented, exactly; every vertex used (compact numbering).
  std::size_t not_positive = 0;
  std::vector<bool> used(m.n_vertices(), false);
  for (const auto& t : m.tets) {
    if (orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])) != Sign::Positive)
      ++not_positive;
    for (VertexId v : t) {
      ASSERT_LT(v.index(), m.n_vertices());
      used[v.index()] = true;
    }
  }
  EXPECT_EQ(not_positive, 0u);
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  for (int region : m.region) EXPECT_EQ(region, 1);
  for (const Triangle& t : m.boundary) EXPECT_GE(t.label, 1);

  // The listed boundary is the boundary of the tets, as oriented triangles.
  const TriangleSoup own = boundary_of(m);
  EXPECT_EQ(as_set(m.boundary, false), as_set(own.triangles, false));

  // Valid against its own boundary. boundary_of labels its faces 0, and certify compares the
  // listed labels with the surface's, so the reference surface takes the listed labels.
  TriangleSoup labelled = own;
  const std::multiset<Oriented> listed = as_set(m.boundary, true);
  for (Triangle& t : labelled.triangles) {
    const Oriented k = key(t, false);
    const auto it = listed.lower_bound(k);
    if (it != listed.end() && std::get<0>(*it) == std::get<0>(k) &&
        std::get<1>(*it) == std::get<1>(k) && std::get<2>(*it) == std::get<2>(k))
      t.label = std::get<3>(*it);
  }
  const Certificate c = certify(m, labelled);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  EXPECT_EQ(c.inverted, 0u);
  EXPECT_EQ(c.label_mismatches, 0u);

  // Close to the input's volume.
  EXPECT_NEAR(c.volume, expected_volume, volume_tolerance * expected_volume);
}

void expect_identical(const TetMesh& a, const TetMesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.tets.size(), b.tets.size());
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[i].x), std::bit_cast<std::uint64_t>(b.points[i].x));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[i].y), std::bit_cast<std::uint64_t>(b.points[i].y));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[i].z), std::bit_cast<std::uint64_t>(b.points[i].z));
  }
  EXPECT_TRUE(a.tets == b.tets);
  EXPECT_TRUE(a.region == b.region);
  for (std::size_t i = 0; i < a.boundary.size(); ++i) {
    ASSERT_EQ(a.boundary[i].v, b.boundary[i].v) << "boundary triangle " << i;
    ASSERT_EQ(a.boundary[i].label, b.boundary[i].label) << "boundary triangle " << i;
  }
}

TEST(CgalMesh3, Box) {
  const TriangleSoup box = make_box(4);
  ASSERT_NEAR(enclosed_volume(box), 1.0, 1e-14);
  const VolumeResult r = timed("box(4)", box, {});
  // Sharp edges and corners are protected, and the faces are planar: the volume is the box's.
  expect_valid(r, 1.0, 1e-3);
  // The 60-degree feature detection splits the box into its six faces.
  std::set<int> labels;
  for (const Triangle& t : r.mesh.boundary) labels.insert(t.label);
  EXPECT_EQ(labels.size(), 6u);
}

TEST(CgalMesh3, BoxWithoutFeatures) {
  CgalMesh3Options o;
  o.features = false;
  const VolumeResult r = timed("box(4), no features", make_box(4), o);
  // Unprotected edges and corners are cut: a few percent of volume may go.
  expect_valid(r, 1.0, 0.05);
  for (const Triangle& t : r.mesh.boundary) EXPECT_EQ(t.label, 1);
}

TEST(CgalMesh3, Icosphere) {
  const TriangleSoup sphere = make_icosphere(2);
  const double volume = enclosed_volume(sphere);
  ASSERT_GT(volume, 3.5);
  const VolumeResult r = timed("icosphere(2)", sphere, {});
  // The derived sizes remesh at the input's own resolution (facet_size = mean edge length,
  // facet_distance = a tenth of it); the new surface is inscribed in the input polyhedron and
  // its facets cut across the input's edges, and about 4% of the volume goes (3.889 of 4.047).
  expect_valid(r, volume, 0.05);
}

TEST(CgalMesh3, ExplicitSizes) {
  CgalMesh3Options o;
  o.facet_size = 0.2;
  o.facet_distance = 0.01;
  o.cell_size = 0.2;
  const TriangleSoup sphere = make_icosphere(2);
  const VolumeResult r = timed("icosphere(2), sizes 0.2", sphere, o);
  expect_valid(r, enclosed_volume(sphere), 0.03);
  EXPECT_EQ(r.stats.at("facet_size"), 0.2);
  EXPECT_EQ(r.stats.at("cell_size"), 0.2);
  EXPECT_EQ(r.stats.at("facet_distance"), 0.01);
}

TEST(CgalMesh3, Deterministic) {
  for (const bool features : {true, false}) {
    CgalMesh3Options o;
    o.features = features;
    const TriangleSoup box = make_box(4);
    const VolumeResult a = mesh_cgal_mesh3(box, o);
    const VolumeResult b = mesh_cgal_mesh3(box, o);
    SCOPED_TRACE(features ? "box with features" : "box without features");
    expect_identical(a.mesh, b.mesh);
  }
  const TriangleSoup sphere = make_icosphere(2);
  const VolumeResult a = mesh_cgal_mesh3(sphere, {});
  const VolumeResult b = mesh_cgal_mesh3(sphere, {});
  SCOPED_TRACE("icosphere");
  expect_identical(a.mesh, b.mesh);
}

TEST(CgalMesh3, RejectsAnOpenSurface) {
  TriangleSoup box = make_box(4);
  box.triangles.pop_back();
  try {
    mesh_cgal_mesh3(box, {});
    FAIL() << "an open surface was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
}

TEST(CgalMesh3, RejectsAnInconsistentlyOrientedSurface) {
  TriangleSoup box = make_box(2);
  std::swap(box.triangles[3].v[1], box.triangles[3].v[2]);
  EXPECT_THROW(mesh_cgal_mesh3(box, {}), std::invalid_argument);
}

TEST(CgalMesh3, RejectsAnInwardSurface) {
  TriangleSoup box = make_box(2);
  for (Triangle& t : box.triangles) std::swap(t.v[1], t.v[2]);
  EXPECT_THROW(mesh_cgal_mesh3(box, {}), std::invalid_argument);
}

TEST(CgalMesh3, RejectsAnEmptySurface) {
  EXPECT_THROW(mesh_cgal_mesh3(TriangleSoup{}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace tetfront
