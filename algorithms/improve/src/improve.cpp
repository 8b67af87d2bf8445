#include "tetfront/improve/improve.hpp"
#include "tetfront/improve/pattern_search.hpp"
#include "tetfront/improve/search_face.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "tetfront/kernel/measures.hpp"
#include "tetfront/kernel/cancel.hpp"
#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/face_key.hpp"

namespace tetfront {
namespace {

using u32 = std::uint32_t;
constexpr u32 kNone = 0xffffffffu;
constexpr double kWorst = -std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxRing = 10;  // edge removal for up to this many tets around the edge

using Tet = std::array<u32, 4>;

class Improver {
 public:
  Improver(TetMesh& m, const ImproveOptions& o) : m_(m), o_(o), P_(m.points) {
    vt_.resize(P_.size());
    stamp_.assign(P_.size(), 0);
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
      const auto& x = m.tets[t];
      add({x[0].value, x[1].value, x[2].value, x[3].value}, m.region.empty() ? 0 : m.region[t]);
    }
    fixed_.assign(P_.size(), 0);
    for (const auto& [k, s] : faces_)
      if (s[1] == kNone) {
        boundary_.insert(k);
        for (u32 v : k.v) fixed_[v] = 1;
      }
  }

  ImproveStats run() {
    ImproveStats st;
    st.q_before = q_min();
    passes(o_.target, o_.max_passes, true, st.passes, st);
    // Then the worst tets alone: most of a pass's work is on tets between the two targets,
    // which do not decide q_min.
    if (o_.focus_target > 0 && o_.focus_passes > 0)
      passes(std::min(o_.focus_target, o_.target), o_.focus_passes, false, st.focus_passes, st);
    return finish(st);
  }

 private:
  /// Passes over the tets below `target`, worst first, until one changes nothing.
  void passes(double target, int max_passes, bool first, int& count, ImproveStats& st) {
    std::vector<std::pair<double, u32>> bad;
    for (int pass = 0; pass < max_passes; ++pass) {
      bad.clear();
      for (u32 t = 0; t < T_.size(); ++t)
        if (alive_[t] && q_[t] < target) bad.push_back({q_[t], t});
      std::sort(bad.begin(), bad.end());
      if (first && pass == 0) st.bad_before = bad.size();
      std::size_t changed = 0;
      for (const auto& [q, t] : bad) {
        throw_if_cancelled();
        if (!alive_[t] || !(q_[t] < target)) continue;
        // A tet tried before, with nothing on its vertices changed since, fails again.
        const Tet& x = T_[t];
        if (tried_[t] && std::max({stamp_[x[0]], stamp_[x[1]], stamp_[x[2]], stamp_[x[3]]}) < tried_[t])
          continue;
        ++epoch_;
        ++st.attempts;
        if (improve(t, st)) {
          ++changed;
          ++epoch_;
        } else {
          tried_[t] = epoch_;
        }
      }
      ++count;
      if (changed == 0) break;
    }
  }

  ImproveStats& finish(ImproveStats& st) {
    // Back into the mesh: the live tets in the order they were made.
    m_.tets.clear();
    m_.region.clear();
    for (u32 t = 0; t < T_.size(); ++t)
      if (alive_[t]) {
        m_.tets.push_back({VertexId(T_[t][0]), VertexId(T_[t][1]), VertexId(T_[t][2]), VertexId(T_[t][3])});
        m_.region.push_back(region_[t]);
      }
    st.q_after = q_min();
    return st;
  }

  double q_min() const {
    double q = std::numeric_limits<double>::infinity();
    for (u32 t = 0; t < T_.size(); ++t)
      if (alive_[t]) q = std::min(q, q_[t]);
    return T_.empty() ? 0 : q;
  }
  double quality_of(const Tet& t) const { return quality(P_[t[0]], P_[t[1]], P_[t[2]], P_[t[3]]); }
  bool positive(const Tet& t) const {
    return orient3d(P_[t[0]], P_[t[1]], P_[t[2]], P_[t[3]]) == Sign::Positive;
  }
  static FaceKey key(const Tet& t, int i) {
    const auto& l = kTetFaces[i];
    return face_key({t[l[0]], t[l[1]], t[l[2]]});
  }

