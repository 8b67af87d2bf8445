// The advancing front technique: one class per predicate policy, see aft.hpp.

#include "tetfront/volume/aft.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "front_state.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/kernel/stats.hpp"

namespace tetfront {
namespace {

using aft::FrontState;
using Clock = std::chrono::steady_clock;

struct V3 {
  double x, y, z;
};
V3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dist2(const Point3& a, const Point3& b) {
  const V3 d = sub(a, b);
  return dot(d, d);
}

struct Stats {
  std::size_t rounds = 0, steps = 0, candidates = 0, new_points = 0;
  std::size_t rejected_orientation = 0, rejected_quality = 0, rejected_intersection = 0,
              rejected_inverted_face = 0, rejected_front_dihedral = 0, visited = 0;
  std::size_t near_faces = 0, conflict_tests = 0;
  double t_octree = 0, t_intersection = 0, t_update = 0, t_total = 0;
};

/// Accumulates wall time into a counter when profiling.
class Timer {
 public:
  Timer(bool on, double& into) : on_(on), into_(into) {
    if (on_) t0_ = Clock::now();
  }
  ~Timer() {
    if (on_) into_ += std::chrono::duration<double>(Clock::now() - t0_).count();
  }

 private:
  bool on_;
  double& into_;
  Clock::time_point t0_;
};

template <class Policy>
class Aft {
 public:
  Aft(const Front& input, const AftOptions& o) : o_(o), points_(input.points), front_(points_, lo(input), span(input)) {
    for (const Triangle& t : input.triangles)
      front_.add({t.v[0].value, t.v[1].value, t.v[2].value}, t.label, true);
    min_cos_dihedral_ = std::cos(o.min_front_dihedral_deg * std::numbers::pi / 180);
    // rho: the shortest input edge. No new point comes closer than rho to a front point, so the
    // smallest vertex distance never decreases and the method ends (the paper's Section 2.1).
    rho_ = INFINITY;
    for (const Triangle& t : input.triangles)
      for (int i = 0; i < 3; ++i)
        rho_ = std::min(rho_, std::sqrt(dist2(points_[t.v[i].index()], points_[t.v[(i + 1) % 3].index()])));
    // Small cavities left at the end may need a point nearer than rho to their vertices; a
    // smaller bound still bounds the number of points, so the method still ends.
    closing_rho_ = rho_;
  }

  VolumeResult run() {
    const auto t0 = Clock::now();
    std::size_t added_in_round = 0;
    threshold_ = std::max(o_.min_quality, o_.first_round_quality);
    for (;;) {
      const std::uint32_t f = front_.pop_smallest();
      if (f == FrontState::kNone) {
        const bool can_relax = threshold_ > o_.min_quality || !closing_;
        if (front_.alive() == 0 || (added_in_round == 0 && !can_relax) ||
            static_cast<int>(stats_.rounds) + 1 >= o_.max_rounds)
          break;
        ++stats_.rounds;
        // After the last threshold has had a round of its own, the closing stage begins.
        if (threshold_ <= o_.min_quality) closing_ = true;
        added_in_round = 0;
        threshold_ = std::max(o_.min_quality, threshold_ * o_.relax);
        front_.new_round();
        continue;
      }
      ++stats_.steps;
      if (advance(f)) {
        ++added_in_round;
      } else {
        front_.face(f).visited = true;
        ++stats_.visited;
      }
    }
    stats_.t_total = std::chrono::duration<double>(Clock::now() - t0).count();
    return result();
  }

 private:
  static Point3 lo(const Front& f) {
    Point3 l{INFINITY, INFINITY, INFINITY};
    for (const Point3& p : f.points) l = {std::min(l.x, p.x), std::min(l.y, p.y), std::min(l.z, p.z)};
    return f.points.empty() ? Point3{} : l;
  }
  static double span(const Front& f) {
    const Point3 l = lo(f);
    double s = 0;
    for (const Point3& p : f.points) s = std::max({s, p.x - l.x, p.y - l.y, p.z - l.z});
    return s > 0 ? s * (1 + 1e-9) : 1;
  }

