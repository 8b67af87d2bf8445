#include "tetfront/volume/delaunay.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/spatial/spatial_sort.hpp"

namespace tetfront {
namespace {

bool collinear(const Point3& a, const Point3& b, const Point3& c) {
  return orient2d({a.x, a.y}, {b.x, b.y}, {c.x, c.y}) == Sign::Zero &&
         orient2d({a.y, a.z}, {b.y, b.z}, {c.y, c.z}) == Sign::Zero &&
         orient2d({a.x, a.z}, {b.x, b.z}, {c.x, c.z}) == Sign::Zero;
}

}  // namespace

Delaunay3::Delaunay3(std::span<const Point3> points, bool spatial_order)
    : points_(points.begin(), points.end()), input_vertex_(points.size()) {
  std::vector<std::uint32_t> order;
  if (spatial_order) {
    order = brio_order(points);
  } else {
    order.resize(points.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  }
  for (std::uint32_t i = 0; i < input_vertex_.size(); ++i) input_vertex_[i] = i;
  start(points, order);
}

bool Delaunay3::finite(std::uint32_t c) const {
  const auto& v = cells_[c].v;
  return v[0] != kInfinite && v[1] != kInfinite && v[2] != kInfinite && v[3] != kInfinite;
}

std::uint32_t Delaunay3::new_cell() {
  std::uint32_t c;
  if (!free_.empty()) {
    c = free_.back();
    free_.pop_back();
  } else {
    c = static_cast<std::uint32_t>(cells_.size());
    cells_.push_back({});
    mark_.push_back(0);
  }
  return c;
}

void Delaunay3::start(std::span<const Point3> pts, std::span<const std::uint32_t> order) {
  // Four affinely independent points, found in insertion order.
  std::array<std::uint32_t, 4> s{};
  std::size_t found = 0;
  std::vector<bool> used(pts.size(), false);
  for (std::uint32_t i : order) {
    const Point3& p = pts[i];
    bool ok = false;
    if (found == 0) ok = true;
    else if (found == 1) ok = !(p == pts[s[0]]);
    else if (found == 2) ok = !collinear(pts[s[0]], pts[s[1]], p);
    else ok = orient3d(pts[s[0]], pts[s[1]], pts[s[2]], p) != Sign::Zero;
    if (ok) {
      s[found++] = i;
      used[i] = true;
      if (found == 4) break;
    }
  }
  if (found < 4)
    throw std::invalid_argument("Delaunay3: the " + std::to_string(pts.size()) +
                                " points span no tetrahedron (fewer than four affinely independent)");
  if (orient3d(pts[s[0]], pts[s[1]], pts[s[2]], pts[s[3]]) == Sign::Negative) std::swap(s[0], s[1]);

  const std::uint32_t f = new_cell();
  cells_[f].v = s;
  std::array<std::uint32_t, 4> ghosts{};
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t g = new_cell();
    ghosts[i] = g;
    auto w = s;
    w[i] = kInfinite;
    std::swap(w[(i + 1) & 3], w[(i + 2) & 3]);  // the infinite vertex on the other side
    cells_[g].v = w;
    cells_[g].adj[i] = (f << 2) | static_cast<std::uint32_t>(i);
    cells_[f].adj[i] = (g << 2) | static_cast<std::uint32_t>(i);
  }
  // Ghost to ghost: across the faces through the infinite vertex, keyed by their finite edge.
  for (int a = 0; a < 4; ++a)
    for (int m = 0; m < 4; ++m) {
      if (m == a) continue;
      const std::uint32_t ga = ghosts[a];
      // The face of ghost a opposite its vertex m holds the infinite vertex and the two finite
      // vertices other than cells_[ga].v[m]; the ghost on the other side is the one made from
      // the finite face opposite cells_[ga].v[m].
      const std::uint32_t opposite_vertex = cells_[ga].v[m];
      int b = 0;
      while (s[b] != opposite_vertex) ++b;
      const std::uint32_t gb = ghosts[b];
      int mb = 0;
      while (cells_[gb].v[mb] != s[a]) ++mb;
      cells_[ga].adj[m] = (gb << 2) | static_cast<std::uint32_t>(mb);
    }
  last_ = f;
  stats_.inserted = 4;
  for (std::uint32_t i : order) {
    if (used[i]) continue;
    input_vertex_[i] = insert_vertex(i, kNone);
  }
}

bool Delaunay3::conflict(std::uint32_t c, const Point3& p) const {
  const Cell& x = cells_[c];
  int k = -1;
  for (int i = 0; i < 4; ++i)
    if (x.v[i] == kInfinite) k = i;
  if (k < 0)
    return insphere_sos(points_[x.v[0]], points_[x.v[1]], points_[x.v[2]], points_[x.v[3]], p) ==
           Sign::Positive;
  std::array<const Point3*, 4> q;
  for (int i = 0; i < 4; ++i) q[i] = i == k ? &p : &points_[x.v[i]];
  const Sign s = orient3d(*q[0], *q[1], *q[2], *q[3]);
  if (s != Sign::Zero) return s == Sign::Positive;
  const Cell& n = cells_[x.adj[k] >> 2];  // the finite cell behind the hull face
  return insphere_sos(points_[n.v[0]], points_[n.v[1]], points_[n.v[2]], points_[n.v[3]], p) ==
         Sign::Positive;
}

std::uint32_t Delaunay3::locate(const Point3& p, std::uint32_t hint) const {
  std::uint32_t c = hint != kNone && hint < cells_.size() && alive(hint) ? hint : last_;
  if (!finite(c)) {
    int k = 0;
    while (cells_[c].v[k] != kInfinite) ++k;
    c = cells_[c].adj[k] >> 2;
  }
  std::uint32_t prev = kNone;
  for (;;) {
    if (!finite(c)) return c;
    rng_ = rng_ * 6364136223846793005ull + 1442695040888963407ull;
    const int r = static_cast<int>(rng_ >> 62);
    const Cell& x = cells_[c];
    bool moved = false;
    for (int t = 0; t < 4 && !moved; ++t) {
      const int i = (r + t) & 3;
      const std::uint32_t n = x.adj[i] >> 2;
      if (n == prev) continue;
      std::array<const Point3*, 4> q;
      for (int j = 0; j < 4; ++j) q[j] = j == i ? &p : &points_[x.v[j]];
      if (orient3d(*q[0], *q[1], *q[2], *q[3]) == Sign::Negative) {
        prev = c;
        c = n;
        moved = true;
        ++stats_.walk_steps;
      }
    }
    if (!moved) return c;
  }
}

std::uint32_t Delaunay3::insert(const Point3& p, std::uint32_t hint) {
  if (cells_.empty()) throw std::logic_error("Delaunay3::insert: the triangulation is not started");
  const auto idx = static_cast<std::uint32_t>(points_.size());
  points_.push_back(p);
  const std::uint32_t v = insert_vertex(idx, hint);
  if (v != idx) points_.pop_back();
  return v;
}

std::uint32_t Delaunay3::insert_if(const Point3& p, const CellFilter& allowed, std::uint32_t hint) {
  if (cells_.empty()) throw std::logic_error("Delaunay3::insert_if: the triangulation is not started");
  const auto idx = static_cast<std::uint32_t>(points_.size());
  points_.push_back(p);
  const std::uint32_t v = insert_vertex(idx, hint, &allowed);
  if (v != idx) {
    points_.pop_back();
    return kNone;
  }
  return v;
}

std::uint32_t Delaunay3::insert_vertex(std::uint32_t idx, std::uint32_t hint, const CellFilter* allowed) {
  const Point3 p = points_[idx];
  const std::uint32_t start = locate(p, hint);
  if (finite(start))
    for (std::uint32_t w : cells_[start].v)
      if (points_[w] == p) {
        ++stats_.duplicates;
        return w;
      }

  // The cavity: the cells in conflict, found from the located one (which is).
  stamp_ += 2;
  const std::uint32_t in = stamp_, out = stamp_ + 1;
  stack_.assign(1, start);
  cavity_.clear();
  boundary_.clear();
  if (allowed && !(*allowed)(start)) return kNone;
  mark_[start] = in;
  while (!stack_.empty()) {
    const std::uint32_t x = stack_.back();
    stack_.pop_back();
    cavity_.push_back(x);
    for (std::uint32_t j = 0; j < 4; ++j) {
      const std::uint32_t n = cells_[x].adj[j] >> 2;
      if (mark_[n] == in) continue;
      if (mark_[n] != out) {
        if (conflict(n, p)) {
          if (allowed && !(*allowed)(n)) return kNone;
          mark_[n] = in;
          stack_.push_back(n);
          continue;
        }
        mark_[n] = out;
      }
      boundary_.emplace_back(x, j);
    }
  }
  ++stats_.inserted;
  stats_.conflict_cells += cavity_.size();

  // The cone from p over the cavity's boundary. New cells are written into fresh slots (the
  // cavity's cells are read until the last boundary face is done), then the cavity is freed.
  const std::size_t nb = boundary_.size();
  std::size_t table = 64;
  while (table < 4 * 3 * nb) table *= 2;
  if (edges_.size() < table) edges_.assign(table, EdgeSlot{0, 0, 0});
  else table = edges_.size();
  const std::uint32_t gen = ++edge_gen_;
  const int shift = 64 - std::countr_zero(table);
  std::uint32_t made = kNone;
  made_.clear();
  std::vector<Cell>& fresh = fresh_;
  fresh.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const auto [x, j] = boundary_[b];
    fresh[b].v = cells_[x].v;
    fresh[b].v[j] = idx;
    fresh[b].adj[j] = cells_[x].adj[j];
  }
  for (std::uint32_t x : cavity_) {
    cells_[x].adj[0] = kNone;
    free_.push_back(x);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    const std::uint32_t j = boundary_[b].second;
    const std::uint32_t id = new_cell();
    Cell& c = cells_[id];
    c = fresh[b];
    const std::uint32_t o = c.adj[j];
    cells_[o >> 2].adj[o & 3] = (id << 2) | j;
    for (std::uint32_t m = 0; m < 4; ++m) {
      if (m == j) continue;
      // The face opposite v[m] holds p and the edge {v[k] : k != j, m}.
      std::uint32_t a = kNone, e = kNone;
      for (std::uint32_t k = 0; k < 4; ++k) {
        if (k == j || k == m) continue;
        (a == kNone ? a : e) = c.v[k];
      }
      const std::uint64_t key = edge_key(a, e);
      std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift);
      for (;; h = (h + 1) & (table - 1)) {
        EdgeSlot& slot = edges_[h];
        if (slot.gen != gen) {
          slot = {key, (id << 2) | m, gen};
          break;
        }
        if (slot.key == key) {
          c.adj[m] = slot.link;
          cells_[slot.link >> 2].adj[slot.link & 3] = (id << 2) | m;
          break;
        }
      }
    }
    if (made == kNone || finite(id)) made = id;
    made_.push_back(id);
  }
  last_ = made;
  return idx;
}

std::size_t Delaunay3::n_finite_cells() const {
  std::size_t n = 0;
  for (std::uint32_t c = 0; c < cells_.size(); ++c)
    if (alive(c) && finite(c)) ++n;
  return n;
}

std::vector<std::array<VertexId, 4>> Delaunay3::finite_tets() const {
  std::vector<std::array<VertexId, 4>> out;
  out.reserve(n_finite_cells());
  for (std::uint32_t c = 0; c < cells_.size(); ++c)
    if (alive(c) && finite(c)) {
      const auto& v = cells_[c].v;
      out.push_back({VertexId(v[0]), VertexId(v[1]), VertexId(v[2]), VertexId(v[3])});
    }
  return out;
}

}  // namespace tetfront
