// Sliver removal (improve.hpp): the flips pick the better of two triangulations of the same
// polyhedron, smoothing moves an inner point off a face it nearly lies on, the focus passes work
// on the tets below their own target alone, and on the Delaunay method's meshes of prisms with
// needle caps every result still passes the certificate against the input, its q_min never
// lower, the same twice; and the worst tet on a flat boundary triangle gets near that triangle's
// bound.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "support/meshes.hpp"
#include "tetfront/improve/improve.hpp"
#include "tetfront/improve/search_face.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/delaunay_mesh.hpp"

namespace tetfront {
namespace {

TetMesh tets_on(const std::vector<Point3>& p, const std::vector<std::array<int, 4>>& t) {
  TetMesh m;
  m.points = p;
  for (const auto& x : t) {
    m.tets.push_back({VertexId(x[0]), VertexId(x[1]), VertexId(x[2]), VertexId(x[3])});
    m.region.push_back(1);
  }
  return m;
}

double q_min(const TetMesh& m) {
  double q = INFINITY;
  for (const auto& t : m.tets) q = std::min(q, quality(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])));
  return q;
}

/// A bipyramid: apexes a (0) and b (1) on the z axis at +-h, a triangle c d e (2, 3, 4) of
/// radius 1 around it. Three tets around ab, or two on cde.
/// The unit box's triangles coned to an inner point 1e-6 above its bottom face: q_min about
/// 1e-6, the point's smoothing or collapse fixes it.
TetMesh box_coned_near_its_bottom(const TriangleSoup& box) {
  TetMesh m;
  m.points = box.points;
  m.points.push_back({0.5, 0.45, 1e-6});
  const VertexId v(m.points.size() - 1);
  for (const Triangle& t : box.triangles) {  // outward triangles: (t, v) is positive
    m.tets.push_back({t.v[0], t.v[2], t.v[1], v});
    m.region.push_back(1);
  }
  return m;
}

struct Bipyramid {
  std::vector<Point3> p;
  explicit Bipyramid(double h) {
    p = {{0, 0, h}, {0, 0, -h}};
    for (int k = 0; k < 3; ++k) p.push_back({std::cos(2.0944 * k), std::sin(2.0944 * k), 0.01 * k});
  }
  // Oriented by the exact sign, so that the test does not depend on the kernel's convention.
  TetMesh three() const { return oriented({{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 2}}); }
  TetMesh two() const { return oriented({{2, 3, 4, 0}, {2, 3, 4, 1}}); }
  TetMesh oriented(std::vector<std::array<int, 4>> t) const {
    for (auto& x : t)
      if (orient3d(p[x[0]], p[x[1]], p[x[2]], p[x[3]]) == Sign::Negative) std::swap(x[0], x[1]);
    return tets_on(p, t);
  }
};

TEST(Improve, FlipsToTheBetterTriangulationOfABipyramid) {
  ImproveOptions o;
  o.target = 1.0;  // every tet is worked on
  o.smooth = o.insert = o.collapse = false;
  for (double h : {0.05, 0.3, 2.0, 6.0}) {
    const Bipyramid b(h);
    const double q3 = q_min(b.three()), q2 = q_min(b.two());
    for (const TetMesh& start : {b.three(), b.two()}) {
      TetMesh m = start;
      const double before = q_min(m);
      const ImproveStats st = improve_mesh(m, o);
      EXPECT_NEAR(q_min(m), std::max(q3, q2), 1e-15) << "h " << h;
      EXPECT_EQ(m.tets.size(), q3 > q2 ? 3u : 2u) << "h " << h;
      EXPECT_EQ(st.flips32 + st.flips23, before < std::max(q3, q2) ? 1u : 0u) << "h " << h;
      EXPECT_DOUBLE_EQ(st.q_before, before);
      const Certificate c = certify(m, boundary_of(start));
      EXPECT_TRUE(c.valid) << "h " << h << ": " << (c.problems.empty() ? "" : c.problems.front());
    }
  }
}

TEST(Improve, SmoothingMovesAnInnerPointOffTheFaceItNearlyLiesOn) {
  const TriangleSoup box = make_box(1);
  TetMesh m = box_coned_near_its_bottom(box);
  ASSERT_TRUE(certify(m, box).valid);
  ImproveOptions o;
  o.flips = o.insert = o.collapse = false;
  const ImproveStats st = improve_mesh(m, o);
  EXPECT_LT(st.q_before, 1e-4);
  EXPECT_GT(st.q_after, 0.2);  // the centre gives 0.43
  EXPECT_GE(st.smoothed, 1u);
  EXPECT_DOUBLE_EQ(q_min(m), st.q_after);
  const Certificate c = certify(m, box);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  for (std::size_t i = 0; i + 1 < m.points.size(); ++i) EXPECT_EQ(m.points[i], box.points[i]);
}