  u32 add(const Tet& t, int region) {
    const u32 id = static_cast<u32>(T_.size());
    T_.push_back(t);
    tried_.push_back(0);
    insert_tried_.push_back(0);
    for (u32 v : t) stamp_[v] = epoch_;
    region_.push_back(region);
    alive_.push_back(1);
    q_.push_back(quality_of(t));
    for (int i = 0; i < 4; ++i) {
      auto& s = faces_.try_emplace(key(t, i), std::array<u32, 2>{kNone, kNone}).first->second;
      if (s[0] == kNone) s[0] = id;
      else if (s[1] == kNone) s[1] = id;
      else
        throw std::invalid_argument("improve_mesh: a face of tet " + std::to_string(id) +
                                    " is shared by three or more tets");
      vt_[t[i]].push_back(id);
    }
    return id;
  }
  void kill(u32 id) {
    alive_[id] = 0;
    for (u32 v : T_[id]) stamp_[v] = epoch_;
    for (int i = 0; i < 4; ++i) {
      const auto it = faces_.find(key(T_[id], i));
      auto& s = it->second;
      if (s[0] == id) s[0] = s[1];
      s[1] = kNone;
      if (s[0] == kNone) faces_.erase(it);
    }
  }
  /// The live tets on v (the list compacted on the way).
  const std::vector<u32>& star(u32 v) {
    auto& s = vt_[v];
    s.erase(std::remove_if(s.begin(), s.end(), [&](u32 t) { return !alive_[t]; }), s.end());
    return s;
  }
  bool has_face(u32 a, u32 b, u32 c) const { return faces_.count(face_key({a, b, c})) > 0; }

  bool improve(u32 t, ImproveStats& st) {
    const Tet x = T_[t];
    // Collapse first (on the tets below collapse_first). A vertex that smoothing or a flip
    // could help a little each pass would keep its place, and the inner points in a sharp
    // wedge next to the surface cap q_min (hand: 5e-6 with smoothing first, 1.8e-3 with
    // collapse first; on the corpus, q_min >= 1e-4 on 78 models of 84, against 70).
    // (A failed operation changes nothing, so t is alive at each step.)
    auto collapse_one = [&] {
      for (u32 v : x)
        if (!fixed_[v] && collapse(v)) {
          ++st.collapsed;
          return true;
        }
      return false;
    };
    const bool collapse_first = q_[t] < o_.collapse_first;
    if (o_.collapse && collapse_first && collapse_one()) return true;
    if (o_.flips) {
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          if (remove_edge(x[i], x[j], st)) return true;
      for (int i = 0; i < 4; ++i)
        if (flip23(t, i)) {
          ++st.flips23;
          return true;
        }
    }
    if (o_.smooth)
      for (u32 v : x)
        if (!fixed_[v] && smooth(v)) {
          ++st.smoothed;
          return true;
        }
    if (o_.collapse && !collapse_first && collapse_one()) return true;
    // Insertion is tried once per tet: it rarely succeeds and costs two searches.
    if (o_.insert && !insert_tried_[t] && (insert_tried_[t] = 1, insert_point(t, st))) {
      ++st.inserted;
      return true;
    }
    return false;
  }

