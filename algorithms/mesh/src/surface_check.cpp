// check_surface: the combinatorial checks (indices, duplicates, edges, fans, components) and the
// orchestration; the geometric ones are in surface_check_geometry.hpp.
//
// Conventions of the report, beyond the header:
//   - problems are listed by kind, in the order of SurfaceProblem::Kind, and within a kind in
//     a fixed order of element indices (self-intersections: the lexicographically smallest
//     pairs), so a report, capped or not, is a function of the input alone;
//   - InvalidIndex lists in `vertices` the offending index (out of range, or repeated): it may
//     not be a valid index into the points. Such triangles take part in no other check;
//   - triangles on a non-finite vertex take part in the combinatorial checks only;
//   - DuplicateVertex compares coordinates by value, so 0.0 and -0.0 coincide: the predicates
//     see one point either way;
//   - the volume check runs only when the surface is closed, edge-manifold and consistently
//     oriented with finite vertices. Then InwardOrientation means the *total* enclosed volume
//     is not positive. Components are not checked one by one: the inner surface of a cavity
//     (a box inside a box) correctly faces into the cavity, its own volume is negative, and the
//     total stays positive. A total of exactly zero is reported too (a degenerate surface).
//     The triangles listed are the first triangle of each component whose own (floating-point)
//     volume is not positive: the components to look at, or to flip.
#include "tetfront/mesh/surface_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "surface_check_geometry.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {

const char* name(SurfaceProblem::Kind k) {
  using K = SurfaceProblem::Kind;
  switch (k) {
    case K::InvalidIndex: return "InvalidIndex";
    case K::NonFinite: return "NonFinite";
    case K::DuplicateVertex: return "DuplicateVertex";
    case K::DuplicateTriangle: return "DuplicateTriangle";
    case K::ZeroArea: return "ZeroArea";
    case K::BoundaryEdge: return "BoundaryEdge";
    case K::NonManifoldEdge: return "NonManifoldEdge";
    case K::InconsistentOrientation: return "InconsistentOrientation";
    case K::NonManifoldVertex: return "NonManifoldVertex";
    case K::SelfIntersection: return "SelfIntersection";
    case K::InwardOrientation: return "InwardOrientation";
  }
  return "Unknown";
}

namespace {

using Kind = SurfaceProblem::Kind;
using surface_check_detail::enclosed_volume;
using surface_check_detail::find_self_intersections;
using surface_check_detail::intersection_witness;
using surface_check_detail::volume_term;

constexpr std::size_t kKinds = static_cast<std::size_t>(Kind::InwardOrientation) + 1;

/// Collects problems per kind, keeping the first `cap` of each and counting all. Callers ask
/// `keep` before building a problem, so a surface with millions of defects formats only a few.
class Problems {
 public:
  explicit Problems(std::size_t cap) : cap_(cap) {}

  /// Counts one problem of kind k; true if it is to be stored (then call add).
  bool keep(Kind k) { return counts_[index(k)]++ < cap_; }
  /// Counts n problems of kind k of which none is stored (they were selected elsewhere).
  void count(Kind k, std::size_t n) { counts_[index(k)] += n; }
  std::size_t total(Kind k) const { return counts_[index(k)]; }

  void add(Kind k, std::vector<std::size_t> triangles, std::vector<std::size_t> vertices,
           Point3 where, std::string message) {
    kept_[index(k)].push_back(
        {k, std::move(triangles), std::move(vertices), where, std::move(message)});
  }

  void move_into(SurfaceReport& r) {
    for (std::size_t k = 0; k < kKinds; ++k) {
      r.problems_total += counts_[k];
      for (auto& p : kept_[k]) r.problems.push_back(std::move(p));
    }
  }

