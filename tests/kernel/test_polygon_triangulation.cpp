// Polygon triangulation: ear clipping and the best (largest smallest angle) triangulation.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <vector>

#include "tetfront/kernel/ear_clipping.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

using Tri = std::array<std::uint32_t, 3>;

double smallest(const std::vector<Point2>& p, const std::vector<Tri>& t) {
  double m = INFINITY;
  for (const Tri& x : t) m = std::min(m, smallest_angle(p[x[0]], p[x[1]], p[x[2]]));
  return m;
}

// A triangulation of the polygon: n - 2 triangles, each turned the polygon's way (exact), and
// each polygon edge in one of them, each other edge in two (then they tile it: the sum of their
// indicators is the polygon's winding number).
void expect_triangulation(const std::vector<Point2>& p, Sign sense, const std::vector<Tri>& t) {
  const std::size_t n = p.size();
  ASSERT_EQ(t.size(), n - 2);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Tri& x : t) {
    EXPECT_EQ(orient2d(p[x[0]], p[x[1]], p[x[2]]), sense);
    for (int i = 0; i < 3; ++i) ++directed[{x[i], x[(i + 1) % 3]}];
  }
  for (const auto& [e, k] : directed) {
    EXPECT_EQ(k, 1);
    const bool boundary = e.second == (e.first + 1) % n;
    EXPECT_EQ(directed.count({e.second, e.first}), boundary ? 0u : 1u);
  }
  for (std::uint32_t i = 0; i < n; ++i) EXPECT_EQ(directed.count({i, static_cast<std::uint32_t>((i + 1) % n)}), 1u);
}

// Every triangulation by the polygon's index structure whose triangles are all turned its way
// (those are exactly the triangulations of a simple polygon), searched for the largest
// smallest angle: the oracle for triangulate_best.
double brute_best(const std::vector<Point2>& p, Sign sense) {
  const std::size_t n = p.size();
  std::map<std::pair<std::size_t, std::size_t>, double> memo;
  std::function<double(std::size_t, std::size_t)> go = [&](std::size_t i, std::size_t j) -> double {
    if (j == i + 1) return INFINITY;
    const auto it = memo.find({i, j});
    if (it != memo.end()) return it->second;
    double b = -1;
    for (std::size_t k = i + 1; k < j; ++k) {
      if (orient2d(p[i], p[k], p[j]) != sense) continue;
      const double l = go(i, k), r = go(k, j);
      if (l < 0 || r < 0) continue;
      b = std::max(b, std::min({smallest_angle(p[i], p[k], p[j]), l, r}));
    }
    return memo[{i, j}] = b;
  };
  return go(0, n - 1);
}

// mpi.off's polygon of 8 vertices (libcgal-demo, face of vertices 0 34 6 21 22 9 58 19, in its
// (x, z) projection): four of them on one line (x = -6.024, to 2e-5), with a notch of 0.007-
// 0.017 between two of them. The greedy ears end on three of the four, a cap 1e-5 rad wide
// (the thin face on which geometry recovery cycled); the best triangulation has none.
TEST(PolygonTriangulation, TheBestHasNoCapWhereGreedyEarsLeaveOne) {
  const std::vector<Point2> p = {{-10.0402, -10.0402}, {-6.02409, -6.02409}, {-6.02408, -4.01605},
                                 {-6.01685, -4.01605}, {-6.0072, 4.01604},   {-6.02406, 4.01604},
                                 {-6.02405, 10.0321},  {-9.99992, 10.0401}};
  const Sign sense = Sign::Positive;
  std::vector<Tri> ears, best;
  ASSERT_TRUE(ear_clip(p, sense, ears));
  ASSERT_TRUE(triangulate_best(p, sense, best));
  expect_triangulation(p, sense, ears);
  expect_triangulation(p, sense, best);
  EXPECT_LT(smallest(p, ears), 1e-5);
  EXPECT_GT(smallest(p, best), 5e-4);  // the notch's needles: 0.007 over 8
  EXPECT_EQ(smallest(p, best), brute_best(p, sense));
}

// Random polygons of 4 to 10 vertices by angle around the origin (simple, often not convex, where
// no angle gap exceeds pi), both senses: a triangulation whose smallest angle is the brute
// force's, never below the greedy ears'; none where the brute force finds none.
TEST(PolygonTriangulation, TheBestMatchesTheBruteForceOnRandomPolygons) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int worse_ears = 0, none = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const std::size_t n = 4 + trial % 7;
    std::vector<double> angle;
    for (std::size_t k = 0; k < n; ++k) angle.push_back(2 * M_PI * u(rng));
    std::sort(angle.begin(), angle.end());
    std::vector<Point2> p;
    for (double a : angle) {
      const double r = 0.2 + u(rng);
      p.push_back({r * std::cos(a), r * std::sin(a)});
    }
    Sign sense = Sign::Positive;
    if (trial % 2) std::reverse(p.begin(), p.end()), sense = Sign::Negative;
    std::vector<Tri> best, ears;
    const double oracle = brute_best(p, sense);
    if (oracle < 0) {  // an angle gap over pi: the polygon can cross itself
      EXPECT_FALSE(triangulate_best(p, sense, best)) << "trial " << trial;
      ++none;
      continue;
    }
    ASSERT_TRUE(triangulate_best(p, sense, best)) << "trial " << trial;
    expect_triangulation(p, sense, best);
    EXPECT_EQ(smallest(p, best), oracle) << "trial " << trial;
    if (ear_clip(p, sense, ears)) {
      EXPECT_GE(smallest(p, best), smallest(p, ears)) << "trial " << trial;
      worse_ears += smallest(p, ears) < smallest(p, best);
    }
  }
  EXPECT_LT(none, 60);
  EXPECT_GT(worse_ears, 20);  // the greedy order is often not the best
}

TEST(PolygonTriangulation, NoTriangulationOfACollinearPolygon) {
  const std::vector<Point2> p = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  std::vector<Tri> out;
  EXPECT_FALSE(triangulate_best(p, Sign::Positive, out));
  EXPECT_TRUE(out.empty());
}

// A self-overlapping "polygon" (a bow tie): no triangle of it is turned one way everywhere.
TEST(PolygonTriangulation, NoTriangulationOfABowTie) {
  const std::vector<Point2> p = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  std::vector<Tri> out;
  EXPECT_FALSE(triangulate_best(p, Sign::Positive, out));
  EXPECT_FALSE(triangulate_best(p, Sign::Negative, out));
}

}  // namespace
}  // namespace tetfront
