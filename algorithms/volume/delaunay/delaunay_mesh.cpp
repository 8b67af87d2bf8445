#include "tetfront/volume/delaunay_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "tetfront/kernel/construction.hpp"
#include "tetfront/kernel/ear_clipping.hpp"
#include "tetfront/kernel/intersection.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/mesh/tet_mesh.hpp"
#include "tetfront/volume/delaunay.hpp"

namespace tetfront {
namespace {

using u32 = std::uint32_t;
constexpr u32 kNone = 0xffffffffu;

std::uint64_t edge_key(u32 a, u32 b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t{a} << 32) | b;
}

Point3 lerp(const Point3& a, const Point3& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
}

double dist(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

Point3 normal(const Point3& a, const Point3& b, const Point3& c) {
  const Point3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

// Where a vertex of the recovery lies: an input vertex, a Steiner point on an input edge or on
// an input triangle.
enum class Kind : std::uint8_t { Input, OnEdge, OnFace, Interior };

// ---------------------------------------------------------------------------------------------
// Stage 1 and 2: the conforming Delaunay triangulation and the inside cells.

class Recovery {
 public:
  Recovery(const std::vector<Point3>& pts, const std::vector<std::array<u32, 3>>& faces,
           const DelaunayMeshOptions& o)
      : faces_(faces), dt_(pts) {
    for (u32 i = 0; i < pts.size(); ++i)
      if (dt_.input_vertex()[i] != i)
        throw std::invalid_argument("Delaunay method: surface vertices " +
                                    std::to_string(dt_.input_vertex()[i]) + " and " +
                                    std::to_string(i) + " have the same coordinates");
    n_input_ = static_cast<u32>(pts.size());
    max_steiner_ = o.max_steiner ? o.max_steiner : 20 * pts.size() + 1000;
    max_rounds_ = o.max_rounds;
    kind_.assign(pts.size(), Kind::Input);
    owner_.assign(pts.size(), kNone);
    vertex_faces_.resize(pts.size());
    std::unordered_map<std::uint64_t, u32> edge_id;
    face_edges_.resize(faces.size());
    for (u32 f = 0; f < faces.size(); ++f)
      for (int i = 0; i < 3; ++i) {
        const u32 a = faces[f][i], b = faces[f][(i + 1) % 3];
        vertex_faces_[a].push_back(f);
        const auto [it, fresh] = edge_id.try_emplace(edge_key(a, b), static_cast<u32>(edges_.size()));
        if (fresh) {
          edges_.push_back({std::min(a, b), std::max(a, b)});
          edge_faces_.emplace_back();
          edge_points_.push_back({{0.0, std::min(a, b)}, {1.0, std::max(a, b)}});
        }
        edge_faces_[it->second].push_back(f);
        face_edges_[f][i] = it->second;
      }
    face_points_.resize(faces.size());
  }

  /// Geometry recovery: Steiner points until every input edge and face is a union of
  /// triangulation edges and faces.
  void recover() {
    for (int round = 0;; ++round) {
      if (round >= max_rounds_)
        throw std::runtime_error("Delaunay method: geometry recovery did not finish in " +
                                 std::to_string(max_rounds_) + " rounds");
      if (split_missing_edges()) continue;
      if (!split_uncovered_faces()) break;
    }
  }

  /// Labels the cells inside or outside the surface, by its orientation (exact).
  void classify();
  /// The cells inside, as tets on the recovery's vertices (after classify()).
  std::vector<std::array<u32, 4>> inside_cells() const;
  /// Delaunay refinement inside: the circumcentre of every inside cell of quality below q_bad
  /// is inserted when the cells it takes are all inside (so no surface face or edge is lost);
  /// at most max_points points. Returns how many were inserted.
  std::size_t refine(double q_bad, std::size_t max_points);

  bool on_face(u32 v, u32 f) const {
    switch (kind_[v]) {
      case Kind::Input:
        return std::find(vertex_faces_[v].begin(), vertex_faces_[v].end(), f) != vertex_faces_[v].end();
      case Kind::OnEdge: {
        const auto& ef = edge_faces_[owner_[v]];
        return std::find(ef.begin(), ef.end(), f) != ef.end();
      }
      case Kind::OnFace:
        return owner_[v] == f;
      case Kind::Interior:
        return false;
    }
    return false;
  }
  /// The input faces a vertex lies on.
  std::vector<u32> faces_of(u32 v) const {
    switch (kind_[v]) {
      case Kind::Input: return vertex_faces_[v];
      case Kind::OnEdge: return edge_faces_[owner_[v]];
      case Kind::OnFace: return {owner_[v]};
      case Kind::Interior: return {};
    }
    return {};
  }
  /// The input face that the triangle xyz lies on, or kNone.
  u32 face_of(u32 x, u32 y, u32 z) const {
    for (u32 f : faces_of(x))
      if (on_face(y, f) && on_face(z, f)) return f;
    return kNone;
  }

  const Delaunay3& dt() const { return dt_; }
  Kind kind(u32 v) const { return kind_[v]; }
  u32 owner(u32 v) const { return owner_[v]; }
  std::size_t steiner_edges() const { return steiner_edges_; }
  std::size_t steiner_faces() const { return steiner_faces_; }
  const std::vector<std::array<u32, 3>>& faces() const { return faces_; }

 private:
  u32 add_steiner(const Point3& p, Kind k, u32 owner) {
    if (steiner_edges_ + steiner_faces_ >= max_steiner_)
      throw std::runtime_error("Delaunay method: geometry recovery needed more than " +
                               std::to_string(max_steiner_) + " Steiner points");
    const u32 before = static_cast<u32>(dt_.points().size());
    const u32 v = dt_.insert(p);
    if (v != before)
      throw std::runtime_error("Delaunay method: a Steiner point fell on vertex " + std::to_string(v) +
                               " (features below the coordinates' resolution)");
    kind_.push_back(k);
    owner_.push_back(owner);
    (k == Kind::OnEdge ? steiner_edges_ : steiner_faces_)++;
    return v;
  }

  std::unordered_set<std::uint64_t> dt_edges() const {
    std::unordered_set<std::uint64_t> s;
    s.reserve(dt_.cells().size() * 2);
    for (u32 c = 0; c < dt_.cells().size(); ++c) {
      if (!dt_.alive(c) || !dt_.finite(c)) continue;
      const auto& v = dt_.cells()[c].v;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) s.insert(edge_key(v[i], v[j]));
    }
    return s;
  }

  /// Splits every subsegment missing from the triangulation; false when none is missing.
  bool split_missing_edges() {
    const auto present = dt_edges();
    struct Split {
      u32 edge;
      double t;
    };
    std::vector<Split> splits;
    for (u32 e = 0; e < edges_.size(); ++e) {
      const auto& pts = edge_points_[e];
      const double len = dist(dt_.points()[edges_[e][0]], dt_.points()[edges_[e][1]]);
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        if (present.count(edge_key(pts[i].second, pts[i + 1].second))) continue;
        const double t0 = pts[i].first, t1 = pts[i + 1].first;
        double t = 0.5 * (t0 + t1);
        // Concentric shells: from an input vertex, split at a power of two, so that the splits
        // of two edges meeting at a small angle at that vertex meet on common spheres.
        const bool from0 = t0 == 0.0, from1 = t1 == 1.0;
        if (from0 != from1 && len > 0) {
          const double l = (t1 - t0) * len;
          const double d = std::exp2(std::round(std::log2(0.5 * l)));
          t = from0 ? t0 + d / len : t1 - d / len;
        }
        splits.push_back({e, t});
      }
    }
    for (const Split& s : splits) {
      const Point3 p = lerp(dt_.points()[edges_[s.edge][0]], dt_.points()[edges_[s.edge][1]], s.t);
      const u32 v = add_steiner(p, Kind::OnEdge, s.edge);
      auto& pts = edge_points_[s.edge];
      pts.insert(std::upper_bound(pts.begin(), pts.end(), std::make_pair(s.t, 0u),
                                  [](const auto& a, const auto& b) { return a.first < b.first; }),
                 {s.t, v});
    }
    return !splits.empty();
  }

  /// For every input face not covered by triangulation faces, a Steiner point where a crossing
  /// triangulation edge meets it; false when every face is covered.
  bool split_uncovered_faces() {
    // The triangulation faces on each input face.
    std::vector<std::vector<std::array<u32, 3>>> sub(faces_.size());
    const auto& cells = dt_.cells();
    for (u32 c = 0; c < cells.size(); ++c) {
      if (!dt_.alive(c)) continue;
      for (u32 i = 0; i < 4; ++i) {
        const u32 n = cells[c].adj[i] >> 2;
        if (n < c) continue;  // each face once
        std::array<u32, 3> f;
        int k = 0;
        bool infinite = false;
        for (u32 j = 0; j < 4; ++j)
          if (j != i) {
            f[k++] = cells[c].v[j];
            infinite |= cells[c].v[j] == Delaunay3::kInfinite;
          }
        if (infinite) continue;
        for (u32 g : faces_of(f[0]))
          if (on_face(f[1], g) && on_face(f[2], g)) sub[g].push_back(f);
      }
    }
    std::vector<u32> uncovered;
    for (u32 g = 0; g < faces_.size(); ++g)
      if (!covered(g, sub[g])) uncovered.push_back(g);
    if (uncovered.empty()) return false;

    // Vertex to cells, for the search of crossing edges.
    std::vector<u32> start(dt_.points().size() + 1, 0), list;
    for (u32 c = 0; c < cells.size(); ++c)
      if (dt_.alive(c) && dt_.finite(c))
        for (u32 v : cells[c].v) ++start[v + 1];
    for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
    list.resize(start.back());
    {
      std::vector<u32> fill(start.begin(), start.end() - 1);
      for (u32 c = 0; c < cells.size(); ++c)
        if (dt_.alive(c) && dt_.finite(c))
          for (u32 v : cells[c].v) list[fill[v]++] = c;
    }
    std::vector<Point3> inserts;
    std::vector<u32> owners;
    for (u32 g : uncovered) {
      Point3 p;
      if (!crossing_point(g, start, list, p)) {
        // No edge crosses g's interior (the rounding of earlier Steiner points can leave a face
        // uncovered that way): split it at its centroid.
        const auto& P = dt_.points();
        const Point3 &a = P[faces_[g][0]], &b = P[faces_[g][1]], &c = P[faces_[g][2]];
        p = {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
      }
      inserts.push_back(p);
      owners.push_back(g);
    }
    for (std::size_t i = 0; i < inserts.size(); ++i) {
      const u32 v = add_steiner(inserts[i], Kind::OnFace, owners[i]);
      face_points_[owners[i]].push_back(v);
    }
    return true;
  }

  /// The faces on g make a disk bounded by g's subsegments: each subsegment in one of them,
  /// every other edge in two.
  bool covered(u32 g, const std::vector<std::array<u32, 3>>& sub) const {
    if (sub.empty()) return false;
    std::unordered_map<std::uint64_t, int> count;
    for (const auto& f : sub)
      for (int i = 0; i < 3; ++i) ++count[edge_key(f[i], f[(i + 1) % 3])];
    std::size_t boundary = 0;
    for (u32 e : face_edges_[g]) {
      const auto& pts = edge_points_[e];
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const auto it = count.find(edge_key(pts[i].second, pts[i + 1].second));
        if (it == count.end() || it->second != 1) return false;
        ++boundary;
      }
    }
    std::size_t ones = 0;
    for (const auto& [k, n] : count) {
      if (n == 1) ++ones;
      else if (n != 2) return false;
    }
    return ones == boundary;
  }

  /// A point where a triangulation edge crosses the interior of input face g (the crossing
  /// furthest inside g), found among the cells that meet g.
  bool crossing_point(u32 g, const std::vector<u32>& start, const std::vector<u32>& list, Point3& out) const {
    const auto& P = dt_.points();
    const auto& cells = dt_.cells();
    const Point3 &A = P[faces_[g][0]], &B = P[faces_[g][1]], &C = P[faces_[g][2]];
    const Vertex va{A, faces_[g][0]}, vb{B, faces_[g][1]}, vc{C, faces_[g][2]};
    std::unordered_set<u32> seen;
    std::vector<u32> stack;
    for (u32 w : faces_[g])
      for (u32 i = start[w]; i < start[w + 1]; ++i)
        if (seen.insert(list[i]).second) stack.push_back(list[i]);
    double best = -1;
    bool found = false;
    std::unordered_set<std::uint64_t> tried;
    while (!stack.empty()) {
      const u32 c = stack.back();
      stack.pop_back();
      const auto& v = cells[c].v;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const u32 x = v[i], y = v[j];
          if (on_face(x, g) || on_face(y, g) || !tried.insert(edge_key(x, y)).second) continue;
          const Sign sx = orient3d(A, B, C, P[x]), sy = orient3d(A, B, C, P[y]);
          if (sx == Sign::Zero || sy == Sign::Zero || sx == sy) continue;
          const Sign s1 = orient3d(P[x], P[y], A, B), s2 = orient3d(P[x], P[y], B, C),
                     s3 = orient3d(P[x], P[y], C, A);
          if (s1 == Sign::Zero || s1 != s2 || s2 != s3) continue;
          const Point3 p = segment_plane_intersection(P[x], P[y], A, B, C);
          // Depth inside g: the smallest barycentric coordinate (in doubles: only a choice).
          const Point3 n = normal(A, B, C);
          const double area = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
          auto bary = [&](const Point3& a, const Point3& b) {
            const Point3 m = normal(a, b, p);
            return (m.x * n.x + m.y * n.y + m.z * n.z) / (area * area);
          };
          const double depth = std::min({bary(A, B), bary(B, C), bary(C, A)});
          if (depth > best) best = depth, out = p, found = true;
        }
      // On to the neighbours across faces that meet g.
      for (u32 i = 0; i < 4; ++i) {
        const u32 n = cells[c].adj[i] >> 2;
        if (!dt_.finite(n) || seen.count(n)) continue;
        std::array<Vertex, 3> f;
        int k = 0;
        for (u32 j = 0; j < 4; ++j)
          if (j != i) f[k++] = Vertex{P[v[j]], v[j]};
        if (triangle_triangle_conflict<Exact>(f[0], f[1], f[2], va, vb, vc)) {
          seen.insert(n);
          stack.push_back(n);
        }
      }
    }
    return found;
  }