  double size_at(const aft::FaceRec& f) const {
    const SizeField& s = o_.size;
    switch (s.kind) {
      case SizeField::Kind::Constant: return s.h0;
      case SizeField::Kind::Graded: return s.h0 + s.gradient * std::sqrt(dist2(f.centre, s.centre));
      case SizeField::Kind::Coarsening: break;
    }
    const Point3 &a = points_[f.v[0]], &b = points_[f.v[1]], &c = points_[f.v[2]];
    const double la = std::sqrt(dist2(b, c)), lb = std::sqrt(dist2(c, a)), lc = std::sqrt(dist2(a, b));
    return std::cbrt((la * la * la + lb * lb * lb + lc * lc * lc) / 3) * s.k * std::sqrt(2.0 / 3.0);
  }

  Vertex vertex(std::uint32_t id, const Point3& p) const { return {p, id}; }

  /// Tries to build a tet on front face f; true when one was added.
  bool advance(std::uint32_t fid) {
    const aft::FaceRec f = front_.face(fid);
    const std::uint32_t a = f.v[0], b = f.v[1], c = f.v[2];
    const Point3 pa = points_[a], pb = points_[b], pc = points_[c];
    const V3 n = cross(sub(pb, pa), sub(pc, pa));
    const double nn = std::sqrt(dot(n, n));
    if (!(nn > 0)) return false;
    const double h = size_at(f);
    // The ideal point, on the inward normal (the front's normals point out of what is left).
    const Point3 P{f.centre.x - h * n.x / nn, f.centre.y - h * n.y / nn, f.centre.z - h * n.z / nn};
    const Point3 C{(pa.x + pb.x + pc.x + P.x) / 4, (pa.y + pb.y + pc.y + P.y) / 4,
                   (pa.z + pb.z + pc.z + P.z) / 4};
    double R2 = 0;
    for (const Point3* p : {&pa, &pb, &pc, &P}) R2 = std::max(R2, dist2(C, *p));
    const double keep_off = std::max(rho_, o_.vicinity * h);
    // Covers the candidates' tets and the keep-off ball around P.
    const double reach = std::max(o_.search_radius * std::sqrt(R2), std::sqrt(R2) + keep_off);

    near_.clear();
    candidates_.clear();
    const std::uint32_t stamp = static_cast<std::uint32_t>(stats_.steps);
    {
      Timer t(o_.profile, stats_.t_octree);
      front_.octree().query(C, reach, [&](std::uint32_t g) {
        if (g != fid) near_.push_back(g);
      });
      // Front points near the ideal point, on the inner side of f.
      for (std::uint32_t g : near_)
        for (std::uint32_t v : front_.face(g).v) {
          if (v == a || v == b || v == c) continue;
          const Point3& p = points_[v];
          if (dist2(C, p) > reach * reach) continue;
          if (v >= seen_.size()) seen_.resize(points_.size() + 1, 0);
          if (seen_[v] == stamp) continue;
          seen_[v] = stamp;
          candidates_.push_back({v, dist2(P, p), 0, p});
        }
    }
    stats_.near_faces += near_.size();
    const std::uint32_t new_id = static_cast<std::uint32_t>(points_.size());
    const std::size_t existing = candidates_.size();
    // A new point is a candidate only if no front point is nearer than `keep` (the finiteness
    // rule). In the closing stage (the last quality threshold reached) the rule keeps only rho,
    // and points nearer the face and at the centre of the front points around are tried too:
    // that is what small leftover cavities need.
    auto propose = [&](const Point3& q, double keep) {
      for (std::size_t i = 0; i < existing; ++i)
        if (dist2(q, points_[candidates_[i].v]) < keep * keep) return;
      // Only the front points in the query ball were seen: the keep-off ball must lie in it.
      if (std::sqrt(dist2(q, C)) + keep > reach) return;
      candidates_.push_back({new_id, dist2(P, q), 0, q});
    };
    propose(P, keep_off);
    if (closing_) {
      const V3 inward{-n.x / nn, -n.y / nn, -n.z / nn};
      for (double t : {0.6, 0.35})
        propose({f.centre.x + t * h * inward.x, f.centre.y + t * h * inward.y,
                 f.centre.z + t * h * inward.z}, closing_rho_);
      Point3 g{pa.x + pb.x + pc.x, pa.y + pb.y + pc.y, pa.z + pb.z + pc.z};
      std::size_t count = 3;
      for (std::size_t i = 0; i < existing; ++i) {
        const Point3& q = points_[candidates_[i].v];
        if (Policy::orient3d(pa, pc, pb, q).bits != SignSet::of(Sign::Positive).bits) continue;
        g = {g.x + q.x, g.y + q.y, g.z + q.z};
        ++count;
      }
      if (count > 3)
        propose({g.x / double(count), g.y / double(count), g.z / double(count)}, closing_rho_);
    }
    if (o_.order == CandidateOrder::Quality) {
      for (Candidate& k : candidates_) k.q = quality(pa, pc, pb, k.v == new_id ? k.p : points_[k.v]);
      std::stable_sort(candidates_.begin(), candidates_.end(),
                       [](const Candidate& x, const Candidate& y) { return x.q > y.q; });
    } else {
      // The ideal point first (the paper's tentative tet), then by distance to it.
      std::stable_sort(candidates_.begin(), candidates_.end(), [&](const Candidate& x, const Candidate& y) {
        if ((x.v == new_id) != (y.v == new_id)) return x.v == new_id;
        return x.d2 < y.d2;
      });
    }
    for (const Candidate& k : candidates_) {
      ++stats_.candidates;
      const Point3 pd = k.v == new_id ? k.p : points_[k.v];
      if (suitable(fid, a, b, c, k.v, pd)) {
        if (k.v == new_id) {
          points_.push_back(pd);
          ++stats_.new_points;
        }
        add_tet(fid, a, b, c, k.v);
        return true;
      }
    }
    return false;
  }

