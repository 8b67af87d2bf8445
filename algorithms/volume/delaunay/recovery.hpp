// The Delaunay method's first two stages (delaunay_mesh.hpp has the whole method): the
// conforming Delaunay triangulation of a surface (geometry recovery, Algorithm 4), the inside
// and outside cells, and the refinement inside. Internal to algorithms/volume/delaunay/.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <tuple>
#include <vector>

#include "tetfront/kernel/construction.hpp"
#include "tetfront/kernel/cancel.hpp"
#include "tetfront/kernel/intersection.hpp"
#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/mesh/tet_mesh.hpp"
#include "tetfront/volume/delaunay.hpp"
#include "tetfront/volume/delaunay_mesh.hpp"

namespace tetfront::delaunay_detail {

using u32 = std::uint32_t;
constexpr u32 kNone = 0xffffffffu;

inline Point3 lerp(const Point3& a, const Point3& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
}

inline Point3 centroid(const Point3& a, const Point3& b, const Point3& c) {
  return {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
}

inline double dist(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

inline Point3 normal(const Point3& a, const Point3& b, const Point3& c) {
  const Point3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}

// Where a vertex of the recovery lies: an input vertex, a Steiner point on an input edge or on
// an input triangle.
enum class Kind : std::uint8_t { Input, OnEdge, OnFace, Interior };

// ---------------------------------------------------------------------------------------------
// Stage 1 and 2: the conforming Delaunay triangulation and the inside cells.

/// Thrown by Recovery::recover() when an input face has taken more Steiner points than
/// DelaunayMeshOptions::onto_edges_after: the recovery is to start again with face points
/// nearly on a subsegment put onto it (Recovery's onto_edges).
struct FacePointsOnEdges : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Recovery {
 public:
  /// onto_edges: face points nearly on a subsegment go onto it (onto_subsegment()), as after
  /// FacePointsOnEdges.
  Recovery(const std::vector<Point3>& pts, const std::vector<std::array<u32, 3>>& faces,
           const DelaunayMeshOptions& o, bool onto_edges = false, bool patches = false)
      : faces_(faces), dt_(pts) {
    for (u32 i = 0; i < pts.size(); ++i)
      if (dt_.input_vertex()[i] != i)
        throw std::invalid_argument("Delaunay method: surface vertices " +
                                    std::to_string(dt_.input_vertex()[i]) + " and " +
                                    std::to_string(i) + " have the same coordinates");
    max_steiner_ = o.max_steiner ? o.max_steiner : default_steiner_cap(pts.size());
    max_rounds_ = o.max_rounds;
    face_point_limit_ = o.onto_edges_after;
    max_hole_points_ = patches ? o.max_hole_points_in_patches : o.max_hole_points;
    onto_edges_ = onto_edges || o.onto_edges_after == 0;
    face_points_.assign(faces.size(), 0);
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
    axis_.resize(faces.size());
    axis_sign_.resize(faces.size());
    for (u32 f = 0; f < faces.size(); ++f) {
      const Point3 n = normal(pts[faces[f][0]], pts[faces[f][1]], pts[faces[f][2]]);
      const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
      axis_[f] = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
      axis_sign_[f] = orient2d(project(f, pts[faces[f][0]]), project(f, pts[faces[f][1]]),
                               project(f, pts[faces[f][2]]));
    }
    patch_.resize(faces.size());
    for (u32 f = 0; f < faces.size(); ++f) patch_[f] = f;
    if (patches) patches_ = find_patches(pts);
  }

  /// Geometry recovery: Steiner points until every input edge and face is a union of
  /// triangulation edges and faces.
  void recover() {
    for (int round = 0;; ++round, ++rounds_) {
      throw_if_cancelled();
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
  /// fn(g) for each input face g that vertex v lies on (faces_of() without the copy).
  template <class Fn>
  void for_each_face_of(u32 v, Fn&& fn) const {
    switch (kind_[v]) {
      case Kind::Input:
        for (u32 g : vertex_faces_[v]) fn(g);
        return;
      case Kind::OnEdge:
        for (u32 g : edge_faces_[owner_[v]]) fn(g);
        return;
      case Kind::OnFace: fn(owner_[v]); return;
      case Kind::Interior: return;
    }
  }
  /// The input faces a vertex lies on.
  std::vector<u32> faces_of(u32 v) const {
    std::vector<u32> out;
    for_each_face_of(v, [&](u32 g) { out.push_back(g); });
    return out;
  }
  /// The input face that the triangle xyz lies on, or kNone.
  u32 face_of(u32 x, u32 y, u32 z) const {
    for (u32 f : faces_of(x))
      if (on_face(y, f) && on_face(z, f)) return f;
    return kNone;
  }

  /// Whether every vertex of cell c lies on input face g (with patches: on g's patch): a flat
  /// cell between two layers of triangulation faces on g (Steiner points rounded off g's plane
  /// make them).
  bool flat_on(u32 c, u32 g) const {
    if (!dt_.finite(c)) return false;
    for (u32 w : dt_.cells()[c].v)
      if (patches_ ? !on_patch(w, patch_[g]) : !on_face(w, g)) return false;
    return true;
  }
  /// Whether vertex v lies on a face of patch p.
  bool on_patch(u32 v, u32 p) const {
    bool on = false;
    for_each_face_of(v, [&](u32 g) { on |= patch_[g] == p; });
    return on;
  }
  /// Patches: input faces joined across their edges where the two are coplanar to rounding
  /// (each one's far vertex within 1e-12 of the bounding box's diagonal of the other's plane,
  /// the normals the same way); returns the joins. Asked for where recovery face by face
  /// failed: on CAD planes off the axes a cell of points of a face and of its neighbour, all
  /// within rounding of the plane, is flat, but not on either face, so it was no layer, and two
  /// layers of a face's triangulation both counted in its cover (or a cell across the edge
  /// the two share hid the face's part there). Flat on the patch it is a layer; where a
  /// triangulation edge between patch points crosses a subsegment inside the patch, that
  /// subsegment is split there (in_plane_crossing()).
  std::size_t find_patches(const std::vector<Point3>& pts);
  /// p projected on input face g's dominant plane (the axis of g's largest normal component
  /// dropped), and g's orientation there (Zero for a face degenerate in it).
  Point2 project(u32 g, const Point3& p) const {
    return axis_[g] == 0 ? Point2{p.y, p.z} : axis_[g] == 1 ? Point2{p.z, p.x} : Point2{p.x, p.y};
  }
  Sign projected_sense(u32 g) const { return axis_sign_[g]; }
  /// For face i of cell c, lying on input face g: +1 when c is on g's inner side, -1 when on
  /// its outer side, 0 when the face is degenerate in g's projection. Exact: the face's
  /// orientation (outward from c) against g's, both projected on g's dominant plane.
  int side_of(u32 c, u32 i, u32 g) const {
    const auto& P = dt_.points();
    const auto& v = dt_.cells()[c].v;
    const auto& l = kTetFaces[i];
    const Sign s = orient2d(project(g, P[v[l[0]]]), project(g, P[v[l[1]]]), project(g, P[v[l[2]]]));
    if (s == Sign::Zero) return 0;
    return s == axis_sign_[g] ? 1 : -1;
  }
  /// Whether face i of cell c (on input face g) is part of g's cover: the faces on g whose
  /// inner cell is not flat on g. A layer of flat cells is thus left outside, its lower
  /// faces kept.
  bool in_cover(u32 c, u32 i, u32 g) const {
    const int s = side_of(c, i, g);
    if (s == 0 || on_one_edge(c, i)) return false;
    const u32 inner = s > 0 ? c : dt_.cells()[c].adj[i] >> 2;
    return !flat_on(inner, g);
  }

  /// Whether the three vertices of face i of cell c lie on one input edge: a needle along it,
  /// its points rounded off the line, part of no cover whatever its side.
  bool on_one_edge(u32 c, u32 i) const {
    const auto& v = dt_.cells()[c].v;
    const auto& l = kTetFaces[i];
    const u32 x[3] = {v[l[0]], v[l[1]], v[l[2]]};
    u32 e = kNone;
    for (u32 w : x)
      if (kind_[w] == Kind::OnEdge) e = owner_[w];
    if (e == kNone) return false;
    for (u32 w : x)
      if (kind_[w] == Kind::OnEdge ? owner_[w] != e
                                   : kind_[w] != Kind::Input || (w != edges_[e][0] && w != edges_[e][1]))
        return false;
    return true;
  }

  const Delaunay3& dt() const { return dt_; }
  Kind kind(u32 v) const { return kind_[v]; }
  u32 owner(u32 v) const { return owner_[v]; }
  std::size_t steiner_edges() const { return steiner_edges_; }
  std::size_t steiner_faces() const { return steiner_faces_; }
  /// Triangulation faces on input faces left out of their cover (the faces of flat cells'
  /// upper layers), counted once per cell side in classify().
  std::size_t layered_faces() const { return layered_faces_; }
  int rounds() const { return rounds_; }
  u32 max_face_points() const { return max_face_points_; }
  /// Face points put into holes of covers where the first choice was a vertex already.
  u32 hole_points() const { return hole_points_; }
  /// Joins of input faces into patches (faces coplanar to rounding; 0 unless asked for).
  std::size_t patch_joins() const { return patches_; }
  /// Whether face points nearly on a subsegment go onto it (see the constructor).
  bool onto_edges() const { return onto_edges_; }
  const std::vector<std::array<u32, 3>>& faces() const { return faces_; }

 private:
  /// A live cell on vertex a (kept up to date from the cells each insertion makes).
  u32 cell_of(u32 a) {
    if (vcell_.size() < dt_.points().size()) vcell_.resize(dt_.points().size(), kNone);
    u32 c = vcell_[a];
    const auto has = [&](u32 x) {
      const auto& v = dt_.cells()[x].v;
      return v[0] == a || v[1] == a || v[2] == a || v[3] == a;
    };
    if (c == kNone || !dt_.alive(c) || !has(c)) {
      c = dt_.locate(dt_.points()[a]);
      if (!has(c))  // cannot happen: a vertex lies in no cell's closure but its own
        throw std::logic_error("Delaunay method: vertex " + std::to_string(a) + " is in no cell");
      vcell_[a] = c;
    }
    return c;
  }
  void note_new_cells() {
    if (vcell_.size() < dt_.points().size()) vcell_.resize(dt_.points().size(), kNone);
    if (touched_.size() < dt_.points().size()) touched_.resize(dt_.points().size(), 1);
    if (face_touched_.size() < dt_.points().size()) face_touched_.resize(dt_.points().size(), 1);
    for (u32 n : dt_.new_cells())
      for (u32 x : dt_.cells()[n].v)
        if (x != Delaunay3::kInfinite) vcell_[x] = n, touched_[x] = 1, face_touched_[x] = 1;
  }
  /// Whether ab is a triangulation edge: a walk over the cells around a.
  bool has_edge(u32 a, u32 b) {
    const auto& cells = dt_.cells();
    star_.clear();
    star_.push_back(cell_of(a));
    for (std::size_t i = 0; i < star_.size(); ++i) {
      const auto& C = cells[star_[i]];
      for (int j = 0; j < 4; ++j) {
        if (C.v[j] == b) return true;
        if (C.v[j] == a) continue;
        const u32 n = C.adj[j] >> 2;  // across the face opposite v[j], which holds a
        if (std::find(star_.begin(), star_.end(), n) == star_.end()) star_.push_back(n);
      }
    }
    return false;
  }

  /// Inserts Steiner point p of kind k (on input edge or face `owner`); p must be new.
  u32 add_steiner(const Point3& p, Kind k, u32 owner) {
    u32 existing = kNone;
    const u32 v = try_add_steiner(p, k, owner, &existing);
    if (v == kNone)
      throw std::runtime_error("Delaunay method: a Steiner point fell on vertex " + std::to_string(existing) +
                               " (features below the coordinates' resolution)");
    return v;
  }
  /// add_steiner(), but kNone (the triangulation unchanged, the vertex at p in *existing) where
  /// p is a vertex already.
  u32 try_add_steiner(const Point3& p, Kind k, u32 owner, u32* existing = nullptr) {
    if (steiner_edges_ + steiner_faces_ >= max_steiner_)
      throw std::runtime_error("Delaunay method: geometry recovery needed more than " +
                               std::to_string(max_steiner_) + " Steiner points");
    const u32 before = static_cast<u32>(dt_.points().size());
    const u32 v = dt_.insert(p);
    if (v != before) {
      if (existing) *existing = v;
      return kNone;
    }
    kind_.push_back(k);
    owner_.push_back(owner);
    (k == Kind::OnEdge ? steiner_edges_ : steiner_faces_)++;
    note_new_cells();
    return v;
  }

  /// Points of input face g where its cover `sub` (the triangulation faces on g) has a hole:
  /// beside each subsegment of g in no cover face or in two, inward from its midpoint by about
  /// half its length (where the missing cover face would have its apex), then nearer; then the
  /// midpoints of the edges inside g in one cover face or in three or more, then the centroids
  /// of the cover faces on those. Only points strictly inside g (projected, exact) and not
  /// within rounding of its edges.
  std::vector<Point3> hole_points(u32 g, const std::vector<std::array<u32, 3>>& sub) const;

  /// Splits every subsegment missing from the triangulation; false when none is missing.
  bool split_missing_edges() {
    struct Split {
      u32 edge;
      double t;
    };
    std::vector<Split> splits;
    // An edge ab appears or disappears only with new cells on both a and b. A subsegment of two
    // vertices older than the last check was there then (else it was split), so unless both
    // its ends have been on a new cell since, it still is.
    if (touched_.size() < dt_.points().size()) touched_.resize(dt_.points().size(), 1);
    const u32 old = checked_points_;
    auto changed = [&](u32 a, u32 b) {
      return a >= old || b >= old || (touched_[a] && touched_[b]);
    };
    for (u32 e = 0; e < edges_.size(); ++e) {
      const auto& pts = edge_points_[e];
      const double len = dist(dt_.points()[edges_[e][0]], dt_.points()[edges_[e][1]]);
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const u32 a = pts[i].second, b = pts[i + 1].second;
        if (!changed(a, b) || has_edge(a, b)) continue;
        const double t0 = pts[i].first, t1 = pts[i + 1].first;
        // Where the point that keeps ab out of the triangulation is an input vertex or an
        // edge's point, the split may follow it (split_at); else the shells' rule.
        double t = NAN;
        const u32 w = encroacher(a, b);
        if (w != kNone)
          t = split_at(e, t0, t1, dt_.points()[w], meets(w, edges_[e][0]), meets(w, edges_[e][1]));
        if (std::isnan(t)) t = shell_split(t0, t1, len);
        splits.push_back({e, t});
      }
    }
    std::fill(touched_.begin(), touched_.end(), 0);
    checked_points_ = static_cast<u32>(dt_.points().size());
    for (const Split& s : splits) split_edge(s.edge, s.t);
    return !splits.empty();
  }

  /// Inserts the point at parameter t of input edge e.
  void split_edge(u32 e, double t) {
    const Point3 p = lerp(dt_.points()[edges_[e][0]], dt_.points()[edges_[e][1]], t);
    const u32 v = add_steiner(p, Kind::OnEdge, e);
    auto& pts = edge_points_[e];
    pts.insert(std::upper_bound(pts.begin(), pts.end(), std::make_pair(t, 0u),
                                [](const auto& a, const auto& b) { return a.first < b.first; }),
               {t, v});
  }

  /// The split of subsegment (t0, t1) of input edge e (of length len) by the rule of
  /// concentric shells: from an input vertex at a power of two, so that the splits of two edges
  /// meeting at a small angle at that vertex meet on common spheres; else at the midpoint.
  static double shell_split(double t0, double t1, double len) {
    const bool from0 = t0 == 0.0, from1 = t1 == 1.0;
    if (from0 == from1 || len <= 0) return 0.5 * (t0 + t1);
    const double l = (t1 - t0) * len;
    const double d = std::exp2(std::round(std::log2(0.5 * l)));
    return from0 ? t0 + d / len : t1 - d / len;
  }

  /// Whether the input features of vertex w (its faces, or its edge or face) have input vertex v.
  bool meets(u32 w, u32 v) const {
    switch (kind_[w]) {
      case Kind::Input:
        for (u32 g : vertex_faces_[w])
          if (faces_[g][0] == v || faces_[g][1] == v || faces_[g][2] == v) return true;
        return false;
      case Kind::OnEdge: return edges_[owner_[w]][0] == v || edges_[owner_[w]][1] == v;
      case Kind::OnFace: {
        const auto& f = faces_[owner_[w]];
        return f[0] == v || f[1] == v || f[2] == v;
      }
      case Kind::Interior: return false;
    }
    return false;
  }

  /// Where to split subsegment (t0, t1) of input edge e that point q encroaches, or NaN (then
  /// the shells' rule). m0, m1: whether q's features meet e's first or second vertex.
  /// - On features that meet e at one vertex (an edge at an angle to e there): at q's distance
  ///   from that vertex, so that the splits of both edges lie on common spheres about it, the
  ///   shells' rule carried on past the first split. Halved instead, two edges at a small angle
  ///   put each point in the way of the other edge's next subsegment (mpi_triang: 1000 rounds;
  ///   prisms over random angles, their caps fans of needles: the Steiner cap).
  /// - Else, for q nearly on e's line (within 1e-3 of the subsegment's length: a vertex nearly
  ///   on e), at q's projection. (With this at 0.25 of the length, and face points followed
  ///   too, cheese needed 129,091 edge points instead of 111,514, and refinement's retry.)
  /// Either way both points lie side by side, and neither is in the way of the other's
  /// subsegments.
  double split_at(u32 e, double t0, double t1, const Point3& q, bool m0, bool m1) const {
    const auto& P = dt_.points();
    const Point3 &A = P[edges_[e][0]], &B = P[edges_[e][1]];
    const double len = dist(A, B);
    if (!(len > 0)) return NAN;
    const double s = ((q.x - A.x) * (B.x - A.x) + (q.y - A.y) * (B.y - A.y) + (q.z - A.z) * (B.z - A.z)) / (len * len);
    if (m0 == m1 && dist(q, lerp(A, B, s)) >= 1e-3 * (t1 - t0) * len) return NAN;
    const double t = m0 == m1 ? s : m0 ? dist(q, A) / len : 1 - dist(q, B) / len;
    const double margin = 1e-6 * (t1 - t0);
    if (!(t > t0 + margin && t < t1 - margin)) return NAN;
    if (at_an_end(e, t0, t1, t)) return NAN;
    return t;
  }

  /// The input vertex or edge point of the cells around a or b that lies deepest in the ball
  /// on diameter ab (the largest angle awb), or kNone. Called right after has_edge(a, b) found
  /// no edge ab, so star_ holds the cells around a already. Points on faces are left to the shells' rule: a face point next to an edge at a
  /// small angle to the face would be followed on the edge, at its distance, by a point that
  /// makes the next face point as close again, a step of the gap further (1000 rounds in
  /// Recovery.NearlyCollinearEdgesAreSplitOnCommonSpheres).
  u32 encroacher(u32 a, u32 b) {
    const auto& P = dt_.points();
    u32 best = kNone;
    double best_cos = 0;
    auto scan = [&]() {
      for (u32 c : star_)
        for (u32 w : dt_.cells()[c].v) {
          if (w == a || w == b || w == Delaunay3::kInfinite || kind_[w] == Kind::OnFace) continue;
          const double cosine = angle_cos(P[a], P[w], P[b]);
          if (cosine < best_cos) best_cos = cosine, best = w;
        }
    };
    scan();          // the cells around a, from has_edge(a, b)
    has_edge(b, a);  // star_: the cells around b
    scan();
    return best;
  }
  /// The cosine of the angle at w in the triangle a w b (1 when degenerate).
  static double angle_cos(const Point3& a, const Point3& w, const Point3& b) {
    const double ux = a.x - w.x, uy = a.y - w.y, uz = a.z - w.z, vx = b.x - w.x, vy = b.y - w.y, vz = b.z - w.z;
    const double d = std::sqrt((ux * ux + uy * uy + uz * uz) * (vx * vx + vy * vy + vz * vz));
    return d > 0 ? (ux * vx + uy * vy + uz * vz) / d : 1;
  }

  /// For every input face not covered by triangulation faces, a Steiner point where a crossing
  /// triangulation edge meets it; false when every face is covered.
  bool split_uncovered_faces() {
    // Only the faces uncovered at the last check, or with a vertex on a new cell since, are
    // checked again: the triangulation faces among a face's points (and the cells on them)
    // change only with new cells on those points. (cheese: 91 rounds, in which the scan of
    // every face took half of the recovery's time.)
    const std::size_t nv = dt_.points().size();
    if (face_touched_.size() < nv) face_touched_.resize(nv, 1);
    covered_.resize(faces_.size(), 0);
    std::vector<std::uint8_t> dirty(faces_.size(), 0), on_dirty(nv, 0);
    for (u32 g = 0; g < faces_.size(); ++g) dirty[g] = !covered_[g];
    for (u32 v = 0; v < nv; ++v)
      if (face_touched_[v]) for_each_face_of(v, [&](u32 g) { dirty[g] = 1; });
    for (u32 v = 0; v < nv; ++v)
      for_each_face_of(v, [&](u32 g) { on_dirty[v] |= dirty[g]; });
    // The triangulation faces on each of those input faces.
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
        if (infinite || !on_dirty[f[0]] || !on_dirty[f[1]] || !on_dirty[f[2]]) continue;
        for_each_face_of(f[0], [&](u32 g) {
          if (dirty[g] && on_face(f[1], g) && on_face(f[2], g) && in_cover(c, i, g)) sub[g].push_back(f);
        });
      }
    }
    std::vector<u32> uncovered;
    for (u32 g = 0; g < faces_.size(); ++g) {
      if (dirty[g]) covered_[g] = covered(g, sub[g]);
      if (!covered_[g]) uncovered.push_back(g);
    }
    std::fill(face_touched_.begin(), face_touched_.end(), 0);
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
    std::vector<EdgeSplit> edge_splits;
    for (u32 g : uncovered) {
      Point3 p;
      const bool crossing = crossing_point(g, start, list, p);
      if (!crossing && patches_ > 0) {
        const EdgeSplit on = in_plane_crossing(g, start, list);
        if (on.edge != kNone) {
          edge_splits.push_back(on);
          continue;
        }
      }
      if (!crossing) {
        // No edge crosses g's interior (the rounding of earlier Steiner points can leave a face
        // uncovered that way): split it at its centroid.
        const auto& P = dt_.points();
        const Point3 &a = P[faces_[g][0]], &b = P[faces_[g][1]], &c = P[faces_[g][2]];
        p = centroid(a, b, c);
      }
      // A crossing nearly on one of g's subsegments goes onto that subsegment instead (see
      // onto_subsegment()). The centroid does not: there no edge crosses g, and the subsegment's
      // split may leave it so, the same centroid asked for again.
      if (crossing && onto_edges_) {
        const EdgeSplit on = onto_subsegment(g, p);
        if (on.edge != kNone) {
          edge_splits.push_back(on);
          continue;
        }
      }
      inserts.push_back(p);
      owners.push_back(g);
    }
    for (std::size_t i = 0; i < inserts.size(); ++i) {
      const u32 g = owners[i];
      if (try_add_steiner(inserts[i], Kind::OnFace, g) == kNone) {
        // The point (a crossing, or the centroid) is a vertex already: g was split there before
        // and is still uncovered (nearly coplanar neighbours: CAD planes off the axes, their
        // triangles coplanar only to rounding). A point in a hole of g's cover instead.
        bool added = false;
        if (hole_points_ < max_hole_points_)
          for (const Point3& q : hole_points(g, sub[g]))
            if (try_add_steiner(q, Kind::OnFace, g) != kNone) {
              added = true;
              ++hole_points_;
              break;
            }
        if (!added)
          throw std::runtime_error("Delaunay method: a Steiner point fell on a vertex of input face " +
                                   std::to_string(g) + " (features below the coordinates' resolution; " +
                                   std::to_string(hole_points_) + " points put into holes of covers)");
      }
      max_face_points_ = std::max(max_face_points_, ++face_points_[g]);
    }
    if (face_point_limit_ > 0 && max_face_points_ > face_point_limit_) {
      const std::string what = "an input face took more than " + std::to_string(face_point_limit_) + " Steiner points";
      // Put onto the edges, as many points on one face are a recovery that cycles the other
      // way (part.off's cavity: 1,215 points, the cap, in 1.7 s): given up.
      if (onto_edges_) throw std::runtime_error("Delaunay method: geometry recovery gave up (" + what + " both ways)");
      throw FacePointsOnEdges("Delaunay method: " + what);
    }
    // One split per subsegment (two faces on an edge may ask for it): the first along it.
    std::sort(edge_splits.begin(), edge_splits.end(), [](const EdgeSplit& a, const EdgeSplit& b) {
      return std::tie(a.edge, a.t0, a.t) < std::tie(b.edge, b.t0, b.t);
    });
    for (std::size_t i = 0; i < edge_splits.size(); ++i) {
      const EdgeSplit& s = edge_splits[i];
      if (i > 0 && edge_splits[i - 1].edge == s.edge && edge_splits[i - 1].t0 == s.t0) continue;
      split_edge(s.edge, s.t);
    }
    return true;
  }

  /// Where a Steiner point p for input face g lies nearly on one of g's subsegments (within
  /// 1e-3 of its length of its line, and inside the ball on its diameter): that edge and p's
  /// projection on it, else edge kNone. On a thin face, whose points all lie next to its long
  /// edge, a face point there puts the edge's subsegment out of the triangulation, that split
  /// puts an edge across the face again right beside it, and so on: mpi.off's whole domain ran
  /// 1000 rounds of one or two points each, converging on one spot of an edge. Put on the edge,
  /// the point splits the subsegment where the crossing was.
  struct EdgeSplit {
    u32 edge;
    double t0, t;  // the subsegment's start on the edge, the split's
  };
  /// A triangulation edge between points of g's patch that crosses one of g's subsegments
  /// shared with the patch (projected on g's plane, exact): that subsegment's split at the
  /// crossing, else edge kNone.
  EdgeSplit in_plane_crossing(u32 g, const std::vector<u32>& start, const std::vector<u32>& list) const;

  EdgeSplit onto_subsegment(u32 g, const Point3& p) const {
    const auto& P = dt_.points();
    for (u32 e : face_edges_[g]) {
      const auto& pts = edge_points_[e];
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        if (!(angle_cos(P[pts[i].second], p, P[pts[i + 1].second]) < 0)) continue;
        const double t = split_at(e, pts[i].first, pts[i + 1].first, p, true, true);
        if (!std::isnan(t)) return {e, pts[i].first, t};
      }
    }
    return {kNone, NAN, NAN};
  }

  /// For each edge of the triangles `sub` (edge_key), how many of them hold it.
  static std::unordered_map<std::uint64_t, int> edge_counts(const std::vector<std::array<u32, 3>>& sub) {
    std::unordered_map<std::uint64_t, int> count;
    for (const auto& f : sub)
      for (int i = 0; i < 3; ++i) ++count[edge_key(f[i], f[(i + 1) % 3])];
    return count;
  }
  /// Whether the point at parameter t of input edge e is, in doubles, the point at t0 or t1.
  bool at_an_end(u32 e, double t0, double t1, double t) const {
    const Point3 &A = dt_.points()[edges_[e][0]], &B = dt_.points()[edges_[e][1]];
    const Point3 p = lerp(A, B, t);
    return p == lerp(A, B, t0) || p == lerp(A, B, t1);
  }

  /// The faces on g make a disk bounded by g's subsegments: each subsegment in one of them,
  /// every other edge in two.
  bool covered(u32 g, const std::vector<std::array<u32, 3>>& sub) const {
    if (sub.empty()) return false;
    const std::unordered_map<std::uint64_t, int> count = edge_counts(sub);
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
  std::size_t max_steiner_ = 0, steiner_edges_ = 0, steiner_faces_ = 0, layered_faces_ = 0;
  int max_rounds_ = 0, rounds_ = 0;
  u32 face_point_limit_ = 0;  // face points on one input face before giving up this way
  bool onto_edges_ = false;
  std::vector<Kind> kind_;
  std::vector<u32> owner_;
  std::vector<std::uint8_t> label_;  // per cell: 1 inside, 2 outside
  std::vector<std::vector<u32>> vertex_faces_;
  std::vector<std::array<u32, 2>> edges_;
  std::vector<std::vector<u32>> edge_faces_;
  std::vector<std::vector<std::pair<double, u32>>> edge_points_;  // (t, vertex), sorted by t
  std::vector<std::array<u32, 3>> face_edges_;
  std::vector<u32> vcell_;  // per vertex: a live cell on it, or a stale hint
  std::vector<u32> star_;   // has_edge()'s scratch
  std::vector<std::uint8_t> touched_;  // per vertex: on a new cell since the last edge check
  u32 checked_points_ = 0;             // the vertices at the last edge check
  std::vector<std::uint8_t> face_touched_;  // per vertex: on a new cell since the last face check
  std::vector<std::uint8_t> covered_;       // per input face: covered at the last face check
  std::vector<u32> face_points_;            // per input face: the Steiner points put on it
  u32 max_face_points_ = 0;
  u32 max_hole_points_ = 0, hole_points_ = 0;  // points put into holes of covers: cap, count
  std::size_t patches_ = 0;  // joins of faces into patches (0: every face its own)
  std::vector<u32> patch_;  // per input face: its patch (find_patches), a face's id
  std::vector<std::uint8_t> axis_;  // per input face: the coordinate dropped in projections
  std::vector<Sign> axis_sign_;      // and the face's orientation in that projection
};

}  // namespace tetfront::delaunay_detail
