// check_surface on surfaces built in code: valid boxes and spheres, each defect planted on its
// own, the cap on reported problems, self-intersections against a brute-force search, and a
// timing run on about 10^6 triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "support/random.hpp"
#include "tetfront/kernel/intersection.hpp"
#include "tetfront/mesh/surface_check.hpp"
#include "tetfront/surface/builtin.hpp"

namespace tetfront {
namespace {

using Kind = SurfaceProblem::Kind;

// ---------------------------------------------------------------------------------------------
// Surfaces.

/// The closed surface of the box [lo, hi]: the built-in unit box with n x n squares per face,
/// mapped to [lo, hi] (coordinate 1 maps to hi exactly), so each face stays exactly planar.
TriangleSoup box_surface(int n, Point3 lo = {0, 0, 0}, Point3 hi = {1, 1, 1}) {
  TriangleSoup s = tetfront::make_box(n);
  const auto map = [](double t, double l, double h) { return t == 1 ? h : l + (h - l) * t; };
  for (Point3& p : s.points) p = {map(p.x, lo.x, hi.x), map(p.y, lo.y, hi.y), map(p.z, lo.z, hi.z)};
  for (Triangle& t : s.triangles) t.label = 0;
  return s;
}


/// The surface of the tetrahedron abcd (positively oriented), outward.
void add_tetrahedron(TriangleSoup& s, VertexId a, VertexId b, VertexId c, VertexId d) {
  s.triangles.push_back({{a, c, b}});
  s.triangles.push_back({{a, b, d}});
  s.triangles.push_back({{b, c, d}});
  s.triangles.push_back({{a, d, c}});
}

/// s followed by t, t's indices shifted.
TriangleSoup concatenate(TriangleSoup s, const TriangleSoup& t) {
  const auto offset = static_cast<std::uint32_t>(s.points.size());
  s.points.insert(s.points.end(), t.points.begin(), t.points.end());
  for (Triangle f : t.triangles) {
    for (VertexId& v : f.v) v = VertexId(v.value + offset);
    s.triangles.push_back(f);
  }
  return s;
}

void flip(Triangle& f) { std::swap(f.v[1], f.v[2]); }

VertexId find_vertex(const TriangleSoup& s, Point3 p) {
  for (std::size_t v = 0; v < s.points.size(); ++v)
    if (s.points[v] == p) return VertexId(v);
  ADD_FAILURE() << "no vertex at (" << p.x << ", " << p.y << ", " << p.z << ")";
  return VertexId{};
}

bool uses(const Triangle& f, VertexId v) { return f.v[0] == v || f.v[1] == v || f.v[2] == v; }

// ---------------------------------------------------------------------------------------------
// Reading reports.

std::vector<SurfaceProblem> of_kind(const SurfaceReport& r, Kind k) {
  std::vector<SurfaceProblem> out;
  for (const auto& p : r.problems)
    if (p.kind == k) out.push_back(p);
  return out;
}

std::set<Kind> kinds(const SurfaceReport& r) {
  std::set<Kind> out;
  for (const auto& p : r.problems) out.insert(p.kind);
  return out;
}

std::string describe(const SurfaceReport& r) {
  std::string out = std::to_string(r.problems_total) + " problem(s):";
  for (const auto& p : r.problems) out += std::string("\n  ") + name(p.kind) + ": " + p.message;
  return out;
}

std::set<std::size_t> as_set(const std::vector<std::size_t>& v) { return {v.begin(), v.end()}; }

void expect_one_line_messages(const SurfaceReport& r) {
  for (const auto& p : r.problems) {
    EXPECT_FALSE(p.message.empty()) << name(p.kind);
    EXPECT_EQ(p.message.find('\n'), std::string::npos) << p.message;
  }
}

// ---------------------------------------------------------------------------------------------
// Valid surfaces.

TEST(SurfaceCheck, ValidUnitBox) {
  for (const int n : {1, 4}) {
    const TriangleSoup s = box_surface(n);
    const SurfaceReport r = check_surface(s);
    EXPECT_TRUE(r.valid()) << describe(r);
    EXPECT_EQ(r.n_vertices, std::size_t(6 * n * n + 2));
    EXPECT_EQ(r.n_triangles, std::size_t(12 * n * n));
    EXPECT_EQ(r.n_edges, r.n_triangles * 3 / 2);
    EXPECT_EQ(r.n_components, 1u);
    EXPECT_NEAR(r.enclosed_volume, 1.0, 1e-12);
  }
}

TEST(SurfaceCheck, ValidIcosphere) {
  const SurfaceReport r = check_surface(make_icosphere(3));
  EXPECT_TRUE(r.valid()) << describe(r);
  EXPECT_EQ(r.n_triangles, 20u * 64);
  EXPECT_EQ(r.n_vertices, 10u * 64 + 2);
  EXPECT_EQ(r.n_edges, 30u * 64);
  EXPECT_EQ(r.n_components, 1u);
  EXPECT_GT(r.enclosed_volume, 0.95 * 4 * std::numbers::pi / 3);
  EXPECT_LT(r.enclosed_volume, 4 * std::numbers::pi / 3);
}

TEST(SurfaceCheck, NestedBoxesWithInwardInnerBoxAreValid) {
  // A cavity: the inner surface faces into the cavity, i.e. inward for its own box.
  TriangleSoup inner = box_surface(2, {1, 1, 1}, {2, 2, 2});
  for (Triangle& f : inner.triangles) flip(f);
  const SurfaceReport r = check_surface(concatenate(box_surface(3, {0, 0, 0}, {3, 3, 3}), inner));
  EXPECT_TRUE(r.valid()) << describe(r);
  EXPECT_EQ(r.n_components, 2u);
  EXPECT_NEAR(r.enclosed_volume, 27.0 - 1.0, 1e-12);
}

TEST(SurfaceCheck, NoTrianglesIsNoVolume) {
  TriangleSoup points_only;
  points_only.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const SurfaceReport r = check_surface(points_only);
  EXPECT_FALSE(r.valid());
  ASSERT_FALSE(r.problems.empty());
  EXPECT_EQ(r.problems[0].kind, SurfaceProblem::Kind::InwardOrientation);
  EXPECT_FALSE(check_surface(TriangleSoup{}).valid());
}

TEST(SurfaceCheck, NamesAreDistinct) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(Kind::InwardOrientation); ++k)
    names.insert(name(static_cast<Kind>(k)));
  EXPECT_EQ(names.size(), std::size_t(static_cast<int>(Kind::InwardOrientation) + 1));
  EXPECT_STREQ(name(Kind::SelfIntersection), "SelfIntersection");
}