  /// Removes inner vertex v by collapsing it onto the neighbour w where the worst of the new
  /// tets is best: the tets on edge vw go, the others on v get w instead. Only when every new
  /// tet is positive, the faces still match (two tets each, the boundary's one) and the worst
  /// new tet beats the worst of v's star.
  bool collapse(u32 v) {
    const std::vector<u32> tets = star(v);
    double old = INFINITY;
    std::vector<u32> nbrs;
    for (u32 t : tets) {
      old = std::min(old, q_[t]);
      for (u32 w : T_[t])
        if (w != v && std::find(nbrs.begin(), nbrs.end(), w) == nbrs.end()) nbrs.push_back(w);
    }
    std::sort(nbrs.begin(), nbrs.end());
    std::vector<Tet> nt, best;  // the tets made by the collapse onto w, and by the best one
    std::vector<int> regions, best_regions;
    // The first neighbour with the best worst tet, all positive, whose tets fit the mesh: the
    // fit (a hash table of the new faces) is checked on the winner alone; one that does not
    // fit is left out and the scan made again (the same choice as checking each in turn).
    std::vector<u32> unfit;
    for (;;) {
      double best_q = old;
      u32 best_w = kNone;
      for (u32 w : nbrs) {
        if (std::find(unfit.begin(), unfit.end(), w) != unfit.end()) continue;
        nt.clear();
        regions.clear();
        double q = INFINITY;
        for (u32 t : tets) {
          Tet x = T_[t];
          if (x[0] == w || x[1] == w || x[2] == w || x[3] == w) continue;
          for (u32& y : x)
            if (y == v) y = w;
          q = std::min(q, quality_of(x));
          if (!(q > best_q)) break;
          nt.push_back(x);
          regions.push_back(region_[t]);
        }
        if (!(q > best_q)) continue;
        bool ok = true;
        for (const Tet& x : nt) ok = ok && positive(x);
        if (ok) best_q = q, best_w = w, best.swap(nt), best_regions.swap(regions);
      }
      if (best_w == kNone) return false;
      if (faces_match(tets, best)) break;
      unfit.push_back(best_w);
    }
    for (u32 t : tets) kill(t);
    for (std::size_t i = 0; i < best.size(); ++i) add(best[i], best_regions[i]);
    return true;
  }
  /// Whether replacing the tets `gone` by `made` leaves every face on two tets but the
  /// boundary's, which stay on one.
  bool faces_match(const std::vector<u32>& gone, const std::vector<Tet>& made) const {
    std::unordered_map<FaceKey, int, FaceKeyHash> count;  // tets on the face after the change
    auto outside = [&](const FaceKey& k) {
      const auto it = faces_.find(k);
      if (it == faces_.end()) return 0;
      int n = 0;
      for (u32 t : it->second)
        if (t != kNone && std::find(gone.begin(), gone.end(), t) == gone.end()) ++n;
      return n;
    };
    for (const Tet& x : made)
      for (int i = 0; i < 4; ++i) {
        const FaceKey k = key(x, i);
        const auto [it, fresh] = count.try_emplace(k, 0);
        if (fresh) it->second = outside(k);
        ++it->second;
      }
    for (const auto& [k, n] : count)
      if (n > 2 || (n == 1 && !boundary_face(k))) return false;
    // The boundary faces of the tets that go must be faces of the ones made.
    for (u32 t : gone)
      for (int i = 0; i < 4; ++i) {
        const FaceKey k = key(T_[t], i);
        if (boundary_face(k) && !count.count(k)) return false;
      }
    return true;
  }
  bool boundary_face(const FaceKey& k) const { return boundary_.count(k) > 0; }

