#include "conformity.hpp"
#include "placement.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "tetfront/kernel/cancel.hpp"
#include "tetfront/kernel/ear_clipping.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/volume/delaunay_mesh.hpp"

namespace tetfront::delaunay_detail {
namespace {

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
  /// a pass moves none; then, as the last resorts, each one's star is meshed afresh without it
  /// or it is collapsed onto a neighbour, and the passes go on while that helps.
  /// With floor > 0, the passes first move points only where their worst tet reaches floor,
  /// then a tenth of it and so on down to 1e-15, and only then anywhere valid: a point put
  /// next to the surface, with a flat tet, leaves its neighbours no room (joint.off: 5 points
  /// stayed on the surface, each in a star whose kernel had a depth of 1e-17; rotor_small.off:
  /// 4), so those with room go first. With floor > 0 there is a third last resort, too: the
  /// interior points around the point moved to make room (smooth_around). floor = 0 is the
  /// method as it was before both.
  std::size_t run(double floor) {
    std::vector<u32> todo;
    for (Kind k : {Kind::OnEdge, Kind::OnFace})
      for (u32 v = 0; v < r_.dt().points().size(); ++v)
        if (r_.kind(v) == k) todo.push_back(v);
    // Decade by decade: a point that fails one floor takes the next only after every other
    // point has had its chance at it. (Two floors, 1e-3 and 1e-7, left worst tets of 1e-19 on
    // oblong and 1e-18 on anchor: points put at once next to the surface; one per decade gives
    // 7e-9 and 3e-7, in the same time.) The last level, 0, is anywhere valid.
    std::vector<double> floors;
    for (double f = floor; f >= 1e-15; f *= 0.1) floors.push_back(f);
    floors.push_back(0);
    for (const double fl : floors) {
      floor_ = fl;
      failed_at_.clear();
      for (;;) {
        // A pass over the points still on the surface: those whose stars have not changed
        // since they last failed at this level are not tried again.
        std::vector<u32> failed;
        for (u32 v : todo) {
          if (!on_boundary(v)) continue;
          if (unchanged_since_failure(v) || !remove_from_boundary(v)) {
            failed_at_[v] = epoch_;
            failed.push_back(v);
          }
        }
        if (failed.empty()) return 0;
        const bool progress = failed.size() < todo.size();
        todo = std::move(failed);
        if (progress) continue;
        if (fl > 0) break;  // on to the next level
        // Anywhere valid, and no pass moves a point: the last resorts.
        std::vector<u32> still;
        last_resort_ = true;
        for (u32 v : todo)
          if (on_boundary(v) && !remove_from_boundary(v) && !collapse(v) &&
              !(floor > 0 && smooth_around(v) && remove_from_boundary(v)))
            still.push_back(v);
        last_resort_ = false;
        failed_at_.clear();
        if (still.size() == todo.size()) return still.size();
        todo = std::move(still);
      }
    }
    return todo.size();  // not reached: the last level returns
  }

  /// The last resort for a point whose star has no room: the interior points of its star and
  /// of their stars (two rings), each moved to the best worst quality of its own star (the same
  /// search), where that beats where it is. Points put next to the surface earlier make flat
  /// tets with v that no position of v alone mends. True when one moved. (One ring left 2, 8
  /// and 2 points on oblong, hinge and sh2 under the Delaunay method alone, two rings 0, 2 and
  /// 0; three rings, or three sweeps over the rings, did no better.)
  bool smooth_around(u32 v) {
    std::vector<u32> ring;
    auto add_ring = [&](u32 c) {
      for (u32 t : vertex_tets_[c])
        if (alive_[t])
          for (u32 u : tets_[t])
            if (u != v && kind(u) == Kind::Interior && std::find(ring.begin(), ring.end(), u) == ring.end())
              ring.push_back(u);
    };
    add_ring(v);
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) add_ring(ring[i]);
    bool any = false;
    for (u32 u : ring) {
      if (on_boundary(u)) continue;
      Wedge w;
      for (u32 t : vertex_tets_[u])
        if (alive_[t]) w.tets.push_back(t);
      auto worst_at = [&](const Point3& x) {
        double q = INFINITY;
        for (u32 t : w.tets) {
          std::array<Point3, 4> P;
          for (int i = 0; i < 4; ++i) P[i] = tets_[t][i] == u ? x : points_[tets_[t][i]];
          q = std::min(q, quality(P[0], P[1], P[2], P[3]));
        }
        return q;
      };
      Point3 x;
      if (!position(u, w, x) || !(worst_at(x) > worst_at(points_[u]))) continue;
      points_[u] = x;
      for (u32 t : w.tets) touch(tets_[t]);
      any = true;
    }
    if (any) ++smoothed_;
    return any;
  }

