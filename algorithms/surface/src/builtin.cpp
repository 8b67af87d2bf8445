#include "tetfront/surface/builtin.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace tetfront {

TriangleSoup make_box(int n) {
  if (n < 1) throw std::invalid_argument("box: n must be at least 1, got " + std::to_string(n));
  TriangleSoup s;
  std::map<std::array<int, 3>, VertexId> ids;  // grid point -> vertex, shared between faces
  auto vertex = [&](std::array<int, 3> g) {
    const auto [it, inserted] = ids.try_emplace(g, VertexId(s.points.size()));
    if (inserted)
      s.points.push_back({double(g[0]) / n, double(g[1]) / n, double(g[2]) / n});
    return it->second;
  };
  int label = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      ++label;
      // (u, w) are the other two axes in increasing order; the outward normal is +-axis.
      const int u = axis == 0 ? 1 : 0, w = axis == 2 ? 1 : 2;
      // (e_u x e_w) = +e_axis for axis 0 and 2, -e_axis for axis 1.
      const bool uw_is_outward = (axis != 1) == (side == 1);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[axis] = side * n;
            g[u] = i + di;
            g[w] = j + dj;
            return vertex(g);
          };
          const VertexId p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1), p01 = at(0, 1);
          if (uw_is_outward) {
            s.triangles.push_back({{p00, p10, p11}, label});
            s.triangles.push_back({{p00, p11, p01}, label});
          } else {
            s.triangles.push_back({{p00, p11, p10}, label});
            s.triangles.push_back({{p00, p01, p11}, label});
          }
        }
    }
  return s;
}

TriangleSoup make_icosphere(int level) {
  if (level < 0 || level > 10)
    throw std::invalid_argument("sphere: level must be in 0..10, got " + std::to_string(level));
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Point3> p{{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto project = [](Point3 q) {
    const double r = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    return Point3{q.x / r, q.y / r, q.z / r};
  };
  for (auto& q : p) q = project(q);
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = mid.try_emplace(key, int(p.size()));
      if (inserted)
        p.push_back(project({(p[a].x + p[b].x) / 2, (p[a].y + p[b].y) / 2, (p[a].z + p[b].z) / 2}));
      return it->second;
    };
    std::vector<std::array<int, 3>> g;
    g.reserve(4 * f.size());
    for (const auto& tri : f) {
      const int ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]),
                ca = midpoint(tri[2], tri[0]);
      g.push_back({tri[0], ab, ca});
      g.push_back({tri[1], bc, ab});
      g.push_back({tri[2], ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  TriangleSoup s;
  s.points = std::move(p);
  for (const auto& tri : f)
    s.triangles.push_back({{VertexId(tri[0]), VertexId(tri[1]), VertexId(tri[2])}, 1});
  return s;
}

}  // namespace tetfront
