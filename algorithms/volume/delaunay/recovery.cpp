#include "recovery.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include "tetfront/kernel/measures.hpp"
#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/mesh/tet_mesh.hpp"

namespace tetfront::delaunay_detail {

void Recovery::classify() {
  const auto& cells = dt_.cells();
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
      if (!in_cover(c, i, g)) {
        ++layered_faces_;  // counted from both cells, or from the one finite cell
        continue;
      }
      // A face of g's cover: a wall, its inner cell inside and its outer cell outside.
      surface_face.insert(face_key({v[l[0]], v[l[1]], v[l[2]]}));
      set(c, side_of(c, i, g) > 0 ? 1 : 2);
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
  const Delaunay3::CellFilter inside = [&](u32 x) { return label_[x] == 1; };
  // A circumcentre outside the domain's box lies in no inside cell, so its cavity would be
  // refused anyway; skip it before the walk. Flat cells put theirs at 1e15 and beyond, where
  // locating it and testing the cells on the way took most of the time (hinge.stl).
  Point3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (u32 c = 0; c < cells.size(); ++c) {
    if (!dt_.alive(c) || label_[c] != 1) continue;
    for (u32 v : cells[c].v) {
      const Point3& q = dt_.points()[v];
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
  }
  std::size_t added = 0;
  for (std::size_t i = 0; i < queue.size() && added < max_points; ++i) {
    throw_if_cancelled();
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
    if (!(x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z &&
          x.z <= hi.z))
      continue;  // also NaN and infinity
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

std::size_t Recovery::find_patches(const std::vector<Point3>& pts) {
  Point3 lo = pts.empty() ? Point3{} : pts[0], hi = lo;
  for (const Point3& p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double tol = 1e-12 * dist(lo, hi);
  std::size_t joined = 0;
  const auto root = [&](u32 f) {
    while (patch_[f] != f) f = patch_[f] = patch_[patch_[f]];
    return f;
  };
  const auto off_plane = [&](u32 f, const Point3& q) {
    const Point3 &a = pts[faces_[f][0]], &b = pts[faces_[f][1]], &c = pts[faces_[f][2]];
    const Point3 n = normal(a, b, c);
    const double nn = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(nn > 0)) return double(INFINITY);
    return std::fabs((q.x - a.x) * n.x + (q.y - a.y) * n.y + (q.z - a.z) * n.z) / nn;
  };
  for (u32 e = 0; e < edges_.size(); ++e) {
    const auto& ef = edge_faces_[e];
    if (ef.size() != 2) continue;
    const u32 f = ef[0], g = ef[1];
    const auto far = [&](u32 h) {
      for (u32 v : faces_[h])
        if (v != edges_[e][0] && v != edges_[e][1]) return v;
      return kNone;
    };
    const u32 x = far(f), y = far(g);
    if (x == kNone || y == kNone) continue;
    const Point3 nf = normal(pts[faces_[f][0]], pts[faces_[f][1]], pts[faces_[f][2]]),
                 ng = normal(pts[faces_[g][0]], pts[faces_[g][1]], pts[faces_[g][2]]);
    if (nf.x * ng.x + nf.y * ng.y + nf.z * ng.z <= 0) continue;
    if (!(off_plane(f, pts[y]) <= tol && off_plane(g, pts[x]) <= tol)) continue;
    if (root(f) != root(g)) patch_[root(f)] = root(g), ++joined;
  }
  for (u32 f = 0; f < faces_.size(); ++f) patch_[f] = root(f);
  return joined;
}

std::vector<Point3> Recovery::hole_points(u32 g, const std::vector<std::array<u32, 3>>& sub) const {
  const std::unordered_map<std::uint64_t, int> count = edge_counts(sub);
  const auto& P = dt_.points();
  const Point2 a2 = project(g, P[faces_[g][0]]), b2 = project(g, P[faces_[g][1]]), c2 = project(g, P[faces_[g][2]]);
  const auto cross = [](const Point2& p, const Point2& q, const Point2& r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const auto len = [](const Point2& p, const Point2& q) { return std::hypot(q.x - p.x, q.y - p.y); };
  const double total = cross(a2, b2, c2);
  const double lab = len(a2, b2), lbc = len(b2, c2), lca = len(c2, a2), lmax = std::max({lab, lbc, lca});
  const auto inside = [&](const Point3& q) {
    const Point2 x = project(g, q);
    const Sign s = axis_sign_[g];
    if (s == Sign::Zero || orient2d(a2, b2, x) != s || orient2d(b2, c2, x) != s || orient2d(c2, a2, x) != s)
      return false;
    // Not within rounding of an edge either: every barycentric coordinate at least 1e-6, and
    // at 1e-9 of g's longest edge from every edge's line (projected).
    const double ab = cross(a2, b2, x) / total, bc = cross(b2, c2, x) / total, ca = cross(c2, a2, x) / total;
    return std::min({ab, bc, ca}) >= 1e-6 && ab * std::fabs(total) / lab >= 1e-9 * lmax &&
           bc * std::fabs(total) / lbc >= 1e-9 * lmax && ca * std::fabs(total) / lca >= 1e-9 * lmax;
  };
  std::vector<Point3> out;
  for (int k = 0; k < 3; ++k) {
    const u32 e = face_edges_[g][k];
    const Point3 &A = P[edges_[e][0]], &B = P[edges_[e][1]];
    const Point3& O = P[faces_[g][(k + 2) % 3]];  // the vertex of g off edge k
    const auto& pts = edge_points_[e];
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const auto it = count.find(edge_key(pts[i].second, pts[i + 1].second));
      if (it != count.end() && it->second == 1) continue;
      const Point3 m = lerp(A, B, 0.5 * (pts[i].first + pts[i + 1].first));
      const double piece = dist(P[pts[i].second], P[pts[i + 1].second]), d = dist(m, O);
      if (!(d > 0)) continue;
      for (double alpha = std::min(0.5, 0.5 * piece / d); alpha > 1e-3 * piece / d; alpha *= 0.5) {
        const Point3 q = lerp(m, O, alpha);
        if (inside(q)) out.push_back(q);
      }
    }
  }
  // Edges inside g in one cover face (a hole beside) or in three or more (layers).
  std::vector<std::uint64_t> odd;
  for (const auto& [key, n] : count)
    if (n != 2) odd.push_back(key);
  std::sort(odd.begin(), odd.end());
  for (std::uint64_t key : odd) {
    const u32 x = static_cast<u32>(key >> 32), y = static_cast<u32>(key & 0xffffffffu);
    const Point3 q = lerp(P[x], P[y], 0.5);
    if (inside(q)) out.push_back(q);
  }
  for (std::uint64_t key : odd)
    for (const auto& f : sub) {
      const std::uint64_t k0 = edge_key(f[0], f[1]), k1 = edge_key(f[1], f[2]), k2 = edge_key(f[2], f[0]);
      if (k0 != key && k1 != key && k2 != key) continue;
      const Point3 q = centroid(P[f[0]], P[f[1]], P[f[2]]);
      if (inside(q)) out.push_back(q);
    }
  return out;
}

Recovery::EdgeSplit Recovery::in_plane_crossing(u32 g, const std::vector<u32>& start, const std::vector<u32>& list) const {
  const auto& P = dt_.points();
  const auto& cells = dt_.cells();
  const u32 p = patch_[g];
  EdgeSplit best{kNone, NAN, NAN};
  double best_gap = -1;
  for (u32 e : face_edges_[g]) {
    const auto& ef = edge_faces_[e];
    bool shared = false;
    for (u32 h : ef) shared |= h != g && patch_[h] == p;
    if (!shared) continue;
    const auto& pts = edge_points_[e];
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const u32 a = pts[i].second, b = pts[i + 1].second;
      const Point2 a2 = project(g, P[a]), b2 = project(g, P[b]);
      std::unordered_set<std::uint64_t> tried;
      for (u32 w : {a, b})
        for (u32 k = start[w]; k < start[w + 1]; ++k) {
          const auto& v = cells[list[k]].v;
          for (int x = 0; x < 4; ++x)
            for (int y = x + 1; y < 4; ++y) {
              const u32 vx = v[x], vy = v[y];
              if (vx == a || vx == b || vy == a || vy == b) continue;
              if (!on_patch(vx, p) || !on_patch(vy, p) || !tried.insert(edge_key(vx, vy)).second) continue;
              const Point2 x2 = project(g, P[vx]), y2 = project(g, P[vy]);
              const Sign s1 = orient2d(a2, b2, x2), s2 = orient2d(a2, b2, y2);
              if (s1 == Sign::Zero || s2 == Sign::Zero || s1 == s2) continue;
              const Sign s3 = orient2d(x2, y2, a2), s4 = orient2d(x2, y2, b2);
              if (s3 == Sign::Zero || s4 == Sign::Zero || s3 == s4) continue;
              // The crossing's parameter along ab (doubles), then along the input edge.
              const double d1 = (b2.x - a2.x) * (y2.y - x2.y) - (b2.y - a2.y) * (y2.x - x2.x);
              if (!(std::fabs(d1) > 0)) continue;
              const double u = ((x2.x - a2.x) * (y2.y - x2.y) - (x2.y - a2.y) * (y2.x - x2.x)) / d1;
              const double t0 = pts[i].first, t1 = pts[i + 1].first;
              const double t = t0 + std::clamp(u, 0.0, 1.0) * (t1 - t0);
              const double gap = std::min(t - t0, t1 - t);
              if (!(gap > 1e-6 * (t1 - t0))) continue;
              if (gap > best_gap && !at_an_end(e, t0, t1, t)) best_gap = gap, best = {e, t0, t};
            }
        }
    }
  }
  return best;
}

}  // namespace tetfront::delaunay_detail
