// Tet meshes with known answers for tests: the Kuhn triangulation of the unit cube grid.
#pragma once

#include <array>

#include "tetfront/mesh/tet_mesh.hpp"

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

}  // namespace tetfront::test
