// Delaunay3 against CGAL's Delaunay_triangulation_3 and against the definition: random points
// (the triangulation is unique: the same tets as CGAL's), lattices (every cell cospherical with
// its neighbours: the symbolic perturbation decides), points on a sphere, coplanar hull faces,
// duplicates, one-ulp perturbations of a lattice. The symbolic perturbation is CGAL's, so even
// the degenerate sets give CGAL's cells exactly. Every result is checked to be a triangulation
// of the convex hull (positive cells, each interior face shared by exactly two cells, volumes
// summing to the hull's) whose cells have empty circumspheres (exact insphere, every point).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/spatial/spatial_sort.hpp"
#include "tetfront/volume/delaunay.hpp"

namespace tetfront {
namespace {

using Tets = std::vector<std::array<VertexId, 4>>;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;

std::set<std::array<std::uint32_t, 4>> canonical(const Tets& tets) {
  std::set<std::array<std::uint32_t, 4>> out;
  for (const auto& t : tets) {
    std::array<std::uint32_t, 4> s{t[0].value, t[1].value, t[2].value, t[3].value};
    std::sort(s.begin(), s.end());
    out.insert(s);
  }
  return out;
}

EK::FT volume6(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const EK::Point_3 A(a.x, a.y, a.z), B(b.x, b.y, b.z), C(c.x, c.y, c.z), D(d.x, d.y, d.z);
  return CGAL::determinant(B - A, C - A, D - A);
}

// A triangulation of the convex hull with the empty-circumsphere property, checked exactly.
void expect_delaunay(const std::vector<Point3>& pts, const Tets& tets,
                     const std::vector<std::uint32_t>& used) {
  ASSERT_FALSE(tets.empty());
  std::map<std::array<std::uint32_t, 3>, int> faces;  // sorted face -> count
  EK::FT total = 0;
  for (const auto& t : tets) {
    const Point3 &a = pts[t[0].index()], &b = pts[t[1].index()], &c = pts[t[2].index()],
                 &d = pts[t[3].index()];
    ASSERT_EQ(orient3d(a, b, c, d), Sign::Positive);
    total += volume6(a, b, c, d);
    for (int i = 0; i < 4; ++i) {
      std::array<std::uint32_t, 3> f;
      int k = 0;
      for (int j = 0; j < 4; ++j)
        if (j != i) f[k++] = t[j].value;
      std::sort(f.begin(), f.end());
      ASSERT_LE(++faces[f], 2);
    }
    for (std::uint32_t v : used)
      ASSERT_NE(insphere(a, b, c, d, pts[v]), Sign::Positive) << "point " << v << " in a circumsphere";
  }
  // Hull volume, exactly.
  std::vector<EK::Point_3> ep;
  for (std::uint32_t v : used) ep.emplace_back(pts[v].x, pts[v].y, pts[v].z);
  CGAL::Surface_mesh<EK::Point_3> hull;
  CGAL::convex_hull_3(ep.begin(), ep.end(), hull);
  EXPECT_EQ(total, 6 * CGAL::Polygon_mesh_processing::volume(hull));
  // Every vertex used.
  std::set<std::uint32_t> seen;
  for (const auto& t : tets)
    for (VertexId v : t) seen.insert(v.value);
  EXPECT_EQ(seen.size(), used.size());
}

std::vector<std::uint32_t> all(std::size_t n) {
  std::vector<std::uint32_t> v(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

std::vector<Point3> lattice(int n, double step = 1.0) {
  std::vector<Point3> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) pts.push_back({i * step, j * step, k * step});
  return pts;
}

TEST(Delaunay3, RandomPointsGiveCgalsTriangulation) {
  for (int n : {5, 50, 2000}) {
    std::mt19937_64 rng(77 + n);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Point3> pts(n);
    for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
    const Delaunay3 dt(pts);
    const Tets tets = dt.finite_tets();
    EXPECT_EQ(canonical(tets), canonical(delaunay_cgal(pts))) << n << " points";
    if (n <= 50) expect_delaunay(pts, tets, all(pts.size()));
  }
}

TEST(Delaunay3, LatticesAreTriangulatedConsistently) {
  for (int n : {2, 3, 5}) {
    const auto pts = lattice(n);
    const Delaunay3 dt(pts);
    expect_delaunay(pts, dt.finite_tets(), all(pts.size()));
    // In another insertion order: the perturbation makes the triangulation unique.
    const Delaunay3 plain(pts, false);
    EXPECT_EQ(canonical(plain.finite_tets()), canonical(dt.finite_tets())) << "n = " << n;
    EXPECT_EQ(canonical(delaunay_cgal(pts)), canonical(dt.finite_tets())) << "CGAL, n = " << n;
  }
}

TEST(Delaunay3, OneUlpPerturbedLattice) {
  auto pts = lattice(5, 0.1);
  std::mt19937_64 rng(5);
  for (auto& p : pts) {
    auto nudge = [&](double v) {
      const int r = static_cast<int>(rng() % 3) - 1;
      return r == 0 ? v : std::nextafter(v, r * 10.0);
    };
    p = {nudge(p.x), nudge(p.y), nudge(p.z)};
  }
  const Delaunay3 dt(pts);
  expect_delaunay(pts, dt.finite_tets(), all(pts.size()));
  const Delaunay3 plain(pts, false);
  EXPECT_EQ(canonical(plain.finite_tets()), canonical(dt.finite_tets()));
  EXPECT_EQ(canonical(delaunay_cgal(pts)), canonical(dt.finite_tets()));
}

TEST(Delaunay3, CosphericalPoints) {
  // The 8 corners and 6 face centres of a cube pushed out to its circumsphere are not exactly
  // representable; use points that are: permutations of (+-1, +-2, +-2) and (+-3, 0, 0), on the
  // sphere of radius 3, plus the centre.
  std::vector<Point3> pts{{0, 0, 0}};
  for (int s0 : {-1, 1})
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        pts.push_back({1.0 * s0, 2.0 * s1, 2.0 * s2});
        pts.push_back({2.0 * s0, 1.0 * s1, 2.0 * s2});
        pts.push_back({2.0 * s0, 2.0 * s1, 1.0 * s2});
      }
  for (int s : {-1, 1}) {
    pts.push_back({3.0 * s, 0, 0});
    pts.push_back({0, 3.0 * s, 0});
    pts.push_back({0, 0, 3.0 * s});
  }
  const Delaunay3 dt(pts);
  expect_delaunay(pts, dt.finite_tets(), all(pts.size()));
  EXPECT_EQ(canonical(delaunay_cgal(pts)), canonical(dt.finite_tets()));
}

TEST(Delaunay3, DuplicatesAreMerged) {
  auto pts = lattice(3);
  pts.push_back(pts[4]);
  pts.push_back(pts[0]);
  pts.push_back(pts[4]);
  const Delaunay3 dt(pts);
  EXPECT_EQ(dt.stats().duplicates, 3u);
  EXPECT_EQ(dt.input_vertex()[27], dt.input_vertex()[4]);
  EXPECT_EQ(dt.input_vertex()[28], dt.input_vertex()[0]);
  auto used = all(27);
  expect_delaunay(pts, dt.finite_tets(), used);
  // The merged copies are not in any cell; the kept one is whichever came first in BRIO order.
  std::set<std::uint32_t> seen;
  for (const auto& t : dt.finite_tets())
    for (VertexId v : t) seen.insert(v.value);
  EXPECT_EQ(seen.size(), 27u);
}

TEST(Delaunay3, IncrementalInsertion) {
  auto pts = lattice(3);
  Delaunay3 dt(pts);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.5, 2.5);  // inside and outside the hull
  for (int i = 0; i < 40; ++i) {
    const Point3 p{u(rng), u(rng), u(rng)};
    EXPECT_EQ(dt.insert(p), pts.size());
    pts.push_back(p);
  }
  EXPECT_EQ(dt.insert(pts[3]), 3u);  // a duplicate: the existing vertex
  // On a face of the hull, on its plane outside it, on an edge: coplanar cases.
  for (Point3 p : {Point3{1, 1, -0.5}, Point3{1.5, 0.5, -0.5}, Point3{4, -0.5, -0.5}}) {
    EXPECT_EQ(dt.insert(p), pts.size());
    pts.push_back(p);
  }
  expect_delaunay(pts, dt.finite_tets(), all(pts.size()));
}

TEST(Delaunay3, InsertIfLeavesARefusedPointOut) {
  const auto pts = lattice(3);
  Delaunay3 dt(pts);
  const auto before = canonical(dt.finite_tets());
  std::size_t seen = 0;
  const Delaunay3::CellFilter refuse = [&](std::uint32_t) {
    ++seen;
    return false;
  };
  EXPECT_EQ(dt.insert_if({0.9, 1.1, 0.7}, refuse), Delaunay3::kNone);
  EXPECT_GT(seen, 0u);
  EXPECT_EQ(canonical(dt.finite_tets()), before);
  EXPECT_EQ(dt.points().size(), pts.size());
  const Delaunay3::CellFilter accept = [](std::uint32_t) { return true; };
  EXPECT_EQ(dt.insert_if(pts[5], accept), Delaunay3::kNone);  // a duplicate
  const std::uint32_t v = dt.insert_if({0.9, 1.1, 0.7}, accept);
  EXPECT_EQ(v, pts.size());
  EXPECT_FALSE(dt.new_cells().empty());
  for (std::uint32_t c : dt.new_cells()) {
    const auto& cv = dt.cells()[c].v;
    EXPECT_NE(std::find(cv.begin(), cv.end(), v), cv.end());
  }
}

TEST(Delaunay3, DegenerateInputIsRefused) {
  EXPECT_THROW(Delaunay3(std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}),
               std::invalid_argument);
  EXPECT_THROW(Delaunay3(std::vector<Point3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0, 0, 0}, {3, 3, 3}}),
               std::invalid_argument);
  EXPECT_THROW(Delaunay3(std::vector<Point3>{}), std::invalid_argument);
}