  /// Vertex insertion: the tets of t's neighbourhood (t and the tets across its inner faces,
  /// then one layer more) replaced by the cones from a new point to the neighbourhood's
  /// boundary, the point placed where the worst of them is best.
  bool insert_point(u32 t, ImproveStats& st) {
    std::vector<u32> C{t};
    for (int layer = 0; layer < 2; ++layer) {
      const std::size_t n = C.size();
      for (std::size_t k = 0; k < n; ++k)
        for (int i = 0; i < 4; ++i) {
          const u32 u = across(C[k], i);
          if (u != kNone && region_[u] == region_[t] && std::find(C.begin(), C.end(), u) == C.end())
            C.push_back(u);
        }
      if (try_insert(C)) return true;
    }
    for (int i = 0; i < 4; ++i)
      if (across(t, i) == kNone && insert_above(t, i)) {
        ++st.inserted_above;
        return true;
      }
    return false;
  }
  /// Vertex insertion above boundary face i of t. A tet on a boundary face is capped by the
  /// face's shape, and a flat face's best apex is far from it (triceratops: 3.7e-6 at a height
  /// of 0.17, where t's apex sat at 0.0074, held there by its other tets). The new point goes
  /// from t's apex towards that best place (all the way, then half, ... 1/16 of it, where the
  /// domain is thin), the cavity is the tets it must see all faces of (grown from t across those
  /// it does not see, within its region, up to 64 tets), and the cavity's inner vertices go.
  /// The first place that beats the cavity's worst tet is taken.
  bool insert_above(u32 t, int i) {
    const Tet& x = T_[t];
    const auto& l = kTetFaces[i];
    const std::vector<std::array<u32, 3>> face{{x[l[0]], x[l[2]], x[l[1]]}};
    const Point3 apex = P_[x[i]];
    double step = INFINITY;
    for (u32 v : face[0]) step = std::min(step, search_dist(P_[v], apex));
    Point3 best;
    search(face, apex, step * 0.5, best);
    std::vector<u32> C;
    std::vector<std::array<u32, 3>> opp;
    for (const double s : {1.0, 0.5, 0.25, 0.125, 0.0625}) {
      const Point3 x0{apex.x + s * (best.x - apex.x), apex.y + s * (best.y - apex.y),
                      apex.z + s * (best.z - apex.z)};
      if (visible_cavity(t, x0, C, opp) && insert_in(C, opp, x0)) return true;
    }
    return false;
  }
  /// The tets from t on whose faces x0 sees all (C), grown across the faces it does not see,
  /// and those faces (opp, oriented so that (f, x0) is positive); false where the growth
  /// meets the boundary, another region or 64 tets.
  bool visible_cavity(u32 t, const Point3& x0, std::vector<u32>& C,
                      std::vector<std::array<u32, 3>>& opp) const {
    C.assign(1, t);
    for (bool grown = true; grown;) {
      grown = false;
      opp.clear();
      for (std::size_t k = 0; k < C.size(); ++k) {
        const Tet& y = T_[C[k]];
        for (int j = 0; j < 4; ++j) {
          const u32 u = across(C[k], j);
          if (u != kNone && std::find(C.begin(), C.end(), u) != C.end()) continue;
          const auto& m = kTetFaces[j];
          const std::array<u32, 3> f{y[m[0]], y[m[2]], y[m[1]]};
          if (orient3d(P_[f[0]], P_[f[1]], P_[f[2]], x0) == Sign::Positive) {
            opp.push_back(f);
            continue;
          }
          if (u == kNone || region_[u] != region_[t] || C.size() == 64) return false;
          C.push_back(u);
          grown = true;
        }
      }
    }
    return true;
  }
  u32 across(u32 t, int i) const {
    const auto& s = faces_.find(key(T_[t], i))->second;
    return s[0] == t ? s[1] : s[0];
  }
  bool try_insert(const std::vector<u32>& C) {
    std::vector<std::array<u32, 3>> opp;  // the cavity's faces: (f0, f1, f2, p) positive inside
    Point3 c{0, 0, 0};
    for (u32 t : C) {
      const Tet& x = T_[t];
      for (int i = 0; i < 4; ++i) {
        const u32 u = across(t, i);
        if (u != kNone && std::find(C.begin(), C.end(), u) != C.end()) continue;
        const auto& l = kTetFaces[i];
        opp.push_back({x[l[0]], x[l[2]], x[l[1]]});
      }
      for (u32 v : x) c = {c.x + P_[v].x, c.y + P_[v].y, c.z + P_[v].z};
    }
    const double w = 1.0 / (4.0 * C.size());
    return insert_in(C, opp, {c.x * w, c.y * w, c.z * w});
  }