TEST(Improve, FocusPassesWorkOnTheTetsBelowTheirTargetAlone) {
  const TriangleSoup box = make_box(1);
  const TetMesh start = box_coned_near_its_bottom(box);
  ImproveOptions o;
  o.flips = o.insert = o.collapse = false;
  o.max_passes = 0;  // the focus passes alone
  o.focus_target = 1e-3;
  TetMesh m = start;
  ImproveStats st = improve_mesh(m, o);
  EXPECT_EQ(st.passes, 0);
  EXPECT_GE(st.focus_passes, 1);
  EXPECT_GE(st.smoothed, 1u);
  EXPECT_GT(st.q_after, 0.2);
  EXPECT_TRUE(certify(m, box).valid);
  // A focus target below every tet: nothing is worked on.
  o.focus_target = 1e-8;
  m = start;
  st = improve_mesh(m, o);
  EXPECT_GT(st.q_before, 1e-8);
  EXPECT_EQ(st.smoothed, 0u);
  EXPECT_EQ(st.attempts, 0u);
  EXPECT_EQ(m.points, start.points);
  EXPECT_DOUBLE_EQ(st.q_after, st.q_before);
}

TEST(Improve, CollapseRemovesAnInnerPointThatOnlyMakesSlivers) {
  const TriangleSoup box = make_box(1);
  TetMesh m = box_coned_near_its_bottom(box);
  const VertexId v(m.points.size() - 1);
  ImproveOptions o;
  o.flips = o.smooth = o.insert = false;
  const ImproveStats st = improve_mesh(m, o);
  EXPECT_EQ(st.collapsed, 1u);
  EXPECT_GT(st.q_after, 0.1);  // a fan from a corner of the cube
  for (const auto& t : m.tets)
    for (VertexId x : t) EXPECT_NE(x, v);
  const Certificate c = certify(m, box);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
}

TEST(Improve, AnInnerPointThatOnlyMakesSliversIsCollapsedBeforeAnythingElseIsTried) {
  // With every operation on, the worst tet's inner vertex goes first. Smoothing would move it
  // to the centre (0.43), but in a large mesh a point moved a little each pass keeps its place:
  // the point in a sharp wedge, next to the surface, that caps q_min (hand: 5e-6, collapsed 2e-3).
  const TriangleSoup box = make_box(1);
  TetMesh m = box_coned_near_its_bottom(box);
  const VertexId v(m.points.size() - 1);
  ImproveOptions o;
  o.max_passes = 1;
  o.focus_passes = 0;
  const ImproveStats st = improve_mesh(m, o);
  EXPECT_EQ(st.collapsed, 1u);
  EXPECT_EQ(st.smoothed, 0u);
  EXPECT_EQ(st.edge_removals + st.flips23, 0u);
  EXPECT_GT(st.q_after, 0.1);
  for (const auto& t : m.tets)
    for (VertexId x : t) EXPECT_NE(x, v);
  const Certificate c = certify(m, box);
  EXPECT_TRUE(c.valid) << (c.problems.empty() ? "" : c.problems.front());
  // collapse_first = 0: collapse comes last, after the flips and smoothing, which act first.
  m = box_coned_near_its_bottom(box);
  o.collapse_first = 0;
  const ImproveStats last = improve_mesh(m, o);
  EXPECT_EQ(last.collapsed, 0u);
  EXPECT_GE(last.smoothed + last.edge_removals + last.flips23, 1u);
  EXPECT_TRUE(certify(m, box).valid);
}

TEST(Improve, DelaunayMeshesOfNeedlePrismsStayCertifiedAndGetNoWorse) {
  DelaunayMeshOptions raw;
  raw.improve_quality = 0;
  int better = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const TriangleSoup s = test::random_fan_prism(24, 0.4, seed);
    VolumeResult r = mesh_delaunay(s, raw);
    if (!r.surface_kept) continue;  // the split results are certified elsewhere
    ImproveOptions o;
    o.target = 0.1;
    TetMesh a = r.mesh, b = r.mesh;
    const ImproveStats st = improve_mesh(a, o);
    improve_mesh(b, o);
    EXPECT_EQ(a.tets, b.tets) << "seed " << seed;
    EXPECT_EQ(a.points, b.points) << "seed " << seed;
    const Certificate c = certify(a, s);
    EXPECT_TRUE(c.valid) << "seed " << seed << ": " << (c.problems.empty() ? "" : c.problems.front());
    EXPECT_GE(st.q_after, st.q_before) << "seed " << seed;
    EXPECT_DOUBLE_EQ(st.q_after, q_min(a)) << "seed " << seed;
    better += st.q_after > st.q_before;
  }
  EXPECT_GE(better, 4);
}