  std::vector<std::array<u32, 3>> faces_;
  Delaunay3 dt_;
  u32 n_input_ = 0;
  std::size_t max_steiner_ = 0, steiner_edges_ = 0, steiner_faces_ = 0;
  int max_rounds_ = 0;
  std::vector<Kind> kind_;
  std::vector<u32> owner_;
  std::vector<std::uint8_t> label_;  // per cell: 1 inside, 2 outside
  std::vector<std::vector<u32>> vertex_faces_;
  std::vector<std::array<u32, 2>> edges_;
  std::vector<std::vector<u32>> edge_faces_;
  std::vector<std::vector<std::pair<double, u32>>> edge_points_;  // (t, vertex), sorted by t
  std::vector<std::array<u32, 3>> face_edges_;
  std::vector<std::vector<u32>> face_points_;
};

void Recovery::classify() {
  const auto& cells = dt_.cells();
  const auto& P = dt_.points();
  // 0 unknown, 1 inside, 2 outside.
  std::vector<std::uint8_t>& label = label_;
  label.assign(cells.size(), 0);
  std::vector<u32> stack;
  auto set = [&](u32 c, std::uint8_t l) {
    if (label[c] == l) return;
    if (label[c] != 0)
      throw std::runtime_error("Delaunay method: cell " + std::to_string(c) +
                               " is both inside and outside the surface (is it closed and oriented?)");
    label[c] = l;
    stack.push_back(c);
  };
  // Faces on the surface: cells on their inner side are inside, on their outer side outside.
  std::unordered_set<FaceKey, FaceKeyHash> surface_face;
  for (u32 c = 0; c < cells.size(); ++c) {
    if (!dt_.alive(c)) continue;
    if (!dt_.finite(c)) {
      set(c, 2);
      continue;
    }
    const auto& v = cells[c].v;
    for (u32 i = 0; i < 4; ++i) {
      const auto& l = kTetFaces[i];
      const u32 g = face_of(v[l[0]], v[l[1]], v[l[2]]);
      if (g == kNone) continue;
      surface_face.insert(face_key({v[l[0]], v[l[1]], v[l[2]]}));
      const Sign s = orient3d(P[faces_[g][0]], P[faces_[g][1]], P[faces_[g][2]], P[v[i]]);
      if (s != Sign::Zero) set(c, s == Sign::Negative ? 1 : 2);
    }
  }
  while (!stack.empty()) {
    const u32 c = stack.back();
    stack.pop_back();
    for (u32 i = 0; i < 4; ++i) {
      const u32 n = cells[c].adj[i] >> 2;
      std::array<u32, 3> f;
      int k = 0;
      for (u32 j = 0; j < 4; ++j)
        if (j != i) f[k++] = cells[c].v[j];
      const bool infinite = f[0] == Delaunay3::kInfinite || f[1] == Delaunay3::kInfinite ||
                            f[2] == Delaunay3::kInfinite;
      if (!infinite && surface_face.count(face_key(f))) continue;
      set(n, label[c]);
    }
  }
  for (u32 c = 0; c < cells.size(); ++c)
    if (dt_.alive(c) && label[c] == 0) throw std::runtime_error("Delaunay method: cell not classified");
}

