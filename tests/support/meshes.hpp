// Meshes with known answers for tests: the Kuhn triangulation of the unit cube grid, the
// Schönhardt polyhedron (no triangulation without Steiner points), and prisms with fan caps
// (needle triangles meeting at one vertex, as in CAD exports of cylinders), and a box with flat
// cap triangles on one bottom edge.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/tet_mesh.hpp"
#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront::test {

/// The unit cube as n^3 grid cells of 6 Kuhn tets each (paths from the cell's low corner to its
/// high corner), positively oriented; coordinates double(i) / n as in make_box(n). Region 1.
inline TetMesh kuhn_cube(int n) {
  TetMesh m;
  auto id = [n](int i, int j, int k) { return VertexId((i * (n + 1) + j) * (n + 1) + k); };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) m.points.push_back({double(i) / n, double(j) / n, double(k) / n});
  static constexpr std::array<std::array<int, 3>, 6> kPaths{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& path : kPaths) {
          std::array<int, 3> g{i, j, k};
          std::array<VertexId, 4> t;
          t[0] = id(g[0], g[1], g[2]);
          for (int s = 0; s < 3; ++s) {
            ++g[path[s]];
            t[s + 1] = id(g[0], g[1], g[2]);
          }
          // Even permutations of the axes give positive tets, odd ones negative: fix by a swap.
          const bool odd = path == std::array{0, 2, 1} || path == std::array{1, 0, 2} ||
                           path == std::array{2, 1, 0};
          if (odd) std::swap(t[2], t[3]);
          m.tets.push_back(t);
          m.region.push_back(1);
        }
  return m;
}

/// The Schönhardt polyhedron: a triangular prism with its top turned by 30 degrees and each side
/// split along the diagonal that makes it reflex. No tet on its own six vertices lies inside it.
inline TriangleSoup schoenhardt() {
  for (int diagonal = 0; diagonal < 2; ++diagonal) {
    TriangleSoup s;
    for (int i = 0; i < 3; ++i) {
      const double a = 2 * 3.14159265358979 * i / 3;
      s.points.push_back({std::cos(a), std::sin(a), 0});
    }
    for (int i = 0; i < 3; ++i) {
      const double a = 2 * 3.14159265358979 * i / 3 + 3.14159265358979 / 6;
      s.points.push_back({std::cos(a), std::sin(a), 1});
    }
    auto tri = [&](int a, int b, int c) {
      s.triangles.push_back({{VertexId(a), VertexId(b), VertexId(c)}, 1});
    };
    tri(0, 2, 1);  // bottom, outward -z
    tri(3, 4, 5);  // top, outward +z
    for (int i = 0; i < 3; ++i) {
      const int b0 = i, b1 = (i + 1) % 3, t0 = 3 + i, t1 = 3 + (i + 1) % 3;
      if (diagonal == 0) tri(b0, b1, t1), tri(b0, t1, t0);
      else tri(b0, b1, t0), tri(b1, t1, t0);
    }
    // Keep the split that is not convex: some vertex on the outer side of some face.
    bool convex = true;
    for (const Triangle& t : s.triangles)
      for (std::size_t v = 0; v < s.points.size(); ++v)
        if (orient3d(s.points[t.v[0].index()], s.points[t.v[1].index()],
                     s.points[t.v[2].index()], s.points[v]) == Sign::Positive)
          convex = false;
    if (!convex) return s;
  }
  return {};
}

/// A prism of height h over points at these angles (sorted) on the ellipse x^2 + (y / ry)^2 = 1:
/// each side a quad cut in two, each cap a fan from its first vertex. Outward, closed. Labels 1.
inline TriangleSoup prism_over_angles(const std::vector<double>& angle, double h, double ry) {
  TriangleSoup s;
  const int n = static_cast<int>(angle.size());
  for (double z : {0.0, h})
    for (double a : angle) s.points.push_back({std::cos(a), ry * std::sin(a), z});
  auto tri = [&](int a, int b, int c) { s.triangles.push_back({{VertexId(a), VertexId(b), VertexId(c)}, 1}); };
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    tri(i, j, n + j);
    tri(i, n + j, n + i);
  }
  for (int k = 1; k + 1 < n; ++k) {
    tri(0, k + 1, k);
    tri(n, n + k, n + k + 1);
  }
  return s;
}

