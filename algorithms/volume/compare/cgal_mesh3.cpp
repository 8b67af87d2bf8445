// CGAL Mesh_3 on a polyhedral domain, as a comparison mesher.
//
// Pipeline: check the soup is a closed, consistently oriented, outward triangle surface; convert
// it to a CGAL::Surface_mesh; build Polyhedral_mesh_domain_with_features_3 (sharp edges detected
// at 60 degrees and protected) or Polyhedral_mesh_domain_3; run make_mesh_3; convert the cells
// and facets in the complex to a TetMesh.
//
// Sizes left at 0 are derived from the input's mean edge length h (over the triangles' edges;
// on a closed surface each edge is counted twice, so this is the mean over the edges):
//   facet_size = cell_size = h, facet_distance = h / 10. With features, edge_size (the size of
//   the protecting balls along sharp edges; CGAL has no default for it, and the options have no
//   field for it) is the facet size, given or derived.
// So the output is about as fine as the input surface. On make_icosphere(2) this loses about 4%
// of the volume (the new facets cut across the input's edges); give smaller sizes to do better.
//
// Optimisation: CGAL's defaults, perturbation and exudation on, ODT and Lloyd off. CGAL's
// make_mesh_3 limits perturbation and exudation by default to the *measured* refinement time,
// which makes the result depend on machine load; we pass time_limit = 0 (no limit) to both, so
// they run to completion and the result does not depend on timing. The rest is deterministic
// too: the domain's initial points come from CGAL::Random(0) and the triangulation is
// sequential (no TBB). The tests check that two runs give the same mesh bit for bit.

// GCC 12 reports a false -Wmaybe-uninitialized in Boost.Graph's add_edge, inlined from CGAL's
// split_graph_into_polylines (feature detection). The warning is located in the standard
// library's headers, so the pragma has to come before the first include.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "tetfront/volume/cgal_mesh3.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_3/Has_features.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/make_mesh_3.h>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "common.hpp"

namespace tetfront {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

[[noreturn]] void reject(const std::string& why) {
  throw std::invalid_argument("mesh_cgal_mesh3: " + why);
}

SurfaceMesh to_surface_mesh(const TriangleSoup& s) {
  std::vector<K::Point_3> points;
  points.reserve(s.points.size());
  for (const Point3& p : s.points) points.emplace_back(p.x, p.y, p.z);
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(s.triangles.size());
  for (const Triangle& t : s.triangles)
    polygons.push_back({t.v[0].index(), t.v[1].index(), t.v[2].index()});
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    reject("the surface is not a manifold polygon mesh (non-manifold vertex)");
  SurfaceMesh m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  if (!CGAL::is_closed(m) || !CGAL::is_triangle_mesh(m))
    reject("the converted surface is not a closed triangle mesh");
  return m;
}

struct Sizes {
  double facet_size, facet_distance, cell_size, edge_size;
};

Sizes derive_sizes(const TriangleSoup& s, const CgalMesh3Options& o) {
  const double h = compare::mean_edge_length(s);
  if (!(h > 0) || !std::isfinite(h)) reject("the surface has no positive mean edge length");
  Sizes z{o.facet_size > 0 ? o.facet_size : h, o.facet_distance > 0 ? o.facet_distance : h / 10,
          o.cell_size > 0 ? o.cell_size : h, 0};
  z.edge_size = z.facet_size;
  return z;
}

template <class Domain>
using Triangulation =
    typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;

/// The label of a boundary facet: with features, the patch the 60-degree detection put it in
/// (an int, 1, 2, ...); without, Mesh_3's patch index is the pair of subdomains on either side
/// (always (0, 1) here), and the label is 1.
int patch_label(int patch) { return patch; }
int patch_label(const std::pair<int, int>&) { return 1; }

/// Runs Mesh_3 on `domain` and converts the complex.
template <class C3t3, class Domain>
VolumeResult run(const Domain& domain, const Sizes& z, const CgalMesh3Options& o) {
  using Tr = typename C3t3::Triangulation;
  constexpr bool kFeatures = CGAL::Mesh_3::internal::Has_features<Domain>::value;
  using Criteria = CGAL::Mesh_criteria_3<Tr>;
  namespace params = CGAL::parameters;

  const Criteria criteria(params::edge_size = z.edge_size, params::facet_angle = o.facet_angle,
                          params::facet_size = z.facet_size,
                          params::facet_distance = z.facet_distance,
                          params::cell_radius_edge_ratio = o.cell_radius_edge_ratio,
                          params::cell_size = z.cell_size);

  const auto start = std::chrono::steady_clock::now();
  // CGAL's default optimisation (perturb + exude, no ODT/Lloyd), without the time limits.
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::perturb(params::time_limit = 0),
                                      params::exude(params::time_limit = 0), params::no_odt(),
                                      params::no_lloyd());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const Tr& tr = c3t3.triangulation();
  const auto bare = tr.geom_traits().construct_point_3_object();
  using Vertex = typename Tr::Vertex;
  using Cell = typename Tr::Cell;