std::vector<std::array<u32, 4>> Recovery::inside_cells() const {
  std::vector<std::array<u32, 4>> out;
  for (u32 c = 0; c < dt_.cells().size(); ++c)
    if (dt_.alive(c) && label_[c] == 1) out.push_back(dt_.cells()[c].v);
  return out;
}

std::size_t Recovery::refine(double q_bad, std::size_t max_points) {
  const auto& cells = dt_.cells();
  auto q_of = [&](u32 c) {
    const auto& v = cells[c].v;
    const auto& P = dt_.points();
    return quality(P[v[0]], P[v[1]], P[v[2]], P[v[3]]);
  };
  std::vector<std::pair<u32, std::array<u32, 4>>> queue;
  for (u32 c = 0; c < cells.size(); ++c)
    if (dt_.alive(c) && label_[c] == 1 && q_of(c) < q_bad) queue.push_back({c, cells[c].v});
  const Delaunay3::CavityFilter inside = [&](std::span<const u32> cavity) {
    for (u32 x : cavity)
      if (label_[x] != 1) return false;
    return true;
  };
  std::size_t added = 0;
  for (std::size_t i = 0; i < queue.size() && added < max_points; ++i) {
    const auto [c, was] = queue[i];
    if (!dt_.alive(c) || cells[c].v != was) continue;  // replaced since
    const auto& P = dt_.points();
    const Point3 &a = P[was[0]], &b = P[was[1]], &cc = P[was[2]], &d = P[was[3]];
    // The circumcentre, in doubles relative to a.
    const Point3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{cc.x - a.x, cc.y - a.y, cc.z - a.z},
        w{d.x - a.x, d.y - a.y, d.z - a.z};
    const double uu = u.x * u.x + u.y * u.y + u.z * u.z, vv = v.x * v.x + v.y * v.y + v.z * v.z,
                 ww = w.x * w.x + w.y * w.y + w.z * w.z;
    const Point3 vw = normal({0, 0, 0}, v, w), wu = normal({0, 0, 0}, w, u), uv = normal({0, 0, 0}, u, v);
    const double det = 2 * (u.x * vw.x + u.y * vw.y + u.z * vw.z);
    if (!(std::fabs(det) > 0)) continue;
    const Point3 x{a.x + (uu * vw.x + vv * wu.x + ww * uv.x) / det,
                   a.y + (uu * vw.y + vv * wu.y + ww * uv.y) / det,
                   a.z + (uu * vw.z + vv * wu.z + ww * uv.z) / det};
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) continue;
    const u32 p = dt_.insert_if(x, inside, c);
    if (p == Delaunay3::kNone) continue;
    kind_.push_back(Kind::Interior);
    owner_.push_back(kNone);
    ++added;
    if (label_.size() < cells.size()) label_.resize(cells.size(), 0);
    for (u32 n : dt_.new_cells()) {
      label_[n] = 1;
      if (q_of(n) < q_bad) queue.push_back({n, cells[n].v});
    }
  }
  return added;
}

