// A size field from a background tet mesh: h at a vertex is the mean length of its edges, and h
// at a point is interpolated linearly (barycentric) in the background tet that contains it, or
// taken from the nearest background vertex outside the background mesh. "Mesh like this one".
#pragma once

#include <cstdint>
#include <vector>

#include "tetfront/mesh/tet_mesh.hpp"

namespace tetfront {

class BackgroundSize {
 public:
  /// Throws std::invalid_argument for a mesh without tets or with a degenerate tet.
  explicit BackgroundSize(const TetMesh& background);

  double at(const Point3& x) const;
  double vertex_size(std::size_t v) const { return size_[v]; }

 private:
  std::size_t cell_of(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + static_cast<std::size_t>(j)) * n_[0] +
           static_cast<std::size_t>(i);
  }
  void cell_index(const Point3& x, int c[3]) const;

  std::vector<Point3> points_;
  std::vector<std::array<std::uint32_t, 4>> tets_;
  std::vector<double> size_;
  Point3 lo_{};
  double cell_ = 1;
  int n_[3] = {1, 1, 1};
  /// Per grid cell, the tets whose bounding boxes meet it and the vertices in it.
  std::vector<std::vector<std::uint32_t>> cell_tets_, cell_vertices_;
};

}  // namespace tetfront