  bool suitable(std::uint32_t fid, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                std::uint32_t d, const Point3& pd) {
    const Point3 &pa = points_[a], &pb = points_[b], &pc = points_[c];
    // The tet (a, c, b, d) is positively oriented when d is on the inner side of abc.
    if (Policy::orient3d(pa, pc, pb, pd).bits != SignSet::of(Sign::Positive).bits) {
      ++stats_.rejected_orientation;
      return false;
    }
    if (quality(pa, pc, pb, pd) < threshold_) {
      ++stats_.rejected_quality;
      return false;
    }
    // sides(): the tet's faces other than abc, oriented inward of the tet, i.e. as they would
    // enter the front. A front face on the same vertices must be the opposite one, the tet's own
    // outward face, which then leaves the front; one oriented as the side means the tet lies
    // outside the region to mesh.
    for (const auto& s : sides(a, b, c, d)) {
      const std::uint32_t g = front_.find(s[0], s[1], s[2]);
      if (g != FrontState::kNone && aft::same_orientation(front_.face(g).v, s[0], s[1], s[2])) {
        ++stats_.rejected_inverted_face;
        return false;
      }
    }
    {
      Timer t(o_.profile, stats_.t_intersection);
      const Vertex va = vertex(a, pa), vb = vertex(b, pb), vc = vertex(c, pc), vd = vertex(d, pd);
      const Point3 C{(pa.x + pb.x + pc.x + pd.x) / 4, (pa.y + pb.y + pc.y + pd.y) / 4,
                     (pa.z + pb.z + pc.z + pd.z) / 4};
      double R2 = 0;
      for (const Point3* p : {&pa, &pb, &pc, &pd}) R2 = std::max(R2, dist2(C, *p));
      const double R = std::sqrt(R2);
      const Point3 lo{std::min({pa.x, pb.x, pc.x, pd.x}), std::min({pa.y, pb.y, pc.y, pd.y}),
                      std::min({pa.z, pb.z, pc.z, pd.z})};
      const Point3 hi{std::max({pa.x, pb.x, pc.x, pd.x}), std::max({pa.y, pb.y, pc.y, pd.y}),
                      std::max({pa.z, pb.z, pc.z, pd.z})};
      for (std::uint32_t g : near_) {
        const aft::FaceRec& fg = front_.face(g);
        const double lim = R + fg.radius;
        if (dist2(C, fg.centre) > lim * lim) continue;  // the balls are apart
        // Disjoint bounding boxes (exact comparisons of the coordinates): no contact at all.
        const Point3 &x0 = points_[fg.v[0]], &x1 = points_[fg.v[1]], &x2 = points_[fg.v[2]];
        if (std::max({x0.x, x1.x, x2.x}) < lo.x || std::min({x0.x, x1.x, x2.x}) > hi.x ||
            std::max({x0.y, x1.y, x2.y}) < lo.y || std::min({x0.y, x1.y, x2.y}) > hi.y ||
            std::max({x0.z, x1.z, x2.z}) < lo.z || std::min({x0.z, x1.z, x2.z}) > hi.z)
          continue;
        ++stats_.conflict_tests;
        const Vertex x = vertex(fg.v[0], points_[fg.v[0]]), y = vertex(fg.v[1], points_[fg.v[1]]),
                     z = vertex(fg.v[2], points_[fg.v[2]]);
        if (tetrahedron_triangle_conflict<Policy>(va, vc, vb, vd, x, y, z)) {
          ++stats_.rejected_intersection;
          return false;
        }
      }
    }
    if (!front_dihedrals_ok(fid, a, b, c, d, pd)) {
      ++stats_.rejected_front_dihedral;
      return false;
    }
    return true;
  }