// The point deepest inside the half-spaces n_i . (x - p_i) > 0 (n_i unit normals) within the box
// |x - origin|_inf <= R: a small linear program (maximise t subject to n_i . (x - p_i) >= t),
// solved by the dense simplex method with Bland's rule from the feasible start x = origin.
// Returns the depth t (<= 0 when the half-spaces have no common interior near origin).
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
    const double pv = at(leave, enter);
    for (std::size_t c = 0; c < cols; ++c) at(leave, c) /= pv;
    for (std::size_t r = 0; r <= m; ++r) {
      if (r == leave) continue;
      const double f = at(r, enter);
      if (f == 0) continue;
      for (std::size_t c = 0; c < cols; ++c) at(r, c) -= f * at(leave, c);
    }
    basis[leave] = enter;
  }
  double z[7] = {0, 0, 0, 0, 0, 0, 0};
  for (std::size_t r = 0; r < m; ++r)
    if (basis[r] < nv) z[basis[r]] = at(r, cols - 1);
  out = {origin.x + z[0] - z[3], origin.y + z[1] - z[4], origin.z + z[2] - z[5]};
  return z[6] + t0;
}

// ---------------------------------------------------------------------------------------------
// Stage 3: boundary conformity recovery on the inside tets.

class Conformity {
 public:
  Conformity(const Recovery& r, std::vector<std::array<u32, 4>> tets)
      : r_(r), points_(r.dt().points()), tets_(std::move(tets)) {
    alive_.assign(tets_.size(), true);
    vertex_tets_.resize(points_.size());
    for (u32 t = 0; t < tets_.size(); ++t)
      for (u32 v : tets_[t]) vertex_tets_[v].push_back(t);
    for (const auto& t : tets_)
      for (const auto& l : kTetFaces) ++face_count_[face_key({t[l[0]], t[l[1]], t[l[2]]})];
    for (const auto& t : tets_)
      for (const auto& l : kTetFaces) {
        const std::array<u32, 3> f{t[l[0]], t[l[1]], t[l[2]]};
        if (face_count_[face_key(f)] == 1) boundary_[face_key(f)] = f;
      }
  }

  /// Takes every Steiner point off the surface that can be; returns how many stay on it.
  /// Points that fail are tried again after the others have moved (their fans change), until
  /// a pass moves none.
  std::size_t run() {
    std::vector<u32> todo;
    for (Kind k : {Kind::OnEdge, Kind::OnFace})
      for (u32 v = 0; v < r_.dt().points().size(); ++v)
        if (r_.kind(v) == k) todo.push_back(v);
    for (;;) {
      std::vector<u32> failed;
      for (u32 v : todo)
        if (on_boundary(v) && !remove_from_boundary(v)) failed.push_back(v);
      if (failed.size() == todo.size() || failed.empty()) return failed.size();
      todo = std::move(failed);
    }
  }

  TetMesh mesh(const std::vector<int>& labels) const {
    TetMesh m;
    m.points = points_;
    for (u32 t = 0; t < tets_.size(); ++t)
      if (alive_[t]) {
        const auto& T = tets_[t];
        m.tets.push_back({VertexId(T[0]), VertexId(T[1]), VertexId(T[2]), VertexId(T[3])});
        m.region.push_back(1);
      }
    for (const auto& [key, f] : boundary_) {
      const u32 g = r_.face_of(base(f[0]), base(f[1]), base(f[2]));
      m.boundary.push_back({{VertexId(f[0]), VertexId(f[1]), VertexId(f[2])}, g == kNone ? 0 : labels[g]});
    }
    return m;
  }