 private:
  static std::size_t index(Kind k) { return static_cast<std::size_t>(k); }
  std::size_t cap_;
  std::array<std::size_t, kKinds> counts_{};
  std::array<std::vector<SurfaceProblem>, kKinds> kept_;
};

std::string format(const Point3& p) {
  std::ostringstream os;
  os << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return os.str();
}

Point3 midpoint(const Point3& a, const Point3& b) {
  return {a.x / 2 + b.x / 2, a.y / 2 + b.y / 2, a.z / 2 + b.z / 2};
}

Point3 centroid(const Point3& a, const Point3& b, const Point3& c) {
  return {a.x / 3 + b.x / 3 + c.x / 3, a.y / 3 + b.y / 3 + c.y / 3, a.z / 3 + b.z / 3 + c.z / 3};
}

std::string join(const std::vector<std::size_t>& ids) {
  std::ostringstream os;
  for (std::size_t i = 0; i < ids.size(); ++i) os << (i ? ", " : "") << ids[i];
  return os.str();
}

/// Union-find with path halving; roots are linked toward the smaller index, so a class's root
/// is its smallest element.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent_[b] = a;
    if (b < a) parent_[a] = b;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

/// A counting sort of items into buckets 0..n-1, stable: `bucket_of(i)` for items i of [0, m)
/// (those with a bucket; others return n), `make(i)` builds the entry. Returns the bucket
/// offsets (n + 1 of them). Linear, where a comparison sort of the 3F half-edges of a surface
/// with a million triangles costs more than all the other combinatorial checks together.
template <class Entry, class BucketOf, class Make>
std::vector<std::size_t> bucket_sort(std::size_t n, std::size_t m, BucketOf bucket_of, Make make,
                                     std::vector<Entry>& out) {
  std::vector<std::size_t> offset(n + 2, 0);
  for (std::size_t i = 0; i < m; ++i)
    if (const std::size_t b = bucket_of(i); b < n) ++offset[b + 2];
  for (std::size_t b = 2; b < n + 2; ++b) offset[b] += offset[b - 1];
  out.resize(offset[n + 1]);
  for (std::size_t i = 0; i < m; ++i)
    if (const std::size_t b = bucket_of(i); b < n) out[offset[b + 1]++] = make(i);
  offset.pop_back();
  return offset;
}

bool finite(const Point3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// The state shared by the passes of one check.
struct Context {
  const TriangleSoup& s;
  Problems problems;
  std::vector<char> finite_vertex;    // per vertex
  std::vector<char> valid;            // per triangle: indices in range and distinct
  std::vector<char> finite_triangle;  // per triangle: valid and its vertices finite
  std::vector<char> zero_area;        // per triangle: valid, finite and collinear

  const Point3& point(const Triangle& t, int k) const { return s.point(t.v[k]); }
  Point3 centroid_of(std::size_t t) const {
    const Triangle& f = s.triangles[t];
    return centroid(point(f, 0), point(f, 1), point(f, 2));
  }
};

void check_vertices(Context& c) {
  const auto& pts = c.s.points;
  c.finite_vertex.assign(pts.size(), 1);
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (finite(pts[v])) continue;
    c.finite_vertex[v] = 0;
    if (c.problems.keep(Kind::NonFinite))
      c.problems.add(
          Kind::NonFinite, {}, {v}, pts[v],
          "vertex " + std::to_string(v) + " has a non-finite coordinate " + format(pts[v]));
  }

  // Exact duplicates: sort the finite vertices lexicographically and scan runs of equal points.
  std::vector<std::uint32_t> order;
  order.reserve(pts.size());
  for (std::size_t v = 0; v < pts.size(); ++v)
    if (c.finite_vertex[v]) order.push_back(static_cast<std::uint32_t>(v));
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (pts[a] == pts[b]) return a < b;
    return lex_less(pts[a], pts[b]);
  });
  std::vector<std::pair<std::uint32_t, std::uint32_t>> dups;  // (first of run, later one)
  for (std::size_t i = 0, j; i < order.size(); i = j) {
    for (j = i + 1; j < order.size() && pts[order[j]] == pts[order[i]]; ++j)
      dups.emplace_back(order[i], order[j]);
  }
  std::sort(dups.begin(), dups.end(),
            [](const auto& a, const auto& b) { return a.second < b.second; });
  for (const auto& [a, b] : dups)
    if (c.problems.keep(Kind::DuplicateVertex))
      c.problems.add(Kind::DuplicateVertex, {}, {a, b}, pts[a],
                     "vertices " + std::to_string(a) + " and " + std::to_string(b) +
                         " coincide at " + format(pts[a]));
}