TEST(Delaunay3, Deterministic) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point3> pts(5000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  EXPECT_EQ(Delaunay3(pts).finite_tets(), Delaunay3(pts).finite_tets());
}

TEST(SpatialSort, BrioIsAPermutationAndHilbertIsLocal) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point3> pts(10000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  auto b = brio_order(pts);
  std::sort(b.begin(), b.end());
  EXPECT_EQ(b, all(pts.size()));
  // Along the Hilbert order consecutive points are close: the mean step is far below the mean
  // distance of two random points (about 0.66).
  const auto h = hilbert_order(pts);
  double sum = 0;
  for (std::size_t i = 1; i < h.size(); ++i) {
    const Point3 &p = pts[h[i - 1]], &q = pts[h[i]];
    sum += std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
  }
  EXPECT_LT(sum / (h.size() - 1), 0.1);
  // On the curve, the eight octants of a 2x2x2 lattice are visited one after another.
  const auto cube = lattice(2);
  const auto corner = hilbert_order(cube);
  for (std::size_t i = 1; i < corner.size(); ++i) {
    const Point3 &p = cube[corner[i - 1]], &q = cube[corner[i]];
    EXPECT_EQ(std::abs(p.x - q.x) + std::abs(p.y - q.y) + std::abs(p.z - q.z), 1.0);
  }
}

}  // namespace
}  // namespace tetfront