  std::size_t copies() const { return copy_of_.size(); }

  /// Why points could not be taken off the surface (counted over all attempts).
  struct Failures {
    std::size_t fan = 0, polygon = 0, position = 0, fit = 0;
  };
  const Failures& failures() const { return fails_; }

 private:
  /// A copy made for a second wedge stands for its original in the recovery's bookkeeping.
  u32 base(u32 v) const {
    const auto it = copy_of_.find(v);
    return it == copy_of_.end() ? v : it->second;
  }

  bool on_boundary(u32 v) const {
    for (u32 t : vertex_tets_[v]) {
      if (!alive_[t]) continue;
      for (const auto& l : kTetFaces) {
        const auto& T = tets_[t];
        const std::array<u32, 3> f{T[l[0]], T[l[1]], T[l[2]]};
        if ((f[0] == v || f[1] == v || f[2] == v) && boundary_.count(face_key(f))) return true;
      }
    }
    return false;
  }

  struct Wedge {
    std::vector<u32> tets;                       // alive tets on the vertex
    std::vector<std::array<u32, 3>> fan;         // boundary faces on the vertex, outward
    std::vector<std::array<u32, 3>> new_faces;   // their re-triangulation without the vertex
  };

  bool remove_from_boundary(u32 v) {
    // The tets on v in face-connected wedges.
    std::vector<u32> star;
    for (u32 t : vertex_tets_[v])
      if (alive_[t]) star.push_back(t);
    std::vector<int> wedge_of(star.size(), -1);
    std::vector<Wedge> wedges;
    for (std::size_t s = 0; s < star.size(); ++s) {
      if (wedge_of[s] >= 0) continue;
      const int w = static_cast<int>(wedges.size());
      wedges.emplace_back();
      std::vector<std::size_t> stack{s};
      wedge_of[s] = w;
      while (!stack.empty()) {
        const std::size_t a = stack.back();
        stack.pop_back();
        wedges[w].tets.push_back(star[a]);
        for (std::size_t b = 0; b < star.size(); ++b)
          if (wedge_of[b] < 0 && shared_vertices(tets_[star[a]], tets_[star[b]]) == 3) {
            wedge_of[b] = w;
            stack.push_back(b);
          }
      }
    }
    for (Wedge& w : wedges)
      for (u32 t : w.tets)
        for (const auto& l : kTetFaces) {
          const auto& T = tets_[t];
          std::array<u32, 3> f{T[l[0]], T[l[1]], T[l[2]]};
          if (f[0] != v && f[1] != v && f[2] != v) continue;
          if (!boundary_.count(face_key(f))) continue;
          while (f[0] != v) f = {f[1], f[2], f[0]};
          w.fan.push_back(f);
        }
    // Re-triangulate each wedge's fan on each input face, then place the point in each wedge.
    std::vector<Point3> place(wedges.size());
    for (std::size_t w = 0; w < wedges.size(); ++w) {
      if (wedges[w].fan.empty()) {
        place[w] = points_[v];  // an interior wedge (cannot happen for a boundary point's own)
        continue;
      }
      std::map<u32, std::vector<std::array<u32, 3>>> by_face;
      for (const auto& f : wedges[w].fan) {
        const u32 g = r_.face_of(base(f[0]), base(f[1]), base(f[2]));
        if (g == kNone) return fail(fails_.fan);
        by_face[g].push_back(f);
      }
      // Each polygon has a few triangulations (the best ears', fans from its vertices); the
      // rounding of nearly collinear points tilts thin triangles, so a combination whose
      // star has no interior may have a neighbour that does.
      std::vector<std::vector<std::vector<std::array<u32, 3>>>> options;
      for (const auto& [g, fan] : by_face) {
        options.emplace_back();
        if (!retriangulate(g, fan, options.back())) return fail(fails_.polygon);
      }
      std::vector<std::size_t> pick(options.size(), 0);
      bool placed = false;
      for (int tries = 0; tries < 32 && !placed; ++tries) {
        wedges[w].new_faces.clear();
        for (std::size_t f = 0; f < options.size(); ++f)
          for (const auto& t : options[f][pick[f]]) wedges[w].new_faces.push_back(t);
        placed = position(v, wedges[w], place[w]);
        std::size_t f = 0;
        while (f < pick.size() && ++pick[f] == options[f].size()) pick[f++] = 0;
        if (f == pick.size()) break;
      }
      if (!placed) return fail(fails_.position);
    }
    // The new tets must fit the mesh: their faces on the polygons are new, their faces on v
    // close up with the old fan faces and with each other.
    for (const Wedge& w : wedges) {
      std::unordered_map<FaceKey, int, FaceKeyHash> added;
      for (const auto& f : w.new_faces) {
        if (face_count_.count(face_key(f))) {
          return fail(fails_.fit);
        }
        const std::array<u32, 4> t{f[1], f[0], f[2], v};
        for (const auto& l : kTetFaces) ++added[face_key({t[l[0]], t[l[1]], t[l[2]]})];
      }
      for (const auto& [k, n] : added) {
        const bool on_v = k.v[0] == v || k.v[1] == v || k.v[2] == v;
        const auto it = face_count_.find(k);
        const int total = n + (it == face_count_.end() ? 0 : it->second);
        if (on_v ? total != 2 : total != 1) {
          return fail(fails_.fit);
        }
      }
    }
    // Commit: the first wedge keeps v, the others get copies.
    for (std::size_t w = 0; w < wedges.size(); ++w) {
      u32 id = v;
      if (w > 0) {
        id = static_cast<u32>(points_.size());
        points_.push_back(place[w]);
        vertex_tets_.emplace_back();
        copy_of_[id] = base(v);
        for (u32 t : wedges[w].tets) {
          count_faces(tets_[t], -1);
          for (u32& x : tets_[t])
            if (x == v) x = id;
          count_faces(tets_[t], +1);
          vertex_tets_[id].push_back(t);
          auto& on_v = vertex_tets_[v];
          on_v.erase(std::find(on_v.begin(), on_v.end(), t));
        }
      }
      for (const auto& f : wedges[w].fan) boundary_.erase(face_key(f));
      for (const auto& f : wedges[w].new_faces) {
        const u32 t = static_cast<u32>(tets_.size());
        tets_.push_back({f[1], f[0], f[2], id});
        alive_.push_back(true);
        count_faces(tets_.back(), +1);
        for (u32 x : tets_.back()) vertex_tets_[x].push_back(t);
        boundary_[face_key(f)] = f;
      }
      if (w == 0) points_[v] = place[0];
    }
    return true;
  }