  /// The tets C replaced by the cones from a new inner point to their boundary's faces opp
  /// (each (f, p) positive for p inside), the point placed by the search from `start`, when the
  /// worst new tet beats the worst of C and every new tet is positive.
  bool insert_in(const std::vector<u32>& C, const std::vector<std::array<u32, 3>>& opp,
                 const Point3& start) {
    double old = INFINITY;
    for (u32 t : C) old = std::min(old, q_[t]);
    double step = INFINITY;
    for (const auto& f : opp)
      for (u32 v : f) step = std::min(step, search_dist(P_[v], start));
    Point3 x;
    if (!(search(opp, start, step * 0.5, x) > old) || !sees_all(opp, x)) return false;
    const u32 p = static_cast<u32>(P_.size());
    P_.push_back(x);
    vt_.emplace_back();
    fixed_.push_back(0);
    stamp_.push_back(epoch_);
    const int r = region_[C[0]];
    for (u32 t : C) kill(t);
    for (const auto& f : opp) add({f[0], f[1], f[2], p}, r);
    return true;
  }
  /// Whether every tet (f, y) over the faces f is positive (exact).
  bool sees_all(const std::vector<std::array<u32, 3>>& opp, const Point3& y) const {
    for (const auto& f : opp)
      if (orient3d(P_[f[0]], P_[f[1]], P_[f[2]], y) != Sign::Positive) return false;
    return true;
  }

  /// The 2-3 flip of face i of tet t: the face's two tets replaced by three around the edge
  /// joining their apexes, when that edge crosses the face's interior.
  bool flip23(u32 t, int i) {
    const Tet x = T_[t];
    const auto& l = kTetFaces[i];
    const u32 a = x[l[0]], b = x[l[1]], c = x[l[2]], d = x[i];
    const auto it = faces_.find(face_key({a, b, c}));
    const u32 u = it->second[0] == t ? it->second[1] : it->second[0];
    if (u == kNone || region_[u] != region_[t]) return false;
    u32 e = kNone;
    for (u32 w : T_[u])
      if (w != a && w != b && w != c) e = w;
    const double old = std::min(q_[t], q_[u]);
    std::array<Tet, 3> nt{{{a, b, d, e}, {b, c, d, e}, {c, a, d, e}}};
    // de crosses abc's interior iff (x, y, d, e) has one sign for the three edges xy of abc.
    Sign s0 = Sign::Zero;
    double worst = INFINITY;
    for (auto& n : nt) {
      const Sign s = orient3d(P_[n[0]], P_[n[1]], P_[n[2]], P_[n[3]]);
      if (s == Sign::Zero || (s0 != Sign::Zero && s != s0)) return false;
      s0 = s;
      if (s == Sign::Negative) std::swap(n[0], n[1]);
      worst = std::min(worst, quality_of(n));
      if (!(worst > old)) return false;
    }
    if (has_face(d, e, a) || has_face(d, e, b) || has_face(d, e, c)) return false;
    const int r = region_[t];
    kill(t);
    kill(u);
    for (const auto& n : nt) add(n, r);
    return true;
  }

