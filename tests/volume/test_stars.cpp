// The AFT's stars: star_apex's searches stop evaluating a point at the first cone that cannot
// beat the best so far. The oracle here evaluates every cone of every point it looks at (the
// same searches, no early exit); apex, new point and the decision must be the same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "front_state.hpp"
#include "stars.hpp"
#include "tetfront/improve/pattern_search.hpp"
#include "tetfront/kernel/measures.hpp"

namespace tetfront::aft {
namespace {

using Tri = std::array<std::uint32_t, 3>;

// A closed piece: the icosahedron, subdivided `levels` times, its vertices pushed out or in by
// up to `bumps` of the radius, faces oriented outwards (the front's normals point out of what
// is left to mesh).
void sphere_piece(int levels, double bumps, std::mt19937_64& rng, std::vector<Point3>& points,
                  std::vector<Tri>& faces) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
           {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
           {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  auto unit = [](Point3 p) {
    const double n = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    return Point3{p.x / n, p.y / n, p.z / n};
  };
  for (Point3& p : points) p = unit(p);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto middle = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, fresh] = mid.try_emplace(key, static_cast<std::uint32_t>(points.size()));
      if (fresh) {
        const Point3 &p = points[a], &q = points[b];
        points.push_back(unit({(p.x + q.x) / 2, (p.y + q.y) / 2, (p.z + q.z) / 2}));
      }
      return it->second;
    };
    std::vector<Tri> finer;
    for (const Tri& f : faces) {
      const std::uint32_t ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      finer.insert(finer.end(), {Tri{f[0], ab, ca}, Tri{ab, f[1], bc}, Tri{ca, bc, f[2]}, Tri{ab, bc, ca}});
    }
    faces = finer;
  }
  std::uniform_real_distribution<double> bump(1 - bumps, 1 + bumps);
  for (Point3& p : points) {
    const double s = bump(rng);
    p = {s * p.x, s * p.y, s * p.z};
  }
  for (Tri& f : faces) {
    const Point3 &a = points[f[0]], &b = points[f[1]], &c = points[f[2]];
    const double u[3] = {b.x - a.x, b.y - a.y, b.z - a.z}, w[3] = {c.x - a.x, c.y - a.y, c.z - a.z};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    if (n[0] * (a.x + b.x + c.x) + n[1] * (a.y + b.y + c.y) + n[2] * (a.z + b.z + c.z) < 0) std::swap(f[1], f[2]);
  }
}

struct Oracle {
  std::uint32_t apex = FrontState::kNone;
  double best = -INFINITY;  ///< the apex's worst cone
  Point3 x{};               ///< the pattern search's point
  double wx = 0;            ///< its worst cone
};

// star_apex's searches with every cone of every point evaluated.
Oracle oracle(const FrontState& front, const std::vector<Point3>& points,
              const std::vector<std::uint32_t>& comp, double rho) {
  std::vector<std::uint32_t> verts;
  for (std::uint32_t g : comp)
    for (std::uint32_t v : front.face(g).v) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  auto all_cones = [&](const Point3& x, std::uint32_t apex) {
    std::vector<double> q;
    for (std::uint32_t g : comp) {
      const FaceRec& f = front.face(g);
      if (std::find(f.v.begin(), f.v.end(), apex) != f.v.end()) continue;
      q.push_back(quality(points[f.v[0]], points[f.v[2]], points[f.v[1]], x) / f.scale);
    }
    return q.empty() ? INFINITY : *std::min_element(q.begin(), q.end());
  };
  Oracle o;
  for (std::uint32_t v : verts) {
    const double w = all_cones(points[v], v);
    if (w > o.best) o.best = w, o.apex = v;
  }
  Point3 c{0, 0, 0};
  for (std::uint32_t v : verts) c = {c.x + points[v].x, c.y + points[v].y, c.z + points[v].z};
  c = {c.x / verts.size(), c.y / verts.size(), c.z / verts.size()};
  double reach = 0;
  for (std::uint32_t v : verts) reach = std::max(reach, std::sqrt(dist2(c, points[v])));
  o.wx = all_cones(c, FrontState::kNone);
  o.x = pattern_search(c, o.wx, 0.25 * reach, 1e-4 * rho, 200,
                       [&](const Point3& y, double) { return all_cones(y, FrontState::kNone); },
                       [](const Point3&, double, double, std::vector<Point3>&) {});
  return o;
}

TEST(Stars, EarlyExitGivesTheFullEvaluationsChoice) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(0, 1);
  int vertex_apexes = 0, new_points = 0, refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Point3> points;
    std::vector<Tri> tris;
    sphere_piece(trial % 3, 0.02 + 0.3 * unit(rng), rng, points, tris);
    FrontState front(points, {-2, -2, -2}, 4, 1.2);
    front.reserve(points.size(), tris.size());
    std::vector<std::uint32_t> comp;
    for (const Tri& f : tris) {
      const std::uint32_t g = front.add(f, 0);
      // Some faces with a lowered threshold scale, as the AFT gives needles of the input.
      front.face(g).scale = unit(rng) < 0.2 ? 0.3 + 0.7 * unit(rng) : 1.0;
      comp.push_back(g);
    }
    const double rho = 0.05 + 0.2 * unit(rng);
    const Oracle o = oracle(front, points, comp, rho);
    ASSERT_NE(o.apex, FrontState::kNone);
    for (double weight : {0.2, 0.6, 1.0, 4.0})
      for (double floor : {-1.0, 0.05, 0.3, 0.6}) {
        const auto got = star_apex(front, points, comp, floor, rho, weight);
        const bool use_new = o.wx * weight > o.best;
        const double q = use_new ? o.wx : o.best;
        bool expect = q >= floor;
        if (expect && use_new)
          for (const Point3& p : points) expect = expect && !(4 * dist2(o.x, p) < rho * rho);
        ASSERT_EQ(got.has_value(), expect) << trial << " " << weight << " " << floor;
        if (!got) {
          ++refused;
          continue;
        }
        ASSERT_EQ(got->is_new, use_new) << trial;
        if (use_new) {
          ++new_points;
          EXPECT_EQ(got->apex, points.size());
          // Bit for bit: the same pattern search through the same points.
          EXPECT_EQ(got->p.x, o.x.x) << trial;
          EXPECT_EQ(got->p.y, o.x.y) << trial;
          EXPECT_EQ(got->p.z, o.x.z) << trial;
        } else {
          ++vertex_apexes;
          EXPECT_EQ(got->apex, o.apex) << trial;
          EXPECT_EQ(got->p, points[o.apex]) << trial;
        }
      }
  }
  // Every path was taken.
  EXPECT_GT(vertex_apexes, 20);
  EXPECT_GT(new_points, 20);
  EXPECT_GT(refused, 20);
}

}  // namespace
}  // namespace tetfront::aft