  void count_faces(const std::array<u32, 4>& t, int d) {
    for (const auto& l : kTetFaces) {
      const FaceKey k = face_key({t[l[0]], t[l[1]], t[l[2]]});
      if ((face_count_[k] += d) == 0) face_count_.erase(k);
    }
  }

  static int shared_vertices(const std::array<u32, 4>& a, const std::array<u32, 4>& b) {
    int n = 0;
    for (u32 x : a)
      for (u32 y : b) n += x == y;
    return n;
  }

  /// The fan's outer polygon on input face g, triangulated without the fan's centre, in g's
  /// projection plane (exact orient2d): by ear clipping, best ears first, then as fans from each
  /// vertex that sees the whole polygon. False when there is no triangulation.
  bool retriangulate(u32 g, const std::vector<std::array<u32, 3>>& fan,
                     std::vector<std::vector<std::array<u32, 3>>>& options) const {
    // Link edges x -> y of the outward faces (v, x, y); the polygon follows them.
    std::unordered_map<u32, u32> next;
    std::unordered_set<u32> has_prev;
    for (const auto& f : fan) {
      if (!next.emplace(f[1], f[2]).second) return false;  // not a simple fan
      has_prev.insert(f[2]);
    }
    u32 first = fan[0][1];
    for (const auto& f : fan)
      if (!has_prev.count(f[1])) first = f[1];  // an open fan (v on an edge) starts here
    std::vector<u32> poly{first};
    for (u32 x = first; next.count(x);) {
      x = next[x];
      if (x == first) break;
      poly.push_back(x);
      if (poly.size() > fan.size() + 1) return false;
    }
    if (poly.size() != fan.size() + (next.count(poly.back()) ? 0 : 1)) return false;
    // The projection plane: drop the axis of the input face's largest normal component.
    const auto& F = r_.faces()[g];
    const auto& P0 = r_.dt().points();
    const Point3 n = normal(P0[F[0]], P0[F[1]], P0[F[2]]);
    const int axis = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z) ? 0
                     : std::fabs(n.y) >= std::fabs(n.z)                                 ? 1
                                                                                        : 2;
    auto proj = [&](u32 x) {
      const Point3& p = points_[x];
      return axis == 0 ? Point2{p.y, p.z} : axis == 1 ? Point2{p.z, p.x} : Point2{p.x, p.y};
    };
    const Sign sense = orient2d(proj(F[0]), proj(F[1]), proj(F[2]));
    if (sense == Sign::Zero) return false;
    auto turn = [&](u32 a, u32 b, u32 c) {
      const Sign s = orient2d(proj(a), proj(b), proj(c));
      return s == Sign::Zero ? 0 : s == sense ? 1 : -1;
    };
    std::vector<u32> ring = poly;
    // A fan of one sliver along the edge (the rounded point slightly off the edge's line): the
    // edge itself is what is left of it; the other face's polygon closes the tet on it.
    if (ring.size() == 2 && !next.count(poly.back())) {
      options.emplace_back();
      return true;
    }
    if (ring.size() < 3) return false;
    // A triangle of the polygon: convex, and no other polygon vertex in it (closed).
    auto ear = [&](u32 a, u32 b, u32 c) {
      if (turn(a, b, c) <= 0) return false;
      for (u32 x : poly) {
        if (x == a || x == b || x == c) continue;
        if (turn(a, b, x) >= 0 && turn(b, c, x) >= 0 && turn(c, a, x) >= 0) return false;
      }
      return true;
    };
    const std::size_t np = poly.size();
    for (std::size_t k = 0; k < np; ++k) {
      std::vector<std::array<u32, 3>> cone;
      bool ok = true;
      for (std::size_t i = 1; i + 1 < np && ok; ++i) {
        const u32 a = poly[k], b = poly[(k + i) % np], c = poly[(k + i + 1) % np];
        ok = ear(a, b, c);
        cone.push_back({a, b, c});
      }
      if (ok) options.push_back(std::move(cone));
    }
    // Ear clipping (best ears first), offered first.
    std::vector<Point2> flat;
    for (u32 x : poly) flat.push_back(proj(x));
    std::vector<std::array<u32, 3>> cut, out;
    if (!ear_clip(flat, sense, cut)) return !options.empty();
    for (const auto& t : cut) out.push_back({poly[t[0]], poly[t[1]], poly[t[2]]});
    options.insert(options.begin(), std::move(out));
    return true;
  }

  /// A position for v in wedge w where every tet on it is positive (exact), chosen for the
  /// best worst quality by a pattern search along the axes and the faces' inward normals.
  bool position(u32 v, const Wedge& w, Point3& out) const {
    // The faces opposite v, outward from v's side: v' must lie on their inner side.
    std::vector<std::array<u32, 3>> opp;
    for (u32 t : w.tets) {
      const auto& T = tets_[t];
      int k = 0;
      while (T[k] != v) ++k;
      const auto& l = kTetFaces[k];
      opp.push_back({T[l[0]], T[l[2]], T[l[1]]});  // orient3d(opp, v) > 0 for the tet to be positive
    }
    for (const auto& f : w.new_faces) opp.push_back({f[0], f[1], f[2]});
    // tets (f1, f0, f2, v') positive <=> orient3d(f0, f1, f2, v') < 0; flip to the same sense:
    for (std::size_t i = w.tets.size(); i < opp.size(); ++i) std::swap(opp[i][1], opp[i][2]);
    auto worst = [&](const Point3& x) {
      double q = INFINITY;
      for (const auto& f : opp) q = std::min(q, quality(points_[f[0]], points_[f[1]], points_[f[2]], x));
      return q;
    };
    // Start from the deepest point of the half-spaces (the kernel of the new star), then
    // improve the worst quality by a pattern search along the axes.
    std::vector<std::pair<Point3, Point3>> planes;
    double R = 0;
    for (const auto& f : opp) {
      const Point3 &a = points_[f[0]], &b = points_[f[1]], &c = points_[f[2]];
      Point3 n = normal(a, b, c);
      const double l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
      if (!(l > 0)) return false;
      planes.push_back({{n.x / l, n.y / l, n.z / l}, a});
      for (u32 x : f) R = std::max(R, dist(points_[x], points_[v]));
    }
    Point3 x;
    const double depth = deepest_point(planes, points_[v], R, x);
    if (!(depth > 0)) return false;
    double wx = worst(x);
    double step = INFINITY;
    for (const auto& f : opp)
      for (u32 y : f) step = std::min(step, dist(points_[y], x));
    step *= 0.25;
    const double stop = step * 1e-4;
    const Point3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int it = 0; it < 200 && step > stop; ++it) {
      Point3 best = x;
      double wb = wx;
      for (const Point3& d : dirs) {
        const Point3 y{x.x + step * d.x, x.y + step * d.y, x.z + step * d.z};
        const double wy = worst(y);
        if (wy > wb) wb = wy, best = y;
      }
      if (wb > wx) x = best, wx = wb;
      else step *= 0.5;
    }
    for (const auto& f : opp)
      if (orient3d(points_[f[0]], points_[f[1]], points_[f[2]], x) != Sign::Positive) return false;
    out = x;
    return true;
  }

  const Recovery& r_;
  std::vector<Point3> points_;
  std::vector<std::array<u32, 4>> tets_;
  std::vector<bool> alive_;
  std::vector<std::vector<u32>> vertex_tets_;
  std::unordered_map<FaceKey, std::array<u32, 3>, FaceKeyHash> boundary_;
  std::unordered_map<FaceKey, int, FaceKeyHash> face_count_;  // faces of the tets
  std::unordered_map<u32, u32> copy_of_;
  Failures fails_;

  static bool fail(std::size_t& counter) {
    ++counter;
    return false;
  }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

