// CGAL's Delaunay_triangulation_3 (exact predicates, inexact constructions), the reference for
// Delaunay3: same interface, vertices numbered as the input, equal points merged into the first.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

#include "tetfront/volume/delaunay.hpp"

namespace tetfront {

std::vector<std::array<VertexId, 4>> delaunay_cgal(std::span<const Point3> points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb>;
  using Dt = CGAL::Delaunay_triangulation_3<K, Tds>;

  // Merge equal points into the first of them, so that the numbering does not depend on which
  // duplicate CGAL keeps.
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return lex_less(points[a], points[b]); });
  std::vector<std::pair<K::Point_3, std::uint32_t>> unique;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && points[order[i]] == points[order[i - 1]]) continue;
    const Point3& p = points[order[i]];
    unique.emplace_back(K::Point_3(p.x, p.y, p.z), order[i]);
  }
  Dt dt(unique.begin(), unique.end());
  std::vector<std::array<VertexId, 4>> out;
  out.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
    out.push_back({VertexId(c->vertex(0)->info()), VertexId(c->vertex(1)->info()),
                   VertexId(c->vertex(2)->info()), VertexId(c->vertex(3)->info())});
  return out;
}

}  // namespace tetfront
