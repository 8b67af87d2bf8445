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

}  // namespace tetfront::delaunay_detail