VolumeResult mesh_delaunay(const TriangleSoup& surface, const DelaunayMeshOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  VolumeResult result;
  result.mesh.points = surface.points;
  if (surface.triangles.empty()) return result;
  // The vertices the triangles use, numbered compactly for the triangulation.
  std::vector<u32> local(surface.points.size(), kNone), global;
  std::vector<std::array<u32, 3>> faces;
  std::vector<int> labels;
  for (const Triangle& t : surface.triangles) {
    std::array<u32, 3> f;
    for (int i = 0; i < 3; ++i) {
      const u32 v = t.v[i].value;
      if (local[v] == kNone) {
        local[v] = static_cast<u32>(global.size());
        global.push_back(v);
      }
      f[i] = local[v];
    }
    faces.push_back(f);
    labels.push_back(t.label);
  }
  std::vector<Point3> pts;
  for (u32 v : global) pts.push_back(surface.points[v]);

  Recovery rec(pts, faces, options);
  rec.recover();
  const double t_recover = seconds_since(t0);
  rec.classify();
  const std::size_t refined =
      options.refine_quality > 0 ? rec.refine(options.refine_quality, options.max_refine_points
                                                                         ? options.max_refine_points
                                                                         : 4 * pts.size() + 1000)
                                 : 0;
  Conformity conf(rec, rec.inside_cells());
  const std::size_t left = conf.run();
  TetMesh m = conf.mesh(labels);

  // Back to the surface's numbering; Steiner points after its points.
  std::vector<u32> to_global(m.points.size());
  for (u32 i = 0; i < m.points.size(); ++i) {
    if (i < global.size()) {
      to_global[i] = global[i];
    } else {
      to_global[i] = static_cast<u32>(result.mesh.points.size());
      result.mesh.points.push_back(m.points[i]);
    }
  }
  for (const auto& t : m.tets)
    result.mesh.tets.push_back({VertexId(to_global[t[0].value]), VertexId(to_global[t[1].value]),
                                VertexId(to_global[t[2].value]), VertexId(to_global[t[3].value])});
  result.mesh.region = m.region;
  for (const auto& b : m.boundary)
    result.mesh.boundary.push_back({{VertexId(to_global[b.v[0].value]), VertexId(to_global[b.v[1].value]),
                                     VertexId(to_global[b.v[2].value])},
                                    b.label});
  result.surface_kept = left == 0;
  auto& s = result.stats;
  s["tets"] = double(result.mesh.tets.size());
  s["steiner_on_edges"] = double(rec.steiner_edges());
  s["steiner_on_faces"] = double(rec.steiner_faces());
  s["steiner_left_on_surface"] = double(left);
  s["steiner_copies"] = double(conf.copies());
  s["refinement_points"] = double(refined);
  s["conformity_failed_fan"] = double(conf.failures().fan);
  s["conformity_failed_polygon"] = double(conf.failures().polygon);
  s["conformity_failed_position"] = double(conf.failures().position);
  s["conformity_failed_fit"] = double(conf.failures().fit);
  s["recovery_seconds"] = t_recover;
  s["seconds"] = seconds_since(t0);
  return result;
}