// ---------------------------------------------------------------------------------------------
// Each defect on its own.

TEST(SurfaceCheck, RemovedTriangleLeavesBoundaryEdges) {
  TriangleSoup s = box_surface(3);
  const Triangle removed = s.triangles.back();
  s.triangles.pop_back();
  const SurfaceReport r = check_surface(s);
  EXPECT_EQ(kinds(r), std::set{Kind::BoundaryEdge}) << describe(r);
  const auto boundary = of_kind(r, Kind::BoundaryEdge);
  ASSERT_EQ(boundary.size(), 3u);
  for (const auto& p : boundary) {
    ASSERT_EQ(p.vertices.size(), 2u);
    ASSERT_EQ(p.triangles.size(), 1u);
    EXPECT_TRUE(uses(removed, VertexId(p.vertices[0])) && uses(removed, VertexId(p.vertices[1])));
    EXPECT_TRUE(uses(s.triangles[p.triangles[0]], VertexId(p.vertices[0])));
  }
  EXPECT_EQ(r.enclosed_volume, 0.0);  // not closed: not measured
  expect_one_line_messages(r);
}

TEST(SurfaceCheck, FlippedTriangleIsInconsistent) {
  TriangleSoup s = box_surface(3);
  flip(s.triangles[5]);
  const SurfaceReport r = check_surface(s);
  EXPECT_EQ(kinds(r), std::set{Kind::InconsistentOrientation}) << describe(r);
  const auto bad = of_kind(r, Kind::InconsistentOrientation);
  ASSERT_EQ(bad.size(), 3u);
  for (const auto& p : bad) {
    ASSERT_EQ(p.triangles.size(), 2u);
    EXPECT_TRUE(p.triangles[0] == 5 || p.triangles[1] == 5);
  }
  expect_one_line_messages(r);
}

