#include "tetfront/volume/background_size.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tetfront {

namespace {
double det3(double a, double b, double c, double d, double e, double f, double g, double h,
            double i) {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}
}  // namespace

BackgroundSize::BackgroundSize(const TetMesh& m) : points_(m.points) {
  if (m.tets.empty()) throw std::invalid_argument("background mesh: no tets");
  size_.assign(points_.size(), 0);
  std::vector<int> count(points_.size(), 0);
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& T = m.tets[t];
    tets_.push_back({T[0].value, T[1].value, T[2].value, T[3].value});
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const Point3 &a = points_[T[i].index()], &b = points_[T[j].index()];
        const double l = std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                                   (a.z - b.z) * (a.z - b.z));
        if (!(l > 0))
          throw std::invalid_argument("background mesh: tet " + std::to_string(t + 1) +
                                      " has a zero-length edge");
        size_[T[i].index()] += l, size_[T[j].index()] += l;
        ++count[T[i].index()], ++count[T[j].index()];
      }
  }
  Point3 hi{-INFINITY, -INFINITY, -INFINITY};
  lo_ = {INFINITY, INFINITY, INFINITY};
  for (std::size_t v = 0; v < points_.size(); ++v) {
    if (count[v] > 0) size_[v] /= count[v];
    const Point3& p = points_[v];
    lo_ = {std::min(lo_.x, p.x), std::min(lo_.y, p.y), std::min(lo_.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  // About one tet per cell.
  const double ext[3] = {hi.x - lo_.x, hi.y - lo_.y, hi.z - lo_.z};
  const double vol = std::max(ext[0], 1e-300) * std::max(ext[1], 1e-300) * std::max(ext[2], 1e-300);
  cell_ = std::cbrt(vol / double(tets_.size()));
  if (!(cell_ > 0)) cell_ = std::max({ext[0], ext[1], ext[2]});
  for (int d = 0; d < 3; ++d) n_[d] = std::clamp(static_cast<int>(ext[d] / cell_) + 1, 1, 512);
  cell_tets_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], {});
  cell_vertices_.assign(cell_tets_.size(), {});
  for (std::uint32_t t = 0; t < tets_.size(); ++t) {
    int a[3] = {n_[0], n_[1], n_[2]}, b[3] = {-1, -1, -1};
    for (std::uint32_t v : tets_[t]) {
      int c[3];
      cell_index(points_[v], c);
      for (int d = 0; d < 3; ++d) a[d] = std::min(a[d], c[d]), b[d] = std::max(b[d], c[d]);
    }
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i) cell_tets_[cell_of(i, j, k)].push_back(t);
  }
  for (std::uint32_t v = 0; v < points_.size(); ++v)
    if (count[v] > 0) {
      int c[3];
      cell_index(points_[v], c);
      cell_vertices_[cell_of(c[0], c[1], c[2])].push_back(v);
    }
}

void BackgroundSize::cell_index(const Point3& x, int c[3]) const {
  const double r[3] = {(x.x - lo_.x) / cell_, (x.y - lo_.y) / cell_, (x.z - lo_.z) / cell_};
  for (int d = 0; d < 3; ++d) c[d] = std::clamp(static_cast<int>(std::floor(r[d])), 0, n_[d] - 1);
}

double BackgroundSize::at(const Point3& x) const {
  int c[3];
  cell_index(x, c);
  for (std::uint32_t t : cell_tets_[cell_of(c[0], c[1], c[2])]) {
    const Point3 &a = points_[tets_[t][0]], &b = points_[tets_[t][1]], &p = points_[tets_[t][2]],
                 &d = points_[tets_[t][3]];
    const double m[3][3] = {{b.x - a.x, p.x - a.x, d.x - a.x},
                            {b.y - a.y, p.y - a.y, d.y - a.y},
                            {b.z - a.z, p.z - a.z, d.z - a.z}};
    const double r[3] = {x.x - a.x, x.y - a.y, x.z - a.z};
    const double D = det3(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
    if (D == 0) continue;
    // Cramer's rule for the barycentric coordinates of x.
    const double l1 = det3(r[0], m[0][1], m[0][2], r[1], m[1][1], m[1][2], r[2], m[2][1], m[2][2]) / D;
    const double l2 = det3(m[0][0], r[0], m[0][2], m[1][0], r[1], m[1][2], m[2][0], r[2], m[2][2]) / D;
    const double l3 = det3(m[0][0], m[0][1], r[0], m[1][0], m[1][1], r[1], m[2][0], m[2][1], r[2]) / D;
    const double l0 = 1 - l1 - l2 - l3;
    const double eps = -1e-12;
    if (l0 >= eps && l1 >= eps && l2 >= eps && l3 >= eps)
      return l0 * size_[tets_[t][0]] + l1 * size_[tets_[t][1]] + l2 * size_[tets_[t][2]] +
             l3 * size_[tets_[t][3]];
  }
  // Outside: the nearest background vertex, searched in growing shells of cells.
  double best = INFINITY, h = size_.empty() ? 0 : size_[0];
  const int rmax = std::max({n_[0], n_[1], n_[2]});
  for (int r = 0; r <= rmax; ++r) {
    for (int k = c[2] - r; k <= c[2] + r; ++k)
      for (int j = c[1] - r; j <= c[1] + r; ++j)
        for (int i = c[0] - r; i <= c[0] + r; ++i) {
          if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
          if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != r) continue;
          for (std::uint32_t v : cell_vertices_[cell_of(i, j, k)]) {
            const Point3& p = points_[v];
            const double d2 = (p.x - x.x) * (p.x - x.x) + (p.y - x.y) * (p.y - x.y) + (p.z - x.z) * (p.z - x.z);
            if (d2 < best) best = d2, h = size_[v];
          }
        }
    // Every vertex in a later shell is at least r cells away.
    if (best < INFINITY && std::sqrt(best) <= r * cell_) break;
  }
  return h;
}

}  // namespace tetfront