namespace {

/// The region the AFT left, grown by `layers` layers of its tets (those with a vertex on the
/// region's boundary): the tets kept, and the region's outward boundary.
void grow_cavity(const TetMesh& mesh, const Front& leftover, int layers, std::vector<bool>& keep,
                 TriangleSoup& cavity) {
  const bool all = layers >= (1 << 30);  // the whole domain
  keep.assign(mesh.tets.size(), !all);
  std::vector<bool> on(mesh.points.size(), false);
  for (const Triangle& t : leftover.triangles)
    for (VertexId v : t.v) on[v.index()] = true;
  for (int l = 0; l < layers && !all; ++l) {
    std::vector<bool> next = on;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      if (!keep[t]) continue;
      const auto& T = mesh.tets[t];
      if (on[T[0].index()] || on[T[1].index()] || on[T[2].index()] || on[T[3].index()]) {
        keep[t] = false;
        for (VertexId v : T) next[v.index()] = true;
      }
    }
    on = std::move(next);
  }
  // Oriented faces: the leftover's and the taken tets' outward faces; opposite pairs cancel.
  std::unordered_map<FaceKey, std::pair<std::array<u32, 3>, int>, FaceKeyHash> faces;
  auto add = [&](const std::array<u32, 3>& f, int label) {
    int o;
    const FaceKey k = face_key(f, o);
    const auto it = faces.find(k);
    if (it == faces.end()) {
      faces.emplace(k, std::make_pair(f, label));
    } else {
      int o2;
      face_key(it->second.first, o2);
      if (o2 != o) faces.erase(it);  // an inner face of the grown region
    }
  };
  for (const Triangle& t : leftover.triangles) add({t.v[0].value, t.v[1].value, t.v[2].value}, t.label);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (keep[t]) continue;
    const auto& T = mesh.tets[t];
    for (const auto& l : kTetFaces) add({T[l[0]].value, T[l[1]].value, T[l[2]].value}, 0);
  }
  cavity.points = mesh.points;
  cavity.triangles.clear();
  for (const auto& [k, f] : faces)
    cavity.triangles.push_back({{VertexId(f.first[0]), VertexId(f.first[1]), VertexId(f.first[2])}, f.second});
  std::sort(cavity.triangles.begin(), cavity.triangles.end(), [](const Triangle& a, const Triangle& b) {
    return std::tie(a.v[0], a.v[1], a.v[2]) < std::tie(b.v[0], b.v[1], b.v[2]);
  });
}

}  // namespace

VolumeResult mesh_aft_delaunay(const TriangleSoup& surface, const AftOptions& aft,
                               const DelaunayMeshOptions& delaunay) {
  const auto t0 = std::chrono::steady_clock::now();
  VolumeResult r = mesh_aft(surface, aft);
  r.stats["delaunay_tets"] = 0;
  r.stats["delaunay_layers"] = 0;
  if (r.leftover.triangles.empty()) return r;
  // The Delaunay method on the leftover; where it cannot keep the cavity's surface (thin,
  // badly shaped cavities), on the cavity grown by layers of the AFT's tets around it.
  // A valid cavity mesh whose worst tet is below accept_quality is kept as a candidate while
  // up to quality_layers more layers are tried for a better one.
  std::string why;
  bool whole = false;
  VolumeResult best;
  double best_q = -1;
  int first_ok = -1;
  // Layer counts min_layers..max_layers, then the whole domain (the Delaunay method alone).
  constexpr int kWhole = 1 << 30;
  for (int step = delaunay.min_layers; step <= delaunay.max_layers + 1 && !whole; ++step) {
    const int layers = step > delaunay.max_layers ? kWhole : step;
    if (first_ok >= 0 && layers > first_ok + delaunay.quality_layers) break;
    std::vector<bool> keep;
    TriangleSoup cavity;
    grow_cavity(r.mesh, r.leftover, layers, keep, cavity);
    whole = std::find(keep.begin(), keep.end(), true) == keep.end();  // the last try
    VolumeResult d;
    try {
      d = mesh_delaunay(cavity, delaunay);
    } catch (const std::runtime_error& e) {
      why = e.what();
      continue;
    }
    if (!d.surface_kept) {
      why = "Steiner points left on the cavity's surface";
      continue;
    }
    const Certificate c = certify(d.mesh, cavity);
    if (!c.valid) {
      why = c.problems.empty() ? "invalid cavity mesh" : c.problems.front();
      continue;
    }
    // Merge: the AFT's kept tets, the fallback's tets, its new points after the AFT's.
    VolumeResult out;
    out.mesh.points = d.mesh.points;
    for (std::size_t t = 0; t < r.mesh.tets.size(); ++t)
      if (keep[t]) {
        out.mesh.tets.push_back(r.mesh.tets[t]);
        out.mesh.region.push_back(r.mesh.region[t]);
      }
    for (std::size_t t = 0; t < d.mesh.tets.size(); ++t) {
      out.mesh.tets.push_back(d.mesh.tets[t]);
      out.mesh.region.push_back(d.mesh.region[t]);
    }
    out.mesh.boundary = surface.triangles;  // the whole surface, kept
    out.surface_kept = true;
    out.stats = r.stats;
    for (const auto& [k, v] : d.stats) out.stats["delaunay_" + k] = v;
    out.stats["delaunay_tets"] = double(d.mesh.tets.size());
    out.stats["delaunay_layers"] = layers;
    out.stats["delaunay_cavity_faces"] = double(cavity.triangles.size());
    out.stats["tets"] = double(out.mesh.tets.size());
    const double q = quality_report(out.mesh).q_min;
    out.stats["q_min"] = q;
    if (first_ok < 0) first_ok = layers;
    if (q > best_q) best_q = q, best = std::move(out);
    if (best_q >= delaunay.accept_quality) break;
  }
  if (best_q >= -0.5) {
    best.stats["seconds"] = seconds_since(t0);
    return best;
  }
  throw std::runtime_error("aft+delaunay: the Delaunay fallback could not mesh the " +
                           std::to_string(r.leftover.triangles.size()) +
                           " leftover faces with their surface kept (" + why + ")");
}

}  // namespace tetfront