  /// Whether no tet on v has changed (or lost its shape) since v last failed.
  bool unchanged_since_failure(u32 v) const {
    const auto it = failed_at_.find(v);
    if (it == failed_at_.end()) return false;
    for (u32 t : vertex_tets_[v])
      if (alive_[t])
        for (u32 x : tets_[t])
          if (x < stamp_.size() && stamp_[x] > it->second) return false;
    return true;
  }
  void touch(const std::array<u32, 4>& t) {
    ++epoch_;
    for (u32 x : t) {
      if (x >= stamp_.size()) stamp_.resize(x + 1, 0);
      stamp_[x] = epoch_;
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
      const u32 g = input_face(f);
      m.boundary.push_back({{VertexId(f[0]), VertexId(f[1]), VertexId(f[2])}, g == kNone ? 0 : labels[g]});
    }
    return m;
  }

  std::size_t copies() const { return copy_of_.size(); }
  std::size_t collapsed() const { return collapsed_; }
  std::size_t remeshed() const { return remeshed_; }
  std::size_t smoothed() const { return smoothed_; }

  const ConformityFailures& failures() const { return fails_; }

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
    throw_if_cancelled();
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
        const u32 g = input_face(f);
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
      // Two triangulations at a floor, up to 32 only at the last level (anywhere valid): at a
      // floor the others placed 1,767 points of 111,685 on cheese, in 73% of its searches
      // (ending below the floor); one alone lost mpi.
      std::vector<std::size_t> pick(options.size(), 0);
      bool placed = false;
      const int max_tries = floor_ > 0 ? 2 : 32;
      for (int tries = 0; tries < max_tries && !placed; ++tries) {
        wedges[w].new_faces.clear();
        for (std::size_t f = 0; f < options.size(); ++f)
          for (const auto& t : options[f][pick[f]]) wedges[w].new_faces.push_back(t);
        placed = position(v, wedges[w], place[w]);
        std::size_t f = 0;
        while (f < pick.size() && ++pick[f] == options[f].size()) pick[f++] = 0;
        if (f == pick.size()) break;
      }
      if (!placed) {
        // No point of the star sees all of it: with one wedge, mesh the star afresh.
        if (last_resort_ && wedges.size() == 1) {
          wedges[0].new_faces.clear();
          for (const auto& option : options)
            for (const auto& t : option[0]) wedges[0].new_faces.push_back(t);
          if (remesh_star(v, wedges[0])) return true;
        }
        return fail(fails_.position);
      }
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
      for (u32 t : wedges[w].tets) touch(tets_[t]);
      if (!wedges[w].fan.empty()) mark_moved(id);
    }
    return true;
  }

  /// The input face a triangle lies on, or kNone (points remesh_star() adds and points moved
  /// off the surface lie on none).
  u32 input_face(const std::array<u32, 3>& f) const {
    const u32 n = static_cast<u32>(r_.dt().points().size());
    if (moved(f[0]) || moved(f[1]) || moved(f[2])) return kNone;
    const u32 a = base(f[0]), b = base(f[1]), c = base(f[2]);
    return a < n && b < n && c < n ? r_.face_of(a, b, c) : kNone;
  }

  /// Where a point lies (copies and the points remesh_star() adds included). A Steiner point
  /// moved off the surface is interior from then on, whatever the recovery recorded: a
  /// collapse onto it, or a fan through it, would put boundary faces off the surface.
  Kind kind(u32 u) const {
    if (moved(u)) return Kind::Interior;
    const u32 b = base(u);
    return b < r_.dt().points().size() ? r_.kind(b) : Kind::Interior;
  }
  bool moved(u32 u) const { return u < moved_.size() && moved_[u]; }
  void mark_moved(u32 u) {
    if (u >= moved_.size()) moved_.resize(u + 1, 0);
    moved_[u] = 1;
  }

  /// For a point of one wedge whose star has no kernel: the star, then the star grown by the
  /// tets across its link faces (up to twice), meshed afresh without v by the Delaunay method,
  /// bounded by the link faces and the fan re-triangulated. Kept when that keeps the cavity's
  /// surface, every tet is positive (exact) and their boundary is exactly the cavity's: then
  /// they fill the cavity. Interior points inside a grown cavity go; v is no longer used.
  bool remesh_star(u32 v, const Wedge& w) {
    // The Delaunay method meshes the star, nested once: not inside its own remeshing of a star.
    if (nesting_ > 0) return false;
    if (++remesh_tries_[v] > 2) return false;  // the passes after: mostly the same cavity again
    std::unordered_set<u32> cavity;
    std::unordered_map<FaceKey, std::array<u32, 3>, FaceKeyHash> shell;  // outward
    auto take = [&](u32 t) {
      cavity.insert(t);
      for (const auto& l : kTetFaces) {
        const auto& T = tets_[t];
        const std::array<u32, 3> f{T[l[0]], T[l[1]], T[l[2]]};
        if (!shell.erase(face_key(f))) shell.emplace(face_key(f), f);
      }
    };
    for (u32 t : w.tets) take(t);
    for (const auto& f : w.fan) shell.erase(face_key(f));
    for (int ring = 0; ring < 3; ++ring) {
      if (ring > 0) {
        std::vector<u32> across;
        for (const auto& [k, f] : shell) {
          if (boundary_.count(k)) continue;
          for (u32 t : vertex_tets_[f[0]])
            if (alive_[t] && !cavity.count(t) && std::count(tets_[t].begin(), tets_[t].end(), f[1]) &&
                std::count(tets_[t].begin(), tets_[t].end(), f[2]))
              across.push_back(t);
        }
        if (across.empty()) break;
        for (u32 t : across)
          if (!cavity.count(t)) take(t);
      }
      // Every vertex of the cavity but v and interior points must stay on its boundary.
      std::unordered_set<u32> on_shell;
      for (const auto& [k, f] : shell) on_shell.insert(f.begin(), f.end());
      for (const auto& f : w.new_faces) on_shell.insert(f.begin(), f.end());
      bool lost = false;
      for (u32 t : cavity)
        for (u32 y : tets_[t]) lost |= y != v && !on_shell.count(y) && kind(y) != Kind::Interior;
      if (lost) return false;
      // The cavity as a front on local points.
      Front front;
      std::unordered_map<u32, u32> local;
      std::vector<u32> global;
      auto id = [&](u32 x) {
        const auto [it, fresh] = local.try_emplace(x, static_cast<u32>(global.size()));
        if (fresh) {
          global.push_back(x);
          front.points.push_back(points_[x]);
        }
        return VertexId(it->second);
      };
      std::vector<std::array<u32, 3>> faces;
      for (const auto& [k, f] : shell) faces.push_back(f);
      for (const auto& f : w.new_faces) faces.push_back(f);
      std::sort(faces.begin(), faces.end());  // the same front, whatever the hash order
      // A cavity that touches itself along an edge is no surface for the method.
      std::unordered_map<std::uint64_t, int> edge_use;
      for (const auto& f : faces)
        for (int i = 0; i < 3; ++i) ++edge_use[edge_key(f[i], f[(i + 1) % 3])];
      bool manifold = true;
      for (const auto& [k, n] : edge_use) manifold &= n == 2;
      if (!manifold) continue;
      for (const auto& f : faces) front.triangles.push_back({{id(f[0]), id(f[1]), id(f[2])}, 0});
      // The Delaunay method itself, without refinement.
      VolumeResult r;
      ++nesting_;
      try {
        DelaunayMeshOptions o;
        o.refine_quality = 0;
        o.max_steiner = 5 * front.points.size() + 50;
        o.max_rounds = 30;
        r = mesh_delaunay(front, o);
      } catch (const std::exception&) {  // over its caps: the star stays as it is
        r = {};
        r.surface_kept = false;
      }
      --nesting_;
      if (!r.surface_kept) continue;
      if (!r.leftover.triangles.empty() || r.mesh.tets.empty()) continue;
      // Checks: positive tets whose boundary is exactly the front, each face once and outward
      // (the tets use the front's faces, not their flips).
      std::unordered_map<FaceKey, int, FaceKeyHash> front_side;
      for (const auto& t : front.triangles) {
        int o;
        const FaceKey k = face_key({t.v[0].value, t.v[1].value, t.v[2].value}, o);
        front_side[k] = o;
      }
      std::vector<Point3> P = r.mesh.points;
      std::unordered_map<FaceKey, int, FaceKeyHash> count, side;
      bool ok = true;
      for (const auto& T : r.mesh.tets) {
        ok &= orient3d(P[T[0].value], P[T[1].value], P[T[2].value], P[T[3].value]) == Sign::Positive;
        for (const auto& l : kTetFaces) {
          int o;
          const FaceKey k = face_key({T[l[0]].value, T[l[1]].value, T[l[2]].value}, o);
          ++count[k];
          side[k] = o;
        }
      }
      std::size_t ones = 0;
      for (const auto& [k, n] : count) {
        if (n == 1) {
          ++ones;
          const auto it = front_side.find(k);
          ok &= it != front_side.end() && it->second == side[k];
        } else {
          ok &= n == 2;
        }
      }
      for (const auto& [k, o] : front_side) {
        const auto it = count.find(k);
        ok &= it != count.end() && it->second == 1;
      }
      if (!ok || ones != front.triangles.size()) continue;
      // Commit: the cavity's tets go, the nested method's come (its new points are interior).
      for (u32 t : cavity) {
        alive_[t] = false;
        count_faces(tets_[t], -1);
      }
      for (const auto& f : w.fan) boundary_.erase(face_key(f));
      for (std::size_t i = front.points.size(); i < P.size(); ++i) {
        global.push_back(static_cast<u32>(points_.size()));
        points_.push_back(P[i]);
        vertex_tets_.emplace_back();
      }
      for (const auto& T : r.mesh.tets) {
        const u32 t = static_cast<u32>(tets_.size());
        tets_.push_back({global[T[0].value], global[T[1].value], global[T[2].value], global[T[3].value]});
        alive_.push_back(true);
        count_faces(tets_.back(), +1);
        for (u32 y : tets_.back()) vertex_tets_[y].push_back(t);
      }
      for (const auto& f : w.new_faces) boundary_[face_key(f)] = f;
      vertex_tets_[v].clear();
      ++remeshed_;
      return true;
    }
    return false;
  }

  /// Takes v off the surface by collapsing it onto a neighbour u that lies on every input face
  /// v lies on (so on v's edge for a point on an edge): the tets on both go, the others on v
  /// get u instead. Kept only if every changed tet stays positive (exact), no face gets more
  /// than two tets, no surface face gets covered, and every new boundary face lies on an
  /// input face. For points whose star has no kernel; v is no longer used.
  bool collapse(u32 v) {
    const u32 bv = base(v);
    const std::vector<u32> on = r_.faces_of(bv);
    if (on.empty()) return false;
    std::vector<u32> star;
    for (u32 t : vertex_tets_[v])
      if (alive_[t]) star.push_back(t);
    std::vector<std::pair<double, u32>> candidates;
    for (u32 t : star)
      for (u32 u : tets_[t]) {
        if (u == v || kind(u) == Kind::Interior) continue;
        bool all = true;
        for (u32 g : on) all &= r_.on_face(base(u), g);
        if (all) candidates.push_back({dist(points_[u], points_[v]), u});
      }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    auto has = [](const std::array<u32, 4>& T, u32 x) { return std::count(T.begin(), T.end(), x) > 0; };
    for (const auto& [d, u] : candidates) {
      std::vector<u32> gone, changed;
      std::vector<std::array<u32, 4>> renamed;
      bool ok = true;
      for (u32 t : star) {
        if (has(tets_[t], u)) {
          gone.push_back(t);
          continue;
        }
        std::array<u32, 4> T = tets_[t];
        for (u32& x : T)
          if (x == v) x = u;
        if (orient3d(points_[T[0]], points_[T[1]], points_[T[2]], points_[T[3]]) != Sign::Positive) {
          ok = false;
          break;
        }
        changed.push_back(t);
        renamed.push_back(T);
      }
      if (!ok) continue;
      // The face counts after, on the faces that change.
      std::unordered_map<FaceKey, int, FaceKeyHash> delta;
      std::unordered_map<FaceKey, std::array<u32, 3>, FaceKeyHash> oriented;
      for (u32 t : star)
        for (const auto& l : kTetFaces) --delta[face_key({tets_[t][l[0]], tets_[t][l[1]], tets_[t][l[2]]})];
      for (const auto& T : renamed)
        for (const auto& l : kTetFaces) {
          const std::array<u32, 3> f{T[l[0]], T[l[1]], T[l[2]]};
          ++delta[face_key(f)];
          oriented[face_key(f)] = f;
        }
      for (const auto& [k, dn] : delta) {
        if (dn == 0) continue;
        const auto it = face_count_.find(k);
        const int before = it == face_count_.end() ? 0 : it->second, after = before + dn;
        if (after > 2 || (before == 1 && after == 2)) {
          ok = false;
          break;
        }
        if (after == 1) {
          const auto o = oriented.find(k);
          if (o == oriented.end()) {  // an untouched tet's face would become boundary
            ok = false;
            break;
          }
          const auto& f = o->second;
          if (input_face(f) == kNone) {
            ok = false;
            break;
          }
        }
      }
      if (!ok) continue;
      // Commit.
      for (u32 t : star) {
        for (const auto& l : kTetFaces) boundary_.erase(face_key({tets_[t][l[0]], tets_[t][l[1]], tets_[t][l[2]]}));
        count_faces(tets_[t], -1);
      }
      for (u32 t : gone) alive_[t] = false;
      for (std::size_t i = 0; i < changed.size(); ++i) {
        tets_[changed[i]] = renamed[i];
        count_faces(renamed[i], +1);
        vertex_tets_[u].push_back(changed[i]);
      }
      for (const auto& T : renamed)
        for (const auto& l : kTetFaces) {
          const std::array<u32, 3> f{T[l[0]], T[l[1]], T[l[2]]};
          if (face_count_[face_key(f)] == 1) boundary_[face_key(f)] = f;
        }
      vertex_tets_[v].clear();
      ++collapsed_;
      return true;
    }
    return false;
  }

  void count_faces(const std::array<u32, 4>& t, int d) {
    if (d > 0) touch(t);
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
    // In the input face's projection plane (the recovery's).
    auto proj = [&](u32 x) { return r_.project(g, points_[x]); };
    const Sign sense = r_.projected_sense(g);
    if (sense == Sign::Zero) return false;
    auto turn = [&](u32 a, u32 b, u32 c) {
      const Sign s = orient2d(proj(a), proj(b), proj(c));
      return s == Sign::Zero ? 0 : s == sense ? 1 : -1;
    };
    // A fan of one sliver along the edge (the rounded point slightly off the edge's line): the
    // edge itself is what is left of it; the other face's polygon closes the tet on it.
    if (poly.size() == 2 && !next.count(poly.back())) {
      options.emplace_back();
      return true;
    }
    if (poly.size() < 3) return false;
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
  /// best worst quality (placement.hpp), at least floor_ when it is set.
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
    return best_position(points_, opp, points_[v], floor_, out);
  }

  const Recovery& r_;
  std::vector<Point3> points_;
  std::vector<std::array<u32, 4>> tets_;
  std::vector<bool> alive_;
  std::vector<std::vector<u32>> vertex_tets_;
  std::unordered_map<FaceKey, std::array<u32, 3>, FaceKeyHash> boundary_;
  std::unordered_map<FaceKey, int, FaceKeyHash> face_count_;  // faces of the tets
  std::unordered_map<u32, u32> copy_of_;
  ConformityFailures fails_;
  std::size_t collapsed_ = 0;  // points collapsed onto a neighbour
  std::size_t remeshed_ = 0;   // points whose (grown) star was meshed afresh
  std::size_t smoothed_ = 0;   // stars whose interior points were smoothed for a point
  std::vector<char> moved_;    // Steiner points (and copies) moved off the surface
  static thread_local int nesting_;  // remesh_star() inside remesh_star()
  std::unordered_map<u32, int> remesh_tries_;
  double floor_ = 0;
  std::uint64_t epoch_ = 0;
  std::vector<std::uint64_t> stamp_;               // per vertex: the last change of a tet on it
  std::unordered_map<u32, std::uint64_t> failed_at_;  // per point: when it last failed
  bool last_resort_ = false;  // run()'s passes after moving alone made no progress

  static bool fail(std::size_t& counter) {
    ++counter;
    return false;
  }
};

thread_local int Conformity::nesting_ = 0;

}  // namespace

Conformed conform(const Recovery& r, std::vector<std::array<u32, 4>> inside, const std::vector<int>& labels,
                  double floor) {
  Conformity c(r, std::move(inside));
  Conformed out;
  out.left = c.run(floor);
  out.mesh = c.mesh(labels);
  out.copies = c.copies();
  out.collapsed = c.collapsed();
  out.remeshed = c.remeshed();
  out.smoothed = c.smoothed();
  out.failures = c.failures();
  return out;
}

}  // namespace tetfront::delaunay_detail