TEST(SurfaceCheck, FlippedSurfaceIsInward) {
  TriangleSoup s = box_surface(3);
  for (Triangle& f : s.triangles) flip(f);
  const SurfaceReport r = check_surface(s);
  ASSERT_EQ(r.problems_total, 1u) << describe(r);
  const SurfaceProblem& p = r.problems.front();
  EXPECT_EQ(p.kind, Kind::InwardOrientation);
  EXPECT_EQ(p.triangles, std::vector<std::size_t>{0});  // the one (inward) component
  EXPECT_NEAR(r.enclosed_volume, -1.0, 1e-12);
  expect_one_line_messages(r);
}

TEST(SurfaceCheck, ZeroVolumeIsAProblem) {
  // Two copies of a triangle, opposite ways: closed and oriented, but it bounds nothing. The
  // volume's floating-point bound cannot decide a zero total; the exact sum does.
  TriangleSoup s;
  s.points = {{0.1, 0.2, 0.3}, {1.7, 0.2, 0.9}, {0.3, 2.1, 0.7}};
  s.triangles = {{{VertexId(0), VertexId(1), VertexId(2)}},
                 {{VertexId(0), VertexId(2), VertexId(1)}}};
  const SurfaceReport r = check_surface(s);
  EXPECT_EQ(kinds(r), (std::set{Kind::DuplicateTriangle, Kind::InwardOrientation})) << describe(r);
  const auto inward = of_kind(r, Kind::InwardOrientation);
  ASSERT_EQ(inward.size(), 1u);
  EXPECT_NE(inward[0].message.find("zero volume"), std::string::npos) << inward[0].message;
}

TEST(SurfaceCheck, VolumeSignIsExactWhereDoublesUnderflow) {
  // Each tet volume, about 1e-360, underflows to zero in doubles: the exact sum decides.
  TriangleSoup s = box_surface(2, {0, 0, 0}, {1e-120, 1e-120, 1e-120});
  const SurfaceReport r = check_surface(s);
  EXPECT_TRUE(r.valid()) << describe(r);
  for (Triangle& f : s.triangles) flip(f);
  const SurfaceReport flipped = check_surface(s);
  EXPECT_EQ(kinds(flipped), std::set{Kind::InwardOrientation}) << describe(flipped);
}

TEST(SurfaceCheck, DuplicateTriangleIsNonManifold) {
  for (const bool reversed : {false, true}) {
    TriangleSoup s = box_surface(2);
    const std::size_t copy = s.triangles.size();
    s.triangles.push_back(s.triangles[7]);
    if (reversed) flip(s.triangles.back());
    const SurfaceReport r = check_surface(s);
    EXPECT_EQ(kinds(r), (std::set{Kind::DuplicateTriangle, Kind::NonManifoldEdge})) << describe(r);
    const auto dup = of_kind(r, Kind::DuplicateTriangle);
    ASSERT_EQ(dup.size(), 1u);
    EXPECT_EQ(dup[0].triangles, (std::vector<std::size_t>{7, copy}));
    const auto nm = of_kind(r, Kind::NonManifoldEdge);
    ASSERT_EQ(nm.size(), 3u);
    for (const auto& p : nm) {
      EXPECT_EQ(p.triangles.size(), 3u);
      EXPECT_TRUE(as_set(p.triangles).contains(7) && as_set(p.triangles).contains(copy));
    }
  }
}

TEST(SurfaceCheck, DuplicateVertexIsFound) {
  TriangleSoup s = box_surface(2);
  const VertexId original = s.triangles[0].v[0];
  const VertexId copy(s.points.size());
  s.points.push_back(s.point(original));
  s.triangles[0].v[0] = copy;
  const SurfaceReport r = check_surface(s);
  const auto dup = of_kind(r, Kind::DuplicateVertex);
  ASSERT_EQ(dup.size(), 1u) << describe(r);
  EXPECT_EQ(dup[0].vertices, (std::vector<std::size_t>{original.index(), copy.index()}));
  // Using the copy also cuts the surface open there, and the triangles touch at the point.
  EXPECT_TRUE(kinds(r).contains(Kind::BoundaryEdge));
  EXPECT_TRUE(kinds(r).contains(Kind::SelfIntersection));
}