  /// The tet's faces other than abc, oriented inward of the tet (a, c, b, d).
  static std::array<std::array<std::uint32_t, 3>, 3> sides(std::uint32_t a, std::uint32_t b,
                                                          std::uint32_t c, std::uint32_t d) {
    return {{{a, b, d}, {b, c, d}, {c, a, d}}};
  }

  /// The front check: every new front face must not make a dihedral angle below the threshold,
  /// measured through the region left to mesh, with a front face it meets along an edge.
  bool front_dihedrals_ok(std::uint32_t fid, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                          std::uint32_t d, const Point3& pd) {
    // In the closing stage the check would forbid the last tets of small cavities.
    if (o_.min_front_dihedral_deg <= 0 || closing_) return true;
    const auto side = sides(a, b, c, d);
    std::array<std::uint32_t, 3> closing;  // front faces that this tet takes out of the front
    for (int i = 0; i < 3; ++i) closing[i] = front_.find(side[i][0], side[i][1], side[i][2]);
    auto at = [&](std::uint32_t v) -> const Point3& { return v == d ? pd : points_[v]; };
    for (int i = 0; i < 3; ++i) {
      if (closing[i] != FrontState::kNone) continue;  // not a new face
      const auto& s = side[i];
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t p = s[e], q = s[(e + 1) % 3], r = s[(e + 2) % 3];
        if (!front_.on_front(p)) continue;  // d may be a new point
        for (std::uint32_t g : front_.faces_at(p)) {
          if (g == fid || g == closing[0] || g == closing[1] || g == closing[2]) continue;
          const auto& gv = front_.face(g).v;
          if (gv[0] != q && gv[1] != q && gv[2] != q) continue;
          const std::uint32_t t = gv[0] ^ gv[1] ^ gv[2] ^ p ^ q;
          if (!angle_ok(at(p), at(q), at(r), points_[t], g)) return false;
        }
      }
    }
    return true;
  }

  /// Angle, through the region left to mesh, between a new front face (u, w, d) and the front
  /// face g on the same edge uw with third vertex t: false when below the threshold.
  bool angle_ok(const Point3& pu, const Point3& pw, const Point3& pd, const Point3& pt,
                std::uint32_t g) const {
    const V3 e = sub(pw, pu);
    const double ee = dot(e, e);
    V3 x = sub(pd, pu), y = sub(pt, pu);
    const double sx = dot(x, e) / ee, sy = dot(y, e) / ee;
    x = {x.x - sx * e.x, x.y - sx * e.y, x.z - sx * e.z};
    y = {y.x - sy * e.x, y.y - sy * e.y, y.z - sy * e.z};
    const double lx = std::sqrt(dot(x, x)), ly = std::sqrt(dot(y, y));
    if (!(lx > 0 && ly > 0)) return false;
    const double cosang = dot(x, y) / (lx * ly);
    // The wedge between the half-planes is inside the unmeshed region when d lies on the inner
    // side of g (against g's outward normal); otherwise the region takes the reflex angle.
    const aft::FaceRec& fg = front_.face(g);
    const V3 ng = cross(sub(points_[fg.v[1]], points_[fg.v[0]]), sub(points_[fg.v[2]], points_[fg.v[0]]));
    const bool wedge_inside = dot(ng, sub(pd, pu)) < 0;
    return !(wedge_inside && cosang > min_cos_dihedral_);
  }