void check_triangles(Context& c) {
  const std::size_t nv = c.s.points.size(), nt = c.s.triangles.size();
  c.valid.assign(nt, 0);
  c.finite_triangle.assign(nt, 0);
  c.zero_area.assign(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& v = c.s.triangles[t].v;
    std::vector<std::size_t> bad;
    std::string why;
    for (int k = 0; k < 3; ++k)
      if (v[k].index() >= nv) {
        bad.push_back(v[k].index());
        why = "refers to vertex " + std::to_string(v[k].value) + " but there are only " +
              std::to_string(nv) + " vertices";
      }
    if (bad.empty())
      for (int k = 0; k < 3 && bad.empty(); ++k)
        if (v[k] == v[(k + 1) % 3]) {
          bad.push_back(v[k].index());
          why = "repeats vertex " + std::to_string(v[k].value);
        }
    if (!bad.empty()) {
      if (c.problems.keep(Kind::InvalidIndex)) {
        Point3 where{0, 0, 0};
        for (int k = 0; k < 3; ++k)
          if (v[k].index() < nv) where = c.s.point(v[k]);
        c.problems.add(Kind::InvalidIndex, {t}, std::move(bad), where,
                       "triangle " + std::to_string(t) + " " + why);
      }
      continue;
    }
    c.valid[t] = 1;
    if (!c.finite_vertex[v[0].index()] || !c.finite_vertex[v[1].index()] ||
        !c.finite_vertex[v[2].index()])
      continue;
    c.finite_triangle[t] = 1;

    // Collinear iff all three coordinate-plane projections are (exactly) degenerate.
    const Point3 &a = c.s.point(v[0]), &b = c.s.point(v[1]), &d = c.s.point(v[2]);
    if (orient2d({a.x, a.y}, {b.x, b.y}, {d.x, d.y}) == Sign::Zero &&
        orient2d({a.y, a.z}, {b.y, b.z}, {d.y, d.z}) == Sign::Zero &&
        orient2d({a.z, a.x}, {b.z, b.x}, {d.z, d.x}) == Sign::Zero) {
      c.zero_area[t] = 1;
      if (c.problems.keep(Kind::ZeroArea)) {
        const Point3 where = centroid(a, b, d);
        c.problems.add(Kind::ZeroArea, {t}, {v[0].index(), v[1].index(), v[2].index()}, where,
                       "triangle " + std::to_string(t) + " (vertices " +
                           std::to_string(v[0].value) + ", " + std::to_string(v[1].value) + ", " +
                           std::to_string(v[2].value) + ") has zero area near " + format(where));
      }
    }
  }

  // Duplicate triangles: same vertex set, in any order or orientation. Bucketed by the
  // smallest vertex, then sorted within the (small) buckets.
  struct Key {
    std::array<std::uint32_t, 3> v;  // sorted
    std::uint32_t t;
  };
  const auto sorted_key = [&](std::size_t t) {
    const auto& v = c.s.triangles[t].v;
    std::array<std::uint32_t, 3> k{v[0].value, v[1].value, v[2].value};
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<Key> keys;
  const auto offset = bucket_sort(
      nv, nt, [&](std::size_t t) { return c.valid[t] ? std::size_t{sorted_key(t)[0]} : nv; },
      [&](std::size_t t) {
        return Key{sorted_key(t), static_cast<std::uint32_t>(t)};
      },
      keys);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> dups;  // (first of a run, later one)
  for (std::size_t b = 0; b < nv; ++b) {
    if (offset[b + 1] - offset[b] < 2) continue;
    const auto first = keys.begin() + offset[b], last = keys.begin() + offset[b + 1];
    std::sort(first, last,
              [](const Key& x, const Key& y) { return x.v != y.v ? x.v < y.v : x.t < y.t; });
    for (auto i = first, j = first; i != last; i = j)
      for (j = i + 1; j != last && j->v == i->v; ++j) dups.emplace_back(i->t, j->t);
  }
  std::sort(dups.begin(), dups.end(),
            [](const auto& a, const auto& b) { return a.second < b.second; });
  for (const auto& [a, b] : dups)
    if (c.problems.keep(Kind::DuplicateTriangle)) {
      const auto& v = c.s.triangles[a].v;
      const Point3 where = c.finite_triangle[a] ? c.centroid_of(a) : Point3{0, 0, 0};
      c.problems.add(Kind::DuplicateTriangle, {a, b}, {v[0].index(), v[1].index(), v[2].index()},
                     where,
                     "triangles " + std::to_string(a) + " and " + std::to_string(b) +
                         " have the same vertices (" + std::to_string(v[0].value) + ", " +
                         std::to_string(v[1].value) + ", " + std::to_string(v[2].value) + ")");
    }
}

/// What the edge pass finds out about the surface as a whole.
struct Topology {
  std::size_t n_edges = 0, n_components = 0;
  std::vector<std::uint32_t> component;  // per valid triangle: its component's smallest triangle
};

/// Edges, fans and components, from the directed edges (3 per valid triangle) grouped by edge.
/// Corner 3t + k is vertex k of triangle t; the directed edge of corner 3t + k runs from vertex
/// k to vertex k + 1. Two corners at one vertex are in the same fan when their triangles share
/// an edge at that vertex, so a union-find over corners counts the fans of every vertex at once.
Topology check_edges_and_vertices(Context& c) {
  const auto& tris = c.s.triangles;
  const std::size_t nt = tris.size();
  if (nt > std::numeric_limits<std::uint32_t>::max() / 3)
    throw std::length_error("check_surface: too many triangles for 32-bit corner ids");

  // The directed edges bucketed by their smaller vertex `lo`; within a bucket sorted by the
  // larger one, so each run of equal (lo, hi) is one undirected edge.
  struct HalfEdge {
    std::uint32_t hi;      // the larger vertex
    std::uint32_t corner;  // the corner the edge starts at
    bool forward;          // it runs lo -> hi
  };
  const std::size_t nv = c.s.points.size();
  const auto next = [](std::uint32_t corner) { return corner - corner % 3 + (corner + 1) % 3; };
  const auto from = [&](std::uint32_t corner) { return tris[corner / 3].v[corner % 3].value; };
  std::vector<HalfEdge> edges;
  const auto offset = bucket_sort(
      nv, 3 * nt,
      [&](std::size_t corner) {
        const auto k = static_cast<std::uint32_t>(corner);
        return c.valid[corner / 3] ? std::size_t{std::min(from(k), from(next(k)))} : nv;
      },
      [&](std::size_t corner) {
        const auto k = static_cast<std::uint32_t>(corner);
        const std::uint32_t a = from(k), b = from(next(k));
        return HalfEdge{std::max(a, b), k, a < b};
      },
      edges);

  const auto edge_point = [&](std::uint32_t a, std::uint32_t b) {
    return c.finite_vertex[a] && c.finite_vertex[b] ? midpoint(c.s.points[a], c.s.points[b])
                                                    : Point3{0, 0, 0};
  };

  Topology topo;
  DisjointSets triangles(nt), corners(3 * nt);
  for (std::uint32_t lo = 0; lo < nv; ++lo) {
    const auto first = edges.begin() + offset[lo], last = edges.begin() + offset[lo + 1];
    // Stable in the corners (the buckets were filled in corner order): runs list triangles in
    // increasing order.
    std::stable_sort(first, last, [](const HalfEdge& x, const HalfEdge& y) { return x.hi < y.hi; });
    for (auto i = first, j = first; i != last; i = j) {
      for (j = i + 1; j != last && j->hi == i->hi; ++j) {
      }
      ++topo.n_edges;
      const std::uint32_t hi = i->hi;
      // The corners of a run's triangles at `lo`, and at `hi`.
      const auto at_lo = [&](const HalfEdge& e) { return e.forward ? e.corner : next(e.corner); };
      const auto at_hi = [&](const HalfEdge& e) { return e.forward ? next(e.corner) : e.corner; };
      for (auto e = i + 1; e != j; ++e) {
        triangles.unite(i->corner / 3, e->corner / 3);
        corners.unite(at_lo(*i), at_lo(*e));
        corners.unite(at_hi(*i), at_hi(*e));
      }
      const std::size_t m = static_cast<std::size_t>(j - i);
      const std::uint32_t t0 = i->corner / 3;
      const std::uint32_t a = i->forward ? lo : hi, b = i->forward ? hi : lo;  // as t0 runs
      if (m == 1) {
        if (c.problems.keep(Kind::BoundaryEdge)) {
          const Point3 where = edge_point(a, b);
          c.problems.add(Kind::BoundaryEdge, {t0}, {a, b}, where,
                         "edge " + std::to_string(a) + "-" + std::to_string(b) + " of triangle " +
                             std::to_string(t0) + " has no other triangle, near " + format(where));
        }
      } else if (m >= 3) {
        if (c.problems.keep(Kind::NonManifoldEdge)) {
          std::vector<std::size_t> ts;
          for (auto e = i; e != j; ++e) ts.push_back(e->corner / 3);
          const Point3 where = edge_point(lo, hi);
          const std::string list = join(ts);
          c.problems.add(Kind::NonManifoldEdge, std::move(ts), {lo, hi}, where,
                         "edge " + std::to_string(lo) + "-" + std::to_string(hi) + " has " +
                             std::to_string(m) + " triangles (" + list + ") near " + format(where));
        }
      } else if (i->forward == (i + 1)->forward) {
        if (c.problems.keep(Kind::InconsistentOrientation)) {
          const std::uint32_t t1 = (i + 1)->corner / 3;
          const Point3 where = edge_point(a, b);
          c.problems.add(Kind::InconsistentOrientation, {t0, t1}, {a, b}, where,
                         "triangles " + std::to_string(t0) + " and " + std::to_string(t1) +
                             " both traverse edge " + std::to_string(a) + "->" + std::to_string(b) +
                             " near " + format(where));
        }
      }
    }
  }

  // Components, and fans: a corner that is its own root starts one fan at its vertex.
  topo.component.assign(nt, 0);
  std::vector<std::uint32_t> fans(nv, 0);
  for (std::uint32_t t = 0; t < nt; ++t) {
    if (!c.valid[t]) continue;
    topo.component[t] = triangles.find(t);
    if (topo.component[t] == t) ++topo.n_components;
    for (std::uint32_t k = 0; k < 3; ++k)
      if (corners.find(3 * t + k) == 3 * t + k) ++fans[tris[t].v[k].index()];
  }
  std::unordered_map<std::uint32_t, std::size_t> reported;  // vertex -> its problem's slot
  std::vector<std::uint32_t> bad_vertices;
  for (std::uint32_t v = 0; v < fans.size(); ++v)
    if (fans[v] > 1 && c.problems.keep(Kind::NonManifoldVertex)) {
      reported.emplace(v, bad_vertices.size());
      bad_vertices.push_back(v);
    }
  if (!bad_vertices.empty()) {
    std::vector<std::vector<std::size_t>> incident(bad_vertices.size());
    for (std::size_t t = 0; t < nt; ++t) {
      if (!c.valid[t]) continue;
      for (const VertexId v : tris[t].v)
        if (const auto it = reported.find(v.value); it != reported.end())
          incident[it->second].push_back(t);
    }
    for (std::size_t i = 0; i < bad_vertices.size(); ++i) {
      const std::uint32_t v = bad_vertices[i];
      const Point3 where = c.finite_vertex[v] ? c.s.points[v] : Point3{0, 0, 0};
      const std::string list = join(incident[i]);
      c.problems.add(Kind::NonManifoldVertex, std::move(incident[i]), {v}, where,
                     "the triangles (" + list + ") around vertex " + std::to_string(v) + " form " +
                         std::to_string(fans[v]) + " separate fans at " + format(where));
    }
  }
  return topo;
}

void check_self_intersections(Context& c, std::size_t cap) {
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t t = 0; t < c.s.triangles.size(); ++t)
    if (c.finite_triangle[t] && !c.zero_area[t]) candidates.push_back(t);
  const auto found = find_self_intersections(c.s, candidates, cap);
  c.problems.count(Kind::SelfIntersection, found.count);
  for (const auto& [i, j] : found.smallest) {
    const Point3 where = intersection_witness(c.s, i, j);
    std::vector<std::size_t> vertices;
    for (const std::uint32_t t : {i, j})
      for (const VertexId v : c.s.triangles[t].v) vertices.push_back(v.index());
    c.problems.add(Kind::SelfIntersection, {i, j}, std::move(vertices), where,
                   "triangles " + std::to_string(i) + " and " + std::to_string(j) +
                       " intersect near " + format(where));
  }
}