TEST(SurfaceCheck, ZeroAreaSliverIsFound) {
  // Split triangle abc at the midpoint m of ab into amc and mbc, and close the gap along ab
  // with the sliver abm: closed, manifold and oriented, with one collinear triangle.
  TriangleSoup s = box_surface(4);
  const Triangle abc = s.triangles[0];
  const VertexId a = abc.v[0], b = abc.v[1], c = abc.v[2];
  const Point3 pa = s.point(a), pb = s.point(b);
  const VertexId m(s.points.size());
  s.points.push_back({(pa.x + pb.x) / 2, (pa.y + pb.y) / 2, (pa.z + pb.z) / 2});  // exact
  s.triangles[0] = {{a, m, c}};
  s.triangles.push_back({{m, b, c}});
  const std::size_t sliver = s.triangles.size();
  s.triangles.push_back({{a, b, m}});
  const SurfaceReport r = check_surface(s);
  const auto zero = of_kind(r, Kind::ZeroArea);
  ASSERT_EQ(zero.size(), 1u) << describe(r);
  EXPECT_EQ(zero[0].triangles, std::vector<std::size_t>{sliver});
  // The split triangles lie along the neighbour's edge ab without sharing it: a T-junction,
  // which is a (touching) self-intersection. The topology is sound.
  EXPECT_EQ(kinds(r), (std::set{Kind::ZeroArea, Kind::SelfIntersection})) << describe(r);
  for (const auto& p : of_kind(r, Kind::SelfIntersection)) {
    const std::set<std::size_t> ts = as_set(p.triangles);
    EXPECT_TRUE(ts.contains(0) || ts.contains(sliver - 1)) << p.message;
  }
  EXPECT_NEAR(r.enclosed_volume, 1.0, 1e-12);
}

TEST(SurfaceCheck, VertexPushedThroughOppositeFaceSelfIntersects) {
  TriangleSoup s = box_surface(4);
  const VertexId v = find_vertex(s, {0.5, 0.5, 1});
  s.points[v.index()].z = -0.5;
  const SurfaceReport r = check_surface(s);
  EXPECT_EQ(kinds(r), std::set{Kind::SelfIntersection}) << describe(r);
  const auto hits = of_kind(r, Kind::SelfIntersection);
  ASSERT_FALSE(hits.empty());
  for (const auto& p : hits) {
    ASSERT_EQ(p.triangles.size(), 2u);
    const Triangle &f = s.triangles[p.triangles[0]], &g = s.triangles[p.triangles[1]];
    EXPECT_NE(uses(f, v), uses(g, v)) << p.message;  // one moved triangle, one other
    const Triangle& other = uses(f, v) ? g : f;
    for (const VertexId w : other.v) EXPECT_EQ(s.point(w).z, 0.0) << p.message;  // the bottom
    EXPECT_GE(p.where.z, 0.0);
    EXPECT_LE(p.where.z, 0.0);  // the witness lies on the bottom face
  }
  expect_one_line_messages(r);
}

TEST(SurfaceCheck, TetrahedraSharingATipAreNonManifoldAtIt) {
  TriangleSoup s;
  s.points = {{0, 0, 0}, {1, 0, 1}, {0, 1, 1}, {-1, -1, 1}, {1, 0, -1}, {0, 1, -1}, {-1, -1, -1}};
  add_tetrahedron(s, VertexId(0), VertexId(1), VertexId(2), VertexId(3));
  add_tetrahedron(s, VertexId(0), VertexId(5), VertexId(4), VertexId(6));
  const SurfaceReport r = check_surface(s);
  EXPECT_EQ(kinds(r), std::set{Kind::NonManifoldVertex}) << describe(r);
  const auto nm = of_kind(r, Kind::NonManifoldVertex);
  ASSERT_EQ(nm.size(), 1u);
  EXPECT_EQ(nm[0].vertices, std::vector<std::size_t>{0});
  EXPECT_EQ(nm[0].triangles, (std::vector<std::size_t>{0, 1, 3, 4, 5, 7}));
  EXPECT_EQ(r.n_components, 2u);
  EXPECT_GT(r.enclosed_volume, 0);
}