  VolumeResult r;
  r.surface_kept = false;
  TetMesh& m = r.mesh;

  // Vertices used by cells in the complex, numbered in the triangulation's vertex order.
  std::unordered_map<const Vertex*, std::uint32_t> vid;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    for (int k = 0; k < 4; ++k) vid.emplace(&*c->vertex(k), 0);
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v) {
    const auto it = vid.find(&*v);
    if (it == vid.end()) continue;
    it->second = std::uint32_t(m.points.size());
    const auto p = bare(v->point());
    m.points.push_back({p.x(), p.y(), p.z()});
  }
  if (m.points.size() != vid.size())
    throw std::logic_error("mesh_cgal_mesh3: a cell in the complex has an infinite vertex");

  // Cells: CGAL's cells are positively oriented in the same convention as tetfront::orient3d;
  // checked exactly, and fixed by a swap if ever not. local[t][k]: our slot of CGAL's vertex k.
  std::unordered_map<const Cell*, std::uint32_t> tid;
  std::vector<std::array<int, 4>> local;
  std::size_t swapped = 0;
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<VertexId, 4> t;
    for (int k = 0; k < 4; ++k) t[k] = VertexId(vid.at(&*c->vertex(k)));
    std::array<int, 4> l{0, 1, 2, 3};
    const Sign s = orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]));
    if (s == Sign::Zero) throw std::logic_error("mesh_cgal_mesh3: CGAL produced a flat cell");
    if (s == Sign::Negative) {
      std::swap(t[2], t[3]);
      std::swap(l[2], l[3]);
      ++swapped;
    }
    tid.emplace(&*c, std::uint32_t(m.tets.size()));
    m.tets.push_back(t);
    m.region.push_back(int(c3t3.subdomain_index(c)));
    local.push_back(l);
  }

  // Boundary: facets in the complex, seen from their cell in the complex. A facet with cells in
  // the complex on both sides (an interface between subdomains) is not a boundary face; one with
  // none would be a CGAL inconsistency. Both are counted in the stats.
  std::size_t interfaces = 0, orphans = 0;
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    auto c = f->first;
    int i = f->second;
    const auto mirror = tr.mirror_facet(*f);
    const bool in = c3t3.is_in_complex(c), out_in = c3t3.is_in_complex(mirror.first);
    if (in && out_in) {
      ++interfaces;
      continue;
    }
    if (!in && !out_in) {
      ++orphans;
      continue;
    }
    if (!in) {
      c = mirror.first;
      i = mirror.second;
    }
    const std::uint32_t t = tid.at(&*c);
    const auto face = m.face({TetId(t), local[t][i]});
    m.boundary.push_back({face, patch_label(c3t3.surface_patch_index(*f))});
  }

  r.stats["cgal_time_s"] = seconds;
  r.stats["tets"] = double(m.tets.size());
  r.stats["vertices"] = double(m.points.size());
  r.stats["boundary_faces"] = double(m.boundary.size());
  r.stats["facet_size"] = z.facet_size;
  r.stats["facet_distance"] = z.facet_distance;
  r.stats["cell_size"] = z.cell_size;
  if (kFeatures) r.stats["edge_size"] = z.edge_size;
  if (swapped) r.stats["swapped_cells"] = double(swapped);
  if (interfaces) r.stats["interface_facets"] = double(interfaces);
  if (orphans) r.stats["orphan_facets"] = double(orphans);
  return r;
}

}  // namespace

VolumeResult mesh_cgal_mesh3(const TriangleSoup& surface, const CgalMesh3Options& options) {
  compare::check_closed_outward(surface, "mesh_cgal_mesh3");
  const Sizes sizes = derive_sizes(surface, options);
  SurfaceMesh sm = to_surface_mesh(surface);

  if (options.features) {
    using Domain = CGAL::Polyhedral_mesh_domain_with_features_3<K, SurfaceMesh>;
    Domain domain(sm);
    domain.detect_features(60);
    using Tr = Triangulation<Domain>;
    using C3t3 =
        CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
    return run<C3t3>(domain, sizes, options);
  }
  using Domain = CGAL::Polyhedral_mesh_domain_3<SurfaceMesh, K>;
  const Domain domain(sm);
  using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Triangulation<Domain>>;
  return run<C3t3>(domain, sizes, options);
}

}  // namespace tetfront