  /// Edge removal: the n tets around inner edge ab (3 <= n <= kMaxRing) replaced by 2n - 4, two on
  /// each triangle of the ring's best triangulation (the worst new tet maximised).
  bool remove_edge(u32 a, u32 b, ImproveStats& st) {
    std::array<u32, kMaxRing> around{}, xs{}, ys{};
    std::size_t n = 0;
    for (u32 t : star(a)) {
      const Tet& x = T_[t];
      if (x[0] != b && x[1] != b && x[2] != b && x[3] != b) continue;
      if (n == kMaxRing) return false;
      // (a, b, p, q) as an even permutation of the tet: then it has the tet's orientation.
      int pa = 0, pb = 0;
      while (x[pa] != a) ++pa;
      while (x[pb] != b) ++pb;
      std::array<int, 4> perm{pa, pb, -1, -1};
      int k = 2;
      for (int i = 0; i < 4; ++i)
        if (i != pa && i != pb) perm[k++] = i;
      int inversions = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) inversions += perm[i] > perm[j];
      u32 p = x[perm[2]], q = x[perm[3]];
      if (inversions % 2) std::swap(p, q);
      around[n] = t, xs[n] = p, ys[n] = q;
      ++n;
    }
    if (n < 3) return false;
    // The ring r[0..n-1]: tet (a, b, r[i], r[i+1]) for each i, closed.
    std::array<u32, kMaxRing> r{};
    r[0] = xs[0];
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t j = 0;
      while (j < n && xs[j] != r[i]) ++j;
      if (j == n) return false;  // an open ring: ab is on the boundary
      if (i + 1 < n) r[i + 1] = ys[j];
      else if (ys[j] != r[0]) return false;
    }
    for (std::size_t i = 1; i < n; ++i)
      if (std::find(r.begin(), r.begin() + i, r[i]) != r.begin() + i) return false;
    double old = INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      if (region_[around[i]] != region_[around[0]]) return false;
      old = std::min(old, q_[around[i]]);
    }
    // Q[i][j][k]: the worse of the tets (r_i, r_k, r_j, a) and (r_i, r_j, r_k, b), i < j < k,
    // or kWorst when either is not positive.
    // The edges' cubes are measured once (the ring's, and from it to a and b), so the
    // n(n-1)(n-2)/3 qualities take no square root.
    double C[kMaxRing][kMaxRing], A[kMaxRing], B[kMaxRing];
    for (std::size_t i = 0; i < n; ++i) {
      A[i] = edge_cube(P_[r[i]], P_[a]);
      B[i] = edge_cube(P_[r[i]], P_[b]);
      for (std::size_t j = i + 1; j < n; ++j) C[i][j] = edge_cube(P_[r[i]], P_[r[j]]);
    }
    double Q[kMaxRing][kMaxRing][kMaxRing];
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        for (std::size_t k = j + 1; k < n; ++k) {
          const Tet ta{r[i], r[k], r[j], a}, tb{r[i], r[j], r[k], b};
          const Point3 &pi = P_[r[i]], &pj = P_[r[j]], &pk = P_[r[k]];
          // quality_of(ta) and quality_of(tb), to the last bit.
          const double qa =
              quality_from_cubes(pi, pk, pj, P_[a], {C[i][k], C[i][j], A[i], C[j][k], A[k], A[j]});
          const double qb =
              quality_from_cubes(pi, pj, pk, P_[b], {C[i][j], C[i][k], B[i], C[j][k], B[j], B[k]});
          const double q = std::min(qa, qb);
          Q[i][j][k] = q > old && positive(ta) && positive(tb) ? q : kWorst;
        }
    // best[i][j]: the best worst tet over triangulations of the sub-polygon r_i..r_j.
    double best[kMaxRing][kMaxRing];
    int split[kMaxRing][kMaxRing];
    for (std::size_t len = 1; len < n; ++len)
      for (std::size_t i = 0; i + len < n; ++i) {
        const std::size_t j = i + len;
        if (len == 1) {
          best[i][j] = INFINITY;
          continue;
        }
        best[i][j] = kWorst;
        split[i][j] = -1;
        for (std::size_t k = i + 1; k < j; ++k) {
          const double q = std::min({best[i][k], best[k][j], Q[i][k][j]});
          if (q > best[i][j]) best[i][j] = q, split[i][j] = static_cast<int>(k);
        }
      }
    if (!(best[0][n - 1] > old)) return false;
    std::vector<std::array<std::size_t, 3>> tri;
    std::vector<std::pair<std::size_t, std::size_t>> todo{{0, n - 1}};
    while (!todo.empty()) {
      const auto [i, j] = todo.back();
      todo.pop_back();
      if (j - i < 2) continue;
      const std::size_t k = static_cast<std::size_t>(split[i][j]);
      tri.push_back({i, k, j});
      todo.push_back({i, k});
      todo.push_back({k, j});
    }
    // The new inner faces must be new: the triangles, and the diagonals' faces with a and b.
    for (const auto& t : tri) {
      if (has_face(r[t[0]], r[t[1]], r[t[2]])) return false;
      for (int e = 0; e < 3; ++e) {
        const std::size_t p = t[e], q = t[(e + 1) % 3];
        const bool diagonal = !(q == p + 1 || (p == 0 && q == n - 1) || (q == 0 && p == n - 1));
        if (diagonal && (has_face(a, r[p], r[q]) || has_face(b, r[p], r[q]))) return false;
      }
    }
    const int region = region_[around[0]];
    for (std::size_t i = 0; i < n; ++i) kill(around[i]);
    for (const auto& t : tri) {
      add({r[t[0]], r[t[2]], r[t[1]], a}, region);
      add({r[t[0]], r[t[1]], r[t[2]], b}, region);
    }
    ++st.edge_removals;
    if (n == 3) ++st.flips32;
    return true;
  }

  /// A pattern search along the axes from x0 (first step `step`) for the point y where the
  /// worst tet (f, y) over the faces f is best; returns that worst quality, y in out.
  double search(const std::vector<std::array<u32, 3>>& opp, const Point3& x0, double step,
                Point3& out) {
    // Per face: a corner, its normal and the cubes of its edges (search_face.hpp), so that the
    // quality of (a, b, c, y), 36 sqrt 2 V / sum l^3, takes three lengths instead of six.
    faces_data_.clear();
    for (const auto& f : opp) faces_data_.push_back(make_search_face(P_[f[0]], P_[f[1]], P_[f[2]]));
    std::size_t first = 0;  // the face that was worst last time, tried first
    // Each face's quality at the last point evaluated in full: a full evaluation beats the
    // best so far, so the search moves there, and more() then reads the qualities at x here
    // instead of computing them all again.
    const std::size_t nf = faces_data_.size();
    q_try_.resize(nf);
    q_at_.resize(nf);
    bool have_q_at = false;
    Point3 q_at_point{};
    auto worst = [&](const Point3& y, double floor) {
      double q = INFINITY;
      // Two faces at a time (search_quality2 gives search_quality's bits), checked in the same
      // order as one by one: the search is bound by the square roots and the division, and
      // SSE2 does two.
      auto order = [&](std::size_t k) { return k == 0 ? first : (k == first ? 0 : k); };
      for (std::size_t k = 0; k < nf; k += 2) {
        const std::size_t i = order(k);
        if (k + 1 < nf) {
          const std::size_t j = order(k + 1);
          search_quality2(faces_data_[i], faces_data_[j], y, q_try_[i], q_try_[j]);
        } else {
          q_try_[i] = search_quality(faces_data_[i], y);
        }
        q = std::min(q, q_try_[i]);
        if (q <= floor) {
          first = i;
          return q;
        }
        if (k + 1 == nf) break;
        const std::size_t j = order(k + 1);
        q = std::min(q, q_try_[j]);
        if (q <= floor) {
          first = j;
          return q;
        }
      }
      q_try_.swap(q_at_);
      have_q_at = true;
      q_at_point = y;
      return q;
    };
    double wx = worst(x0, -INFINITY);
    std::vector<Point3> grads;
    // Where two or more tets are the worst, no axis need lead uphill: add the directions of the
    // worst tets' quality gradients (by differences), of their sum and of their pairs' sums.
    auto more = [&](const Point3& x, double wx, double step, std::vector<Point3>& dirs) {
      grads.clear();
      const double h = step * 1e-3;
      Point3 sum{0, 0, 0};
      const bool cached = have_q_at && q_at_point.x == x.x && q_at_point.y == x.y && q_at_point.z == x.z;
      for (std::size_t i = 0; i < nf; ++i) {
        const SearchFace& f = faces_data_[i];
        const double q = cached ? q_at_[i] : search_quality(f, x);
        if (q > wx + 1e-3 * std::fabs(wx) + 1e-300) continue;
        Point3 g{(search_quality(f, {x.x + h, x.y, x.z}) - q) / h,
                 (search_quality(f, {x.x, x.y + h, x.z}) - q) / h,
                 (search_quality(f, {x.x, x.y, x.z + h}) - q) / h};
        const double l = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
        if (!(l > 0) || grads.size() == 8) continue;
        g = {g.x / l, g.y / l, g.z / l};
        grads.push_back(g);
        sum = {sum.x + g.x, sum.y + g.y, sum.z + g.z};
      }
      if (grads.size() == 1) dirs.push_back(grads[0]);
      if (grads.size() < 2) return;
      for (const Point3& g : grads) dirs.push_back(g);
      const double l = std::sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
      if (l > 0) dirs.push_back({sum.x / l, sum.y / l, sum.z / l});
      for (std::size_t i = 0; i < grads.size(); ++i)
        for (std::size_t j = i + 1; j < grads.size(); ++j) {
          const Point3 m{grads[i].x + grads[j].x, grads[i].y + grads[j].y, grads[i].z + grads[j].z};
          const double lm = std::sqrt(m.x * m.x + m.y * m.y + m.z * m.z);
          if (lm > 0) dirs.push_back({m.x / lm, m.y / lm, m.z / lm});
        }
    };
    const Point3 x = pattern_search(x0, wx, step, step * 1e-3, 100, worst, more);
    out = x;
    // The worst at x by quality() itself, which the caller compares with the tets' q_T.
    double q = INFINITY;
    for (const auto& f : opp) q = std::min(q, quality(P_[f[0]], P_[f[1]], P_[f[2]], x));
    return q;
  }

  /// Moves inner vertex v to where the worst tet on it is best (a pattern search along the
  /// axes from where it is), when that beats the worst now and every tet stays positive.
  bool smooth(u32 v) {
    const std::vector<u32> tets = star(v);
    std::vector<std::array<u32, 3>> opp;  // tet (f0, f1, f2, v) has the tet's orientation
    double old = INFINITY, step = INFINITY;
    for (u32 t : tets) {
      const Tet& x = T_[t];
      int k = 0;
      while (x[k] != v) ++k;
      const auto& l = kTetFaces[k];
      opp.push_back({x[l[0]], x[l[2]], x[l[1]]});
      old = std::min(old, q_[t]);
      for (u32 w : x)
        if (w != v) step = std::min(step, search_dist(P_[w], P_[v]));
    }
    Point3 x;
    const double wx = search(opp, P_[v], step * 0.25, x);
    if (!(wx > old) || !sees_all(opp, x)) return false;
    P_[v] = x;
    ++epoch_;
    for (u32 t : tets) {
      q_[t] = quality_of(T_[t]);
      for (u32 w : T_[t]) stamp_[w] = epoch_;
    }
    return true;
  }

  TetMesh& m_;
  const ImproveOptions& o_;
  std::vector<Point3>& P_;
  std::vector<Tet> T_;
  std::vector<int> region_;
  std::vector<std::uint8_t> alive_;
  std::vector<double> q_;
  std::unordered_map<FaceKey, std::array<u32, 2>, FaceKeyHash> faces_;  // a face's one or two tets
  std::vector<std::vector<u32>> vt_;    // per vertex: its tets (dead ones dropped lazily)
  std::vector<std::uint8_t> fixed_;     // per vertex: on the boundary
  std::vector<SearchFace> faces_data_;  // search()'s scratch
  std::vector<double> q_try_, q_at_;  // search()'s qualities per face (see worst there)
  // Change stamps: epoch_ counts attempts and changes; stamp_ per vertex, the epoch of the last
  // change to a tet on it (made, removed, reshaped); tried_ per tet, the epoch of its last
  // failed attempt (0: none).
  std::uint64_t epoch_ = 1;
  std::vector<std::uint64_t> stamp_, tried_;
  std::vector<std::uint8_t> insert_tried_;  // per tet
  std::unordered_set<FaceKey, FaceKeyHash> boundary_;  // the faces on one tet, as at the start
};

}  // namespace

ImproveStats improve_mesh(TetMesh& m, const ImproveOptions& options) {
  if (m.tets.empty()) return {};
  return Improver(m, options).run();
}

}  // namespace tetfront