TEST(SurfaceCheck, OverlappingBoxesSelfIntersect) {
  const TriangleSoup first = box_surface(2);
  const TriangleSoup s = concatenate(first, box_surface(2, {0.3, 0.3, 0.3}, {1.3, 1.3, 1.3}));
  const std::size_t split = first.triangles.size();
  SurfaceCheckOptions all;
  all.max_problems_per_kind = std::numeric_limits<std::size_t>::max();
  const SurfaceReport r = check_surface(s, all);
  EXPECT_EQ(kinds(r), std::set{Kind::SelfIntersection}) << describe(r);
  EXPECT_EQ(r.n_components, 2u);
  const auto hits = of_kind(r, Kind::SelfIntersection);
  ASSERT_FALSE(hits.empty());
  for (const auto& p : hits) {
    ASSERT_EQ(p.triangles.size(), 2u);
    EXPECT_LT(p.triangles[0], split);
    EXPECT_GE(p.triangles[1], split);
    const std::string prefix = "triangles " + std::to_string(p.triangles[0]) + " and " +
                               std::to_string(p.triangles[1]) + " intersect near (";
    EXPECT_EQ(p.message.rfind(prefix, 0), 0u) << p.message;
  }
  expect_one_line_messages(r);

  // Capped, the report keeps the smallest pairs and still counts them all.
  SurfaceCheckOptions capped;
  capped.max_problems_per_kind = 2;
  const SurfaceReport c = check_surface(s, capped);
  ASSERT_EQ(c.problems.size(), 2u);
  EXPECT_EQ(c.problems_total, r.problems_total);
  EXPECT_EQ(c.problems[0].triangles, hits[0].triangles);
  EXPECT_EQ(c.problems[1].triangles, hits[1].triangles);

  SurfaceCheckOptions off;
  off.self_intersections = false;
  EXPECT_TRUE(check_surface(s, off).valid());
}

TEST(SurfaceCheck, NonFiniteCoordinatesAreFoundAndSkipped) {
  TriangleSoup s = box_surface(2);
  s.points[3].x = std::numeric_limits<double>::quiet_NaN();
  s.points[8].z = std::numeric_limits<double>::infinity();
  const SurfaceReport r = check_surface(s);  // must not reach the exact predicates with them
  EXPECT_EQ(kinds(r), std::set{Kind::NonFinite}) << describe(r);
  const auto bad = of_kind(r, Kind::NonFinite);
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad[0].vertices, std::vector<std::size_t>{3});
  EXPECT_EQ(bad[1].vertices, std::vector<std::size_t>{8});
  EXPECT_EQ(r.enclosed_volume, 0.0);
}

TEST(SurfaceCheck, InvalidIndicesAreFoundAndSkipped) {
  TriangleSoup s = box_surface(2);
  const std::size_t nv = s.points.size();
  s.triangles[4].v[1] = VertexId(nv + 5);
  s.triangles[9].v[2] = s.triangles[9].v[0];
  const SurfaceReport r = check_surface(s);
  const auto bad = of_kind(r, Kind::InvalidIndex);
  ASSERT_EQ(bad.size(), 2u) << describe(r);
  EXPECT_EQ(bad[0].triangles, std::vector<std::size_t>{4});
  EXPECT_EQ(bad[0].vertices, std::vector<std::size_t>{nv + 5});
  EXPECT_EQ(bad[1].triangles, std::vector<std::size_t>{9});
  // The skipped triangles leave holes, and nothing else.
  EXPECT_EQ(kinds(r), (std::set{Kind::InvalidIndex, Kind::BoundaryEdge})) << describe(r);
  EXPECT_EQ(of_kind(r, Kind::BoundaryEdge).size(), 6u);
  expect_one_line_messages(r);
}

TEST(SurfaceCheck, ProblemsAreCappedPerKindButCounted) {
  TriangleSoup s;  // ten separate triangles: 30 boundary edges
  for (int i = 0; i < 10; ++i) {
    const auto base = static_cast<std::uint32_t>(s.points.size());
    s.points.push_back({2.0 * i, 0, 0});
    s.points.push_back({2.0 * i + 1, 0, 0});
    s.points.push_back({2.0 * i, 1, 0});
    s.triangles.push_back({{VertexId(base), VertexId(base + 1), VertexId(base + 2)}});
  }
  for (const std::size_t cap : {std::size_t{0}, std::size_t{4}, std::size_t{100}}) {
    SurfaceCheckOptions o;
    o.max_problems_per_kind = cap;
    const SurfaceReport r = check_surface(s, o);
    EXPECT_EQ(r.problems_total, 30u);
    EXPECT_EQ(r.problems.size(), std::min<std::size_t>(cap, 30));
    EXPECT_EQ(of_kind(r, Kind::BoundaryEdge).size(), r.problems.size());
    EXPECT_EQ(r.n_components, 10u);
  }
}

