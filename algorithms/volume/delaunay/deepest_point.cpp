#include "deepest_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace tetfront::delaunay_detail {

double deepest_point(const std::vector<std::pair<Point3, Point3>>& planes, const Point3& origin,
                     double R, Point3& out) {
  const std::size_t m = planes.size() + 6, nv = 7, cols = nv + m + 1;
  std::vector<double> s(planes.size());
  double t0 = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const auto& [n, p] = planes[i];
    s[i] = n.x * (origin.x - p.x) + n.y * (origin.y - p.y) + n.z * (origin.z - p.z);
    t0 = std::min(t0, s[i]);
  }
  // Variables z = (u, w, t') >= 0 with x = origin + u - w, t = t' + t0; slack per row.
  std::vector<double> T((m + 1) * cols, 0.0);
  auto at = [&](std::size_t r, std::size_t c) -> double& { return T[r * cols + c]; };
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const Point3& n = planes[i].first;
    const double row[3] = {n.x, n.y, n.z};
    for (int k = 0; k < 3; ++k) at(i, k) = -row[k], at(i, 3 + k) = row[k];
    at(i, 6) = 1;
    at(i, cols - 1) = s[i] - t0;
  }
  for (int k = 0; k < 3; ++k) {
    const std::size_t r1 = planes.size() + 2 * k, r2 = r1 + 1;
    at(r1, k) = 1, at(r1, 3 + k) = -1, at(r1, cols - 1) = R;
    at(r2, k) = -1, at(r2, 3 + k) = 1, at(r2, cols - 1) = R;
  }
  for (std::size_t r = 0; r < m; ++r) at(r, nv + r) = 1;
  at(m, 6) = -1;  // maximise t'
  std::vector<std::size_t> basis(m);
  for (std::size_t r = 0; r < m; ++r) basis[r] = nv + r;
  const double eps = 1e-12;
  std::vector<std::size_t> nonzero;  // the pivot row's nonzero columns
  nonzero.reserve(cols);
  for (int it = 0; it < 500; ++it) {
    std::size_t enter = cols;
    for (std::size_t c = 0; c + 1 < cols; ++c)
      if (at(m, c) < -eps) {
        enter = c;
        break;
      }
    if (enter == cols) break;
    std::size_t leave = m;
    double best = INFINITY;
    for (std::size_t r = 0; r < m; ++r)
      if (at(r, enter) > eps) {
        const double ratio = at(r, cols - 1) / at(r, enter);
        if (ratio < best - 1e-15 || (ratio <= best + 1e-15 && leave < m && basis[r] < basis[leave]))
          best = ratio, leave = r;
      }
    if (leave == m) break;  // unbounded: cannot happen inside the box
    // The pivot row is mostly zeros (the slack columns): only its nonzero columns change the
    // other rows, and leaving the zeros out gives the same values to the last bit (x - f * 0
    // is x, 0 / pv is 0 up to the zero's sign, and the entries are finite).
    const double pv = at(leave, enter);
    nonzero.clear();
    for (std::size_t c = 0; c < cols; ++c)
      if (at(leave, c) != 0) {
        at(leave, c) /= pv;
        nonzero.push_back(c);
      }
    for (std::size_t r = 0; r <= m; ++r) {
      if (r == leave) continue;
      const double f = at(r, enter);
      if (f == 0) continue;
      for (std::size_t c : nonzero) at(r, c) -= f * at(leave, c);
    }
    basis[leave] = enter;
  }
  double z[7] = {0, 0, 0, 0, 0, 0, 0};
  for (std::size_t r = 0; r < m; ++r)
    if (basis[r] < nv) z[basis[r]] = at(r, cols - 1);
  out = {origin.x + z[0] - z[3], origin.y + z[1] - z[4], origin.z + z[2] - z[5]};
  return z[6] + t0;
}

}  // namespace tetfront::delaunay_detail