  void add_tet(std::uint32_t fid, std::uint32_t a, std::uint32_t b, std::uint32_t c,
               std::uint32_t d) {
    Timer t(o_.profile, stats_.t_update);
    mesh_.tets.push_back({VertexId(a), VertexId(c), VertexId(b), VertexId(d)});
    mesh_.region.push_back(1);
    retire(fid);
    for (const auto& s : sides(a, b, c, d)) {
      const std::uint32_t g = front_.find(s[0], s[1], s[2]);
      if (g != FrontState::kNone) {
        retire(g);  // checked in suitable(): the tet's outward face, so it closes
      } else {
        front_.add(s, 0, false);
      }
    }
  }

  void retire(std::uint32_t g) {
    const aft::FaceRec& f = front_.face(g);
    if (f.original)
      mesh_.boundary.push_back({{VertexId(f.v[0]), VertexId(f.v[1]), VertexId(f.v[2])}, f.label});
    front_.remove(g);
  }

  VolumeResult result() {
    VolumeResult r;
    r.mesh = std::move(mesh_);
    r.mesh.points = points_;
    r.leftover.points = points_;
    for (std::uint32_t g = 0; g < front_.face_count(); ++g) {
      const aft::FaceRec& f = front_.face(g);
      if (f.alive)
        r.leftover.triangles.push_back({{VertexId(f.v[0]), VertexId(f.v[1]), VertexId(f.v[2])}, f.label});
    }
    r.surface_kept = true;
    auto& s = r.stats;
    s["tets"] = double(r.mesh.tets.size());
    s["new_points"] = double(stats_.new_points);
    s["rounds"] = double(stats_.rounds + 1);
    s["steps"] = double(stats_.steps);
    s["candidates"] = double(stats_.candidates);
    s["visited"] = double(stats_.visited);
    s["rejected_orientation"] = double(stats_.rejected_orientation);
    s["rejected_quality"] = double(stats_.rejected_quality);
    s["rejected_intersection"] = double(stats_.rejected_intersection);
    s["rejected_inverted_face"] = double(stats_.rejected_inverted_face);
    s["rejected_front_dihedral"] = double(stats_.rejected_front_dihedral);
    s["near_faces"] = double(stats_.near_faces);
    s["conflict_tests"] = double(stats_.conflict_tests);
    s["leftover_faces"] = double(r.leftover.triangles.size());
    s["time_s"] = stats_.t_total;
    if (o_.profile) {
      s["time_octree_s"] = stats_.t_octree;
      s["time_intersection_s"] = stats_.t_intersection;
      s["time_update_s"] = stats_.t_update;
    }
    const PredicateStats& ps = predicate_stats();
    for (auto k : {PredicateKind::Orient2d, PredicateKind::Orient3d})
      for (int l = 0; l < static_cast<int>(Layer::Count); ++l)
        s["predicate_" + std::string(name(k)) + "_" + std::string(name(static_cast<Layer>(l)))] =
            double(ps.at(k, static_cast<Layer>(l)));
    return r;
  }

  struct Candidate {
    std::uint32_t v;
    double d2, q;
    Point3 p;  ///< the position of a new point
  };

  AftOptions o_;
  std::vector<Point3> points_;
  FrontState front_;
  TetMesh mesh_;
  Stats stats_;
  double min_cos_dihedral_ = 1;
  double rho_ = 0, closing_rho_ = 0;
  double threshold_ = 0;            ///< the quality this round demands
  bool closing_ = false;            ///< the closing stage: more new-point candidates
  std::vector<std::uint32_t> seen_;  ///< per vertex, the step that last listed it as a candidate
  std::vector<std::uint32_t> near_;
  std::vector<Candidate> candidates_;
};

}  // namespace

VolumeResult mesh_aft(const Front& front, const AftOptions& options) {
  if (options.size.kind != SizeField::Kind::Coarsening && !(options.size.h0 > 0))
    throw std::invalid_argument("aft: a size function needs h0 > 0");
  if (options.size.kind == SizeField::Kind::Coarsening && !(options.size.k > 0))
    throw std::invalid_argument("aft: the coarsening factor must be positive");
  reset_predicate_stats();
  return with_policy(options.predicates, [&](auto policy) {
    return Aft<decltype(policy)>(front, options).run();
  });
}

}  // namespace tetfront