// ---------------------------------------------------------------------------------------------
// Self-intersections against brute force: every pair of eligible triangles through the kernel.

bool collinear(const Point3& a, const Point3& b, const Point3& c) {
  return orient2d({a.x, a.y}, {b.x, b.y}, {c.x, c.y}) == Sign::Zero &&
         orient2d({a.y, a.z}, {b.y, b.z}, {c.y, c.z}) == Sign::Zero &&
         orient2d({a.z, a.x}, {b.z, b.x}, {c.z, c.x}) == Sign::Zero;
}

TEST(SurfaceCheck, SelfIntersectionsMatchBruteForce) {
  // Random triangles on few lattice points of two planes (one tilted, so coplanar tests go to
  // the exact layers), with repeated points: contacts, shared vertices and edges, overlaps,
  // T-junctions, coincident points and collinear triangles are all common.
  auto rng = test::seeded_rng(41);
  std::uniform_int_distribution<int> coord(0, 3), plane(0, 3), pick(0, 29), tri_count(5, 40);
  for (int round = 0; round < 300; ++round) {
    TriangleSoup s;
    for (int i = 0; i < 30; ++i) {
      const double u = coord(rng), v = coord(rng);
      if (plane(rng) == 0)
        s.points.push_back({u, v, 1});  // z = 1
      else
        s.points.push_back({u + v, 2 * u - v, u + 3 * v});  // a tilted plane through 0
    }
    const int n = tri_count(rng);
    for (int t = 0; t < n; ++t) {
      const int a = pick(rng), b = pick(rng), c = pick(rng);
      if (a == b || b == c || a == c) continue;
      s.triangles.push_back({{VertexId(a), VertexId(b), VertexId(c)}});
    }
    std::set<std::pair<std::size_t, std::size_t>> expected;
    for (std::size_t i = 0; i < s.triangles.size(); ++i)
      for (std::size_t j = i + 1; j < s.triangles.size(); ++j) {
        const auto& p = s.triangles[i].v;
        const auto& q = s.triangles[j].v;
        if (collinear(s.point(p[0]), s.point(p[1]), s.point(p[2])) ||
            collinear(s.point(q[0]), s.point(q[1]), s.point(q[2])))
          continue;
        const auto vx = [&](VertexId v) { return Vertex{s.point(v), v.value}; };
        if (triangle_triangle_conflict<Exact>(vx(p[0]), vx(p[1]), vx(p[2]), vx(q[0]), vx(q[1]),
                                              vx(q[2])))
          expected.emplace(i, j);
      }
    SurfaceCheckOptions o;
    o.max_problems_per_kind = std::numeric_limits<std::size_t>::max();
    const SurfaceReport r = check_surface(s, o);
    std::set<std::pair<std::size_t, std::size_t>> found;
    for (const auto& p : of_kind(r, Kind::SelfIntersection))
      found.emplace(p.triangles.at(0), p.triangles.at(1));
    ASSERT_EQ(found, expected) << "round " << round << "\n" << describe(r);
  }
}

// ---------------------------------------------------------------------------------------------
// About 10^6 triangles: prints the time, asserts only the verdict.

void time_check(const std::string& what, const TriangleSoup& s) {
  // Wall and processor time: the machine may be shared, and the check is single-threaded.
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t start_cpu = std::clock();
  const SurfaceReport r = check_surface(s);
  const double cpu = double(std::clock() - start_cpu) / CLOCKS_PER_SEC;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ timing   ] check_surface on " << what << ": " << r.n_triangles << " triangles, "
            << r.n_vertices << " vertices in " << wall << " s (cpu " << cpu << " s)\n";
  EXPECT_TRUE(r.valid()) << describe(r);
  EXPECT_EQ(r.n_components, 1u);
  EXPECT_EQ(r.n_edges, 3 * r.n_triangles / 2);
}

TEST(SurfaceCheck, TimingIcosphereMillionTriangles) {
  time_check("icosphere level 8", make_icosphere(8));  // 1,310,720 triangles
}

TEST(SurfaceCheck, TimingBoxMillionTriangles) {
  time_check("box 289 x 289 per face", box_surface(289));  // 1,002,252 triangles, coplanar faces
}

}  // namespace
}  // namespace tetfront