/// The volume check on a closed, edge-manifold, consistently oriented surface (see the top).
/// Returns the enclosed volume.
double check_volume(Context& c, const Topology& topo) {
  std::vector<std::uint32_t> ts;
  for (std::uint32_t t = 0; t < c.s.triangles.size(); ++t)
    if (c.valid[t]) ts.push_back(t);
  if (ts.empty()) {  // nothing to mesh: a point set, or a file without faces
    if (c.problems.keep(Kind::InwardOrientation))
      c.problems.add(Kind::InwardOrientation, {}, {}, Point3{0, 0, 0},
                     "the surface has no triangles: it encloses no volume to mesh");
    return 0;
  }
  // A vertex of the surface as the apex of every tet: terms stay small for a surface far from
  // the origin, and the tets on its own triangles vanish.
  const Point3 apex = c.s.point(c.s.triangles[ts.front()].v[0]);
  const auto volume = enclosed_volume(c.s, ts, apex);
  if (volume.sign != Sign::Positive && c.problems.keep(Kind::InwardOrientation)) {
    std::unordered_map<std::uint32_t, double> per_component;
    for (const std::uint32_t t : ts) {
      const auto& v = c.s.triangles[t].v;
      per_component[topo.component[t]] +=
          volume_term(apex, c.s.point(v[0]), c.s.point(v[1]), c.s.point(v[2])).det;
    }
    std::vector<std::size_t> inward;  // component roots are their smallest triangles
    for (const auto& [root, six_volume] : per_component)
      if (six_volume <= 0) inward.push_back(root);
    std::sort(inward.begin(), inward.end());
    if (inward.empty()) inward.push_back(ts.front());
    const Point3 where = c.centroid_of(inward.front());
    std::ostringstream msg;
    if (volume.sign == Sign::Negative)
      msg << "the surface encloses a negative volume (" << volume.six_volume / 6
          << "): its triangles face inward";
    else
      msg << "the surface encloses zero volume: it is degenerate";
    msg << "; look at the component(s) of triangle(s) " << join(inward) << " near "
        << format(where);
    c.problems.add(Kind::InwardOrientation, std::move(inward), {}, where, msg.str());
  }
  return volume.six_volume / 6;
}

}  // namespace

SurfaceReport check_surface(const TriangleSoup& s, const SurfaceCheckOptions& o) {
  Context c{s, Problems(o.max_problems_per_kind), {}, {}, {}, {}};
  SurfaceReport report;
  report.n_vertices = s.points.size();
  report.n_triangles = s.triangles.size();

  check_vertices(c);
  check_triangles(c);
  const Topology topo = check_edges_and_vertices(c);
  report.n_edges = topo.n_edges;
  report.n_components = topo.n_components;
  if (o.self_intersections) check_self_intersections(c, o.max_problems_per_kind);

  // The volume is defined once the triangles form a closed, oriented 2-cycle; a non-manifold
  // vertex does not spoil that (two closed surfaces touching in a point still bound a volume).
  bool all_finite = true;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    all_finite = all_finite && (!c.valid[t] || c.finite_triangle[t]);
  const bool closed = c.problems.total(Kind::BoundaryEdge) == 0 &&
                      c.problems.total(Kind::NonManifoldEdge) == 0 &&
                      c.problems.total(Kind::InconsistentOrientation) == 0;
  if (closed && all_finite) report.enclosed_volume = check_volume(c, topo);

  c.problems.move_into(report);
  return report;
}

}  // namespace tetfront