/// A prism over an n-gon inscribed in the ellipse x^2 + (y / ry)^2 = 1, of height h, its
/// vertices at the irregular angles 2 pi (k + 0.45 sin(2.3 k + seed)) / n (needle triangles in
/// the caps' fans, meeting at a small angle: the conforming Delaunay recovery puts many points on
/// those edges).
inline TriangleSoup fan_prism(int n, double h, int seed, double ry) {
  std::vector<double> angle;
  for (int k = 0; k < n; ++k)
    angle.push_back(2 * 3.141592653589793 * (k + 0.45 * std::sin(2.3 * k + seed)) / n);
  std::sort(angle.begin(), angle.end());
  return prism_over_angles(angle, h, ry);
}

/// The same prism over n points at uniformly random angles on the unit circle (std::mt19937
/// with this seed, the same on every platform): some neighbours nearly coincide, so the caps'
/// fans have needles.
inline TriangleSoup random_fan_prism(int n, double h, unsigned seed) {
  std::mt19937 g(seed);
  std::vector<double> angle;
  for (int k = 0; k < n; ++k) angle.push_back(2 * 3.141592653589793 * (g() / 4294967296.0));
  std::sort(angle.begin(), angle.end());
  return prism_over_angles(angle, h, 1.0);
}

/// The box [0,1] x [0,1] x [0,h] whose bottom edge y = 0 is cut into n (even) segments, each the
/// long edge of a cap triangle (its third vertex d above the segment's midpoint, in the bottom):
/// needles of height d that no tet can make good, the best apex far above them. Outward, closed.
inline TriangleSoup capped_box(double h, double d, int n) {
  TriangleSoup s;
  auto point = [&](double x, double y, double z) {
    s.points.push_back({x, y, z});
    return static_cast<int>(s.points.size()) - 1;
  };
  auto tri = [&](int a, int b, int c) { s.triangles.push_back({{VertexId(a), VertexId(b), VertexId(c)}, 1}); };
  std::vector<int> a, m, ta;
  for (int i = 0; i <= n; ++i) a.push_back(point(double(i) / n, 0, 0));
  for (int i = 0; i < n; ++i) m.push_back(point((i + 0.5) / n, d, 0));
  const int c = point(1, 1, 0), e = point(0, 1, 0);
  for (int i = 0; i <= n; ++i) ta.push_back(point(double(i) / n, 0, h));
  const int tc = point(1, 1, h), te = point(0, 1, h);
  // The bottom (outward -z): the caps, then the chain a0 m0 a1 ... an fanned to e and to c.
  std::vector<int> chain{a[0]};
  for (int i = 0; i < n; ++i) {
    tri(a[i], m[i], a[i + 1]);
    chain.push_back(m[i]);
    chain.push_back(a[i + 1]);
  }
  for (int k = 0; k + 1 < static_cast<int>(chain.size()); ++k) tri(chain[k + 1], chain[k], k < n ? e : c);
  tri(e, c, chain[n]);
  for (int i = 0; i < n; ++i) tri(ta[i], ta[i + 1], i < n / 2 ? te : tc);
  tri(ta[n / 2], tc, te);
  for (int i = 0; i < n; ++i) {
    tri(a[i], a[i + 1], ta[i + 1]);
    tri(a[i], ta[i + 1], ta[i]);
  }
  tri(a[n], c, tc), tri(a[n], tc, ta[n]);
  tri(c, e, te), tri(c, te, tc);
  tri(e, a[0], ta[0]), tri(e, ta[0], te);
  return s;
}

}  // namespace tetfront::test