TEST(Improve, TheDelaunayMethodReportsItsQualityBeforeAndAfter) {
  const TriangleSoup s = test::random_fan_prism(24, 0.4, 3);
  const VolumeResult r = mesh_delaunay(s);
  ASSERT_TRUE(r.surface_kept);
  EXPECT_TRUE(certify(r.mesh, s).valid);
  ASSERT_TRUE(r.stats.count("q_min_before_improve"));
  EXPECT_GE(quality_report(r.mesh).q_min, r.stats.at("q_min_before_improve"));
}

// A tet on a flat boundary triangle is capped by the triangle's shape, its best apex far above
// it; an inner point held low there by its other tets cannot be smoothed up, and the insertion
// in its one or two layers of neighbours has no room either. The insertion above the face grows
// its cavity to what the point towards that best apex must see (here 0.995 of the bound; 0.69
// before, with the layers alone).
TEST(Improve, AWorstTetOnAFlatBoundaryTriangleGetsAnApexAboveIt) {
  for (double d : {0.002, 0.0005}) {
    const int n = 8;
    const TriangleSoup s = test::capped_box(0.3, d, n);
    const VolumeResult r = mesh_delaunay(s);
    ASSERT_TRUE(r.surface_kept) << d;
    const Certificate c = certify(r.mesh, s);
    EXPECT_TRUE(c.valid) << d << ": " << (c.problems.empty() ? "" : c.problems.front());
    // The best any tet on a cap can be: a grid over the apexes above it (the caps are alike).
    const Point3 a{0, 0, 0}, b{1.0 / n, 0, 0}, m{0.5 / n, d, 0};
    double bound = 0;
    for (int i = 0; i <= 50; ++i)
      for (int j = 0; j <= 80; ++j)
        for (int k = 1; k <= 80; ++k) {
          const Point3 x{i / (50.0 * n), -0.1 + j * 0.0025, k * 0.0025};
          bound = std::max(bound, std::fabs(quality(a, b, m, x)));
        }
    EXPECT_GT(quality_report(r.mesh).q_min, 0.9 * bound) << d;
    EXPECT_GT(r.stats.at("improve_inserted_above"), 0) << d;
    EXPECT_LE(r.stats.at("improve_inserted_above"), r.stats.at("improve_inserted")) << d;
  }
}

// The search's two-lane objective is its scalar one to the last bit, on random tets and on
// nearly flat ones (y a hair off the face's plane, of either sign), small and large, far from
// the origin: the search compares them with each other. And the scalar one is quality() up to
// rounding.
TEST(Improve, TheSearchsTwoLaneQualityIsItsScalarOneToTheLastBit) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto point = [&](double s, const Point3& o) { return Point3{o.x + s * u(g), o.y + s * u(g), o.z + s * u(g)}; };
  int n = 0;
  for (int i = 0; i < 20000; ++i) {
    const double s = std::pow(10.0, -6 + (i % 13));
    const Point3 o{1e3 * (i % 5), -7.5 * (i % 3), 0.25};
    const Point3 a = point(s, o), b = point(s, o), c = point(s, o), d = point(s, o), e = point(s, o);
    Point3 y = point(s, o);
    if (i % 2) {  // nearly on abc's plane
      const double w1 = std::fabs(u(g)), w2 = std::fabs(u(g)) * (1 - w1);
      const double eps = u(g) * 1e-12 * s;
      y = {a.x + w1 * (b.x - a.x) + w2 * (c.x - a.x) + eps, a.y + w1 * (b.y - a.y) + w2 * (c.y - a.y),
           a.z + w1 * (b.z - a.z) + w2 * (c.z - a.z) - eps};
    }
    const SearchFace f = make_search_face(a, b, c), h = make_search_face(d, e, a);
    double qf = 0, qh = 0;
    search_quality2(f, h, y, qf, qh);
    const double sf = search_quality(f, y), sh = search_quality(h, y);
    ASSERT_EQ(std::memcmp(&qf, &sf, sizeof qf), 0) << i << ": " << qf << " " << sf;
    ASSERT_EQ(std::memcmp(&qh, &sh, sizeof qh), 0) << i << ": " << qh << " " << sh;
    const double q = quality(a, b, c, y);
    if (std::fabs(q) > 1e-3) {
      EXPECT_NEAR(sf, q, 1e-12 * std::fabs(q)) << i;
      ++n;
    }
  }
  EXPECT_GT(n, 1000);
}

}  // namespace
}  // namespace tetfront
