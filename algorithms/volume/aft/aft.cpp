// The advancing front technique: one class per predicate policy, see aft.hpp.

#include "tetfront/volume/aft.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <unordered_set>

#include "aft_stats.hpp"
#include "front_state.hpp"
#include "query_ball.hpp"
#include "stars.hpp"
#include "tetfront/mesh/face_map.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/kernel/stats.hpp"

namespace tetfront {
namespace {

using aft::dist2;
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

/// The circumscribing ball about the vertex centroid (centre and squared radius) of a tet.
struct Ball {
  Point3 c;
  double r2;
};
Ball ball(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  Ball s{{(a.x + b.x + c.x + d.x) / 4, (a.y + b.y + c.y + d.y) / 4, (a.z + b.z + c.z + d.z) / 4}, 0};
  for (const Point3* p : {&a, &b, &c, &d}) s.r2 = std::max(s.r2, dist2(s.c, *p));
  return s;
}

using aft::Stats;
using aft::Timer;

template <class Policy>
class Aft {
 public:
  Aft(const Front& input, const AftOptions& o) : o_(o), points_(input.points), front_(points_, lo(input), span(input), o.heap_area_class) {
    front_.reserve(input.points.size(), input.triangles.size());
    input_boundary_.reserve(input.triangles.size());
    input_index_.reserve(input.triangles.size());
    for (const Triangle& t : input.triangles) {
      const std::array<std::uint32_t, 3> v{t.v[0].value, t.v[1].value, t.v[2].value};
      add_face(v, t.label, true);
      input_index_[face_key(v)] = static_cast<std::uint32_t>(input_boundary_.size());
      input_boundary_.push_back({v, t.label});
    }
    input_points_ = points_.size();
    if (o_.max_tets_per_face > 0)
      budget_ = static_cast<std::size_t>(o_.max_tets_per_face * static_cast<double>(input_boundary_.size())) + 10000;
    // Conflict tests: some 70 per input face on the cube fronts, 250 on small structured boxes.
    test_budget_ = 10 * budget_ + 10'000'000;
    const double n_f = static_cast<double>(input_boundary_.size());
    if (o_.max_tets_per_face > 0 && o_.max_front_per_face > 0 &&
        o_.size.kind == SizeField::Kind::Coarsening)
      front_budget_ = static_cast<std::size_t>(o_.max_front_per_face * n_f) + 10000;
    if (o_.max_tets_per_face > 0 && o_.max_removed_per_face > 0)
      removal_budget_ = static_cast<std::size_t>(o_.max_removed_per_face * n_f + o_.removed_slack);
    min_cos_dihedral_ = std::cos(o.min_front_dihedral_deg * std::numbers::pi / 180);
    // rho: the shortest input edge. No new point comes closer than rho to a front point, so the
    // smallest vertex distance never decreases and the method ends (the paper's Section 2.1).
    rho_ = INFINITY;
    for (const Triangle& t : input.triangles)
      for (int i = 0; i < 3; ++i)
        rho_ = std::min(rho_, std::sqrt(dist2(points_[t.v[i].index()], points_[t.v[(i + 1) % 3].index()])));
  }

  VolumeResult run() {
    const auto t0 = Clock::now();
    // While the repairs are strict, no tet below the first round's quality is made: a face that
    // cannot advance well is left for a repair to mesh afresh rather than closed badly.
    floor_ = o_.strict_repairs > 0 ? std::max(o_.min_quality, o_.first_round_quality) : o_.min_quality;
    advance_front();
    stats_.left_by_advance = front_.alive();
    close_by_stars();
    // Repair: when the front is stuck, the tets around what is left are taken out again and
    // the larger cavity is closed by a star or meshed afresh (new points allowed, thresholds
    // from the start). Each cycle that does not shrink the leftover takes a wider layer, up to
    // the widest. A cycle at the widest that opened the same cavity as the one before and left
    // the same front (by their faces' coordinates) would repeat itself: a strict one ends the
    // strict cycles (skip_stalled_strict), a relaxed one the repairs.
    std::size_t best = front_.alive();
    int layers = 0;
    std::uint64_t last_opened = 0, last_left = 0;
    int relaxed_from = o_.strict_repairs;  // the first relaxed cycle
    for (int cycle = 0; cycle < o_.repairs && front_.alive() > 0 && !stats_.over_budget; ++cycle) {
      // Repairs that have taken out this many tets keep failing (AftOptions::max_removed_per_face).
      if (stats_.tets_removed > removal_budget_) {
        stats_.over_budget = stats_.repair_removals = true;
        break;
      }
      ++stats_.repairs;
      remove_tets_around_front(layers);
      // A cycle whose front grows far past the cavity it opened is a cascade of ever smaller
      // tets (see AftOptions::max_repair_growth): the budget ends it.
      if (o_.max_repair_growth > 0)
        cycle_front_budget_ = static_cast<std::size_t>(o_.max_repair_growth * double(front_.alive()) + o_.repair_growth_slack);
      const std::uint64_t opened = front_.fingerprint();
      const bool relaxed = cycle >= relaxed_from;
      if (relaxed) floor_ = o_.min_quality;
      close_by_stars();
      if (front_.alive() > 0) {
        advance_front();
        close_by_stars();
      }
      const std::uint64_t left = front_.fingerprint();
      // (A strict cycle repeating the one before is a stall too: the relaxed cycles come next.)
      const bool repeat = cycle > 0 && (!relaxed || cycle > relaxed_from) && opened == last_opened && left == last_left;
      last_opened = opened, last_left = left;
      if (front_.alive() < best) {
        best = front_.alive();
        layers = 0;
      } else if (layers < o_.max_repair_layers) {
        ++layers;
      } else if (repeat && relaxed) {
        break;
      } else if (repeat && o_.skip_stalled_strict) {
        relaxed_from = cycle + 1;
        stats_.strict_skipped = static_cast<std::size_t>(std::max(0, o_.strict_repairs - relaxed_from));
      }
    }
    stats_.t_total = std::chrono::duration<double>(Clock::now() - t0).count();
    return result();
  }

  /// Closes every small piece of the front that is star-shaped from one point: one of its
  /// vertices or a new point placed to maximise the worst tet's quality (stars.hpp).
  void close_by_stars() {
    if (o_.star_faces <= 0) return;
    for (const auto& comp : aft::front_components(front_, points_.size()))
      if (static_cast<int>(comp.size()) <= o_.star_faces && close_by_star(comp)) ++stats_.stars;
  }

  bool close_by_star(const std::vector<std::uint32_t>& comp) {
    const auto star = aft::star_apex(front_, points_, comp, floor_, rho_, o_.new_point_weight);
    if (!star) return false;
    const std::uint32_t apex = star->apex;
    const Point3 pd = star->p;
    const bool use_new = star->is_new;
    std::vector<std::array<std::uint32_t, 3>> faces;
    for (std::uint32_t g : comp) faces.push_back(front_.face(g).v);
    // Exact checks: every cone positively oriented and in conflict with no front face.
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto& f = faces[i];
      if (f[0] == apex || f[1] == apex || f[2] == apex) continue;
      if (Policy::orient3d(points_[f[0]], points_[f[2]], points_[f[1]], pd).bits !=
          SignSet::of(Sign::Positive).bits)
        return false;
      const Probe tet = probe(f[0], f[1], f[2], apex, pd, false);
      near_.clear();
      front_.octree().collect(tet.centre, tet.radius, comp[i], near_);
      for (const FaceOctree::Item& g : near_)
        if (conflicts(tet, g)) return false;
    }
    if (use_new) {
      points_.push_back(pd);
      ++stats_.new_points;
    }
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto& f = faces[i];
      if (f[0] == apex || f[1] == apex || f[2] == apex) continue;
      add_tet(comp[i], f[0], f[1], f[2], apex);
    }
    return true;
  }

 private:
  /// Rounds of advancing until the front is empty or a round at the lowest threshold, in the
  /// closing stage, adds nothing.
  void advance_front() {
    std::size_t added_in_round = 0;
    int rounds = 0;
    threshold_ = std::max(floor_, o_.first_round_quality);
    closing_ = false;
    front_.new_round();
    for (;;) {
      const std::uint32_t f = front_.pop_smallest();
      if (f == FrontState::kNone) {
        // The closing stage comes only once the thresholds may relax to min_quality.
        const bool may_close = o_.closing && floor_ <= o_.min_quality;
        const bool can_relax = threshold_ > floor_ || (!closing_ && may_close);
        if (front_.alive() == 0 || (added_in_round == 0 && !can_relax) || rounds + 1 >= o_.max_rounds)
          break;
        ++stats_.rounds;
        ++rounds;
        // After the last threshold has had a round of its own, the closing stage begins.
        if (threshold_ <= floor_ && may_close) closing_ = true;
        added_in_round = 0;
        threshold_ = std::max(floor_, threshold_ * o_.relax);
        front_.new_round();
        continue;
      }
      ++stats_.steps;
      if (budget_ > 0 && over_budget()) {
        stats_.over_budget = true;
        stats_.repair_cascade = cascading();
        stats_.early_test_rate = testing_early();
        break;
      }
      if (advance(f)) {
        ++added_in_round;
      } else {
        front_.set_visited(f);
        ++stats_.visited;
      }
    }
  }

  /// The work budget (AftOptions::max_tets_per_face and the rules after it) is spent.
  bool over_budget() const {
    if (mesh_.tets.size() - stats_.tets_removed > budget_ || stats_.conflict_tests > test_budget_)
      return true;
    if (testing_past(o_.rate_after_tests, o_.max_tests_per_step)) return true;
    return (front_budget_ > 0 && front_.alive() > front_budget_) || cascading() || testing_early();
  }
  /// More than `after` conflict tests, at more than `per_step` per step on average (per_step 0:
  /// never).
  bool testing_past(double after, double per_step) const {
    const double tests = static_cast<double>(stats_.conflict_tests);
    return per_step > 0 && tests > after && tests > per_step * static_cast<double>(stats_.steps);
  }
  /// Testing far more than advancing early on (AftOptions::early_max_tests_per_step).
  bool testing_early() const { return testing_past(o_.early_rate_after_tests, o_.early_max_tests_per_step); }
  /// This repair cycle's front is past its budget (AftOptions::max_repair_growth).
  bool cascading() const { return cycle_front_budget_ > 0 && front_.alive() > cycle_front_budget_; }

  /// Takes out every tet with a vertex within `layers` tet layers of the front; with layers = 0
  /// only the tets on the other side of the front's faces.
  void remove_tets_around_front(int layers) {
    // Passes over the tets in order (no vertex-to-tet lists: kept up to date they cost four
    // list insertions per tet, most of them cache misses on large fronts, and built for a
    // repair they cost more). joined[v]: 1 + the layer at which v joined the ring, 0 if not in
    // it; the front's vertices are layer 0.
    std::vector<std::uint32_t> joined(points_.size(), 0);
    front_.for_each_live([&](std::uint32_t g) {
      for (std::uint32_t v : front_.face(g).v) joined[v] = 1;
    });
    std::vector<std::uint32_t> doomed;
    if (layers == 0) {
      for (std::uint32_t t = 0; t < mesh_.tets.size(); ++t) {
        if (!tets_alive_[t]) continue;
        const auto& T = mesh_.tets[t];
        if ((joined[T[0].value] != 0) + (joined[T[1].value] != 0) + (joined[T[2].value] != 0) +
                (joined[T[3].value] != 0) < 3)
          continue;
        for (const auto& l : kTetFaces)
          if (front_.find(T[l[0]].value, T[l[1]].value, T[l[2]].value) != FrontState::kNone) {
            doomed.push_back(t);
            break;
          }
      }
    } else {
      std::vector<char> is_doomed(tets_alive_.size(), 0);
      for (std::uint32_t layer = 0; layer < static_cast<std::uint32_t>(layers); ++layer)
        for (std::uint32_t t = 0; t < mesh_.tets.size(); ++t) {
          if (!tets_alive_[t] || is_doomed[t]) continue;
          const auto& T = mesh_.tets[t];
          auto in = [&](VertexId w) { return joined[w.value] != 0 && joined[w.value] <= layer + 1; };
          if (!(in(T[0]) || in(T[1]) || in(T[2]) || in(T[3]))) continue;
          is_doomed[t] = 1;
          doomed.push_back(t);
          for (VertexId w : T)
            if (joined[w.value] == 0) joined[w.value] = layer + 2;
        }
      std::sort(doomed.begin(), doomed.end());
    }
    for (std::uint32_t t : doomed) remove_tet(t);  // in tet order: deterministic
  }

  /// Takes tet t out of the mesh: it becomes part of the region to mesh.
  void remove_tet(std::uint32_t t) {
    Timer timer(o_.profile, stats_.t_update);
    const auto& T = mesh_.tets[t];
    for (const auto& l : kTetFaces) {
      // Outward of t: the orientation a front face on it has once t is unmeshed.
      const std::array<std::uint32_t, 3> s{T[l[0]].value, T[l[1]].value, T[l[2]].value};
      const std::uint32_t g = front_.find(s[0], s[1], s[2]);
      if (g != FrontState::kNone) {
        front_.remove(g);
      } else {
        const std::uint32_t* i = input_index_.find(face_key(s));
        add_face(s, i ? input_boundary_[*i].second : 0, i != nullptr);
      }
    }
    tets_alive_[t] = 0;
    ++stats_.tets_removed;
  }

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

  /// Adds a face to the front with its size h cached.
  void add_face(const std::array<std::uint32_t, 3>& v, int label, bool original) {
    const std::uint32_t g = front_.add(v, label);
    aft::FaceRec& f = front_.face(g);
    f.h = size_at(f);
    f.scale = shape_scale(f, original);
  }

  /// Whether ab is an edge of the input. The sorted edge list is made on the first call: most
  /// fronts never ask (a large unordered_set made up front took 1.5% of cube_u_m107's time).
  bool is_input_edge(std::uint32_t a, std::uint32_t b) {
    if (input_edges_.empty()) {
      input_edges_.reserve(3 * input_boundary_.size());
      for (const auto& [v, label] : input_boundary_)
        for (int i = 0; i < 3; ++i) input_edges_.push_back(edge_key(v[i], v[(i + 1) % 3]));
      std::sort(input_edges_.begin(), input_edges_.end());
      input_edges_.erase(std::unique(input_edges_.begin(), input_edges_.end()), input_edges_.end());
    }
    return std::binary_search(input_edges_.begin(), input_edges_.end(), edge_key(a, b));
  }

  /// The face's threshold scale (AftOptions::shape_scale): below 1 only on input faces and on
  /// faces whose shortest edge is an input edge, whose shape caps the quality of their tets.
  double shape_scale(const aft::FaceRec& f, bool original) {
    if (!(o_.shape_scale > 0)) return 1;
    double l2[3], sum = 0;
    int shortest = 0;
    for (int i = 0; i < 3; ++i) {
      l2[i] = dist2(points_[f.v[i]], points_[f.v[(i + 1) % 3]]);
      sum += l2[i];
      if (l2[i] < l2[shortest]) shortest = i;
    }
    if (!(sum > 0)) return 1;
    const double q_tri = 4 * std::sqrt(3.0) * aft::face_area(points_, f.v) / sum;
    const double s = o_.shape_scale * q_tri / AftOptions::kShapeReference;
    if (!(s < 1)) return 1;
    if (!original && !is_input_edge(f.v[shortest], f.v[(shortest + 1) % 3])) return 1;
    return std::max(s, 0.0);
  }

  double size_at(const aft::FaceRec& f) const {
    const SizeField& s = o_.size;
    switch (s.kind) {
      case SizeField::Kind::Constant: return s.h0;
      case SizeField::Kind::Graded:
        return s.h0 + s.gradient * std::sqrt(dist2(aft::face_centre(points_, f.v), s.centre));
      case SizeField::Kind::Background: return s.background->at(aft::face_centre(points_, f.v));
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
    const Point3 centre = aft::face_centre(points_, f.v);
    const V3 n = cross(sub(pb, pa), sub(pc, pa));
    const double nn = std::sqrt(dot(n, n));
    if (!(nn > 0)) return false;
    double h = f.h;
    if (o_.size_smoothing > 0 && o_.size.kind == SizeField::Kind::Coarsening) {
      // A small face among large ones (where fronts met) would start a cascade of ever smaller
      // tets: its size is raised towards the mean size of the front faces around it.
      double sum = 0;
      std::size_t n = 0;
      for (std::uint32_t v : f.v)
        for (std::uint32_t g : front_.faces_at(v))
          if (g != fid) sum += front_.face(g).h, ++n;
      if (n > 0) h = std::max(h, o_.size_smoothing * sum / double(n));
    }
    // The ideal point, on the inward normal (the front's normals point out of what is left);
    // on_normal(s): the point at height s on it, for the other new-point candidates.
    const Point3 P{centre.x - h * n.x / nn, centre.y - h * n.y / nn, centre.z - h * n.z / nn};
    const V3 inward{-n.x / nn, -n.y / nn, -n.z / nn};
    auto on_normal = [&](double s) {
      return Point3{centre.x + s * inward.x, centre.y + s * inward.y, centre.z + s * inward.z};
    };
    const Ball tet = ball(pa, pb, pc, P);
    const double keep_off = std::max(rho_, o_.vicinity * h);
    // The query ball (C, reach): the smallest ball holding the search ball (about the ideal
    // tet's centre, search_radius times its radius) and the keep-off ball around P, which the
    // finiteness rule must see whole. Every front point in it is a candidate, and a tet on one
    // lies in it (the hull of points in a ball), so the faces found are all that any
    // candidate's tet can meet. It replaces the ball about the tet's centre that held both
    // (radius R + keep_off): 20% fewer faces per query on the cube fronts, 5% less time per tet
    // on cube_u_m53 and m107, 5% less AFT time on the corpus (both binaries run side by side).
    const aft::Sphere query =
        aft::enclosing_ball(tet.c, o_.search_radius * std::sqrt(tet.r2), P, keep_off);
    const Point3& C = query.c;
    const double reach = query.r;

    near_.clear();
    candidates_.clear();
    const std::uint32_t stamp = static_cast<std::uint32_t>(stats_.steps);
    {
      Timer t(o_.profile, stats_.t_octree);
      front_.octree().collect(C, reach, fid, near_);
      // Front points near the ideal point, on the inner side of f. A vertex of several near
      // faces is looked at once: its mark comes before its point (a cache miss on large fronts).
      // Neither pass branches on its data: whether a vertex was seen is as good as random, and
      // that branch alone mispredicted some 100 times per tet on cube_u_m26.
      if (seen_.size() < points_.size() + 1) seen_.resize(points_.size() + 1, 0);
      if (fresh_.size() < 3 * near_.size) fresh_.resize(3 * near_.size);
      seen_[a] = seen_[b] = seen_[c] = stamp;  // f's own vertices are no candidates
      std::size_t fresh = 0;
      for (const FaceOctree::Item& g : near_)
        for (std::uint32_t v : g.v) {
          fresh_[fresh] = v;
          fresh += static_cast<std::size_t>(seen_[v] != stamp);
          seen_[v] = stamp;
        }
      candidates_.resize(fresh);
      std::size_t kept = 0;
      for (std::size_t i = 0; i < fresh; ++i) {
        const std::uint32_t v = fresh_[i];
        const Point3 p = points_[v];
        candidates_[kept] = {v, dist2(P, p), 0, p};
        kept += static_cast<std::size_t>(!(dist2(C, p) > reach * reach));
      }
      candidates_.resize(kept);
    }
    stats_.near_faces += near_.size;
    const std::uint32_t new_id = static_cast<std::uint32_t>(points_.size());
    const std::size_t existing = candidates_.size();
    // A new point is a candidate only if no front point is nearer than `keep` (the finiteness
    // rule). In the closing stage (the last quality threshold reached) the rule keeps only rho,
    // and points nearer the face and at the centre of the front points around are tried too:
    // that is what small leftover cavities need.
    auto propose = [&](const Point3& q, double keep) {
      // The front points among the candidates (sorting can put new points among the first ones).
      for (const Candidate& k : candidates_)
        if (k.v != new_id && dist2(q, k.p) < keep * keep) return;
      // Only the front points in the query ball were seen: the keep-off ball must lie in it.
      if (std::sqrt(dist2(q, C)) + keep > reach) return;
      candidates_.push_back({new_id, dist2(P, q), 0, q});
    };
    propose(P, keep_off);
    if (closing_) {
      for (double t : {0.6, 0.35}) propose(on_normal(t * h), rho_);
      Point3 g{pa.x + pb.x + pc.x, pa.y + pb.y + pc.y, pa.z + pb.z + pc.z};
      std::size_t count = 3;
      for (std::size_t i = 0; i < existing; ++i) {
        const Point3& q = points_[candidates_[i].v];
        if (Policy::orient3d(pa, pc, pb, q).bits != SignSet::of(Sign::Positive).bits) continue;
        g = {g.x + q.x, g.y + q.y, g.z + q.z};
        ++count;
      }
      if (count > 3)
        propose({g.x / double(count), g.y / double(count), g.z / double(count)}, rho_);
    }
    // quality(pa, pc, pb, x) with the face's own edges measured once (the same bits).
    const FaceQuality fq(pa, pc, pb);
    auto better = [](const Candidate& x, const Candidate& y) { return x.q > y.q; };
    if (o_.order == CandidateOrder::Quality) {
      for (Candidate& k : candidates_)  // k.p: the point, new or existing
        k.q = k.v == new_id ? o_.new_point_weight * fq.at(k.p) : fq.at(k.p);
      if (try_candidates(fid, a, b, c, 0, better)) return true;
    } else {
      // The ideal point first (the paper's tentative tet), then by distance to it.
      auto nearer = [new_id](const Candidate& x, const Candidate& y) {
        const bool xn = x.v == new_id, yn = y.v == new_id;
        return (xn & !yn) | ((xn == yn) & (x.d2 < y.d2));
      };
      if (try_candidates(fid, a, b, c, 0, nearer)) return true;
    }
    if (!(o_.fallback_keep > 0)) return false;
    // None fits: new points on the normal nearer the face, kept off the front by a smaller
    // distance (a dead end costs a repair, which costs far more than these tests).
    const std::size_t first = candidates_.size();
    for (double t : {1.0, 0.7, 0.45}) propose(on_normal(t * h), std::max(rho_, o_.fallback_keep * h));
    for (std::size_t i = first; i < candidates_.size(); ++i)
      candidates_[i].q = fq.at(candidates_[i].p);
    return try_candidates(fid, a, b, c, first, better);
  }

  /// Tries candidates_[from..] in the stable order of `before` (std::stable_sort's); adds the
  /// first suitable tet. The order is made as the tries go, a selection at a time: each next
  /// candidate is the first of the best among those left, rotated in front of them (the
  /// others keep their order). A step tries 1.6 candidates of some 20 on cube_u_m26, and
  /// sorting them all cost some 800 instructions and 17 mispredicted branches.
  template <class Before>
  bool try_candidates(std::uint32_t fid, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                      std::size_t from, Before before) {
    const std::uint32_t new_id = static_cast<std::uint32_t>(points_.size());
    for (std::size_t i = from; i < candidates_.size(); ++i) {
      std::size_t best = i;
      for (std::size_t j = i + 1; j < candidates_.size(); ++j)
        best = before(candidates_[j], candidates_[best]) ? j : best;
      if (best != i)
        std::rotate(candidates_.begin() + static_cast<std::ptrdiff_t>(i),
                    candidates_.begin() + static_cast<std::ptrdiff_t>(best),
                    candidates_.begin() + static_cast<std::ptrdiff_t>(best) + 1);
      const Candidate& k = candidates_[i];
      ++stats_.candidates;
      const Point3 pd = k.v == new_id ? k.p : points_[k.v];
      if (suitable(fid, a, b, c, k.v, pd)) {
        if (k.v == new_id) {
          points_.push_back(pd);
          ++stats_.new_points;
        }
        add_tet(fid, a, b, c, k.v, &closing_faces_);
        return true;
      }
    }
    return false;
  }

  /// A candidate tet (a, c, b, d) ready for conflict tests against front faces. Without
  /// `box_filter` its bounding box is unbounded, so no face is skipped for a disjoint box (the
  /// stars test so: with failsafe predicates that keeps their uncertain answers as they were).
  struct Probe {
    TetrahedronConflicts<Policy> tet;  ///< the tet (a, c, b, d), its face planes set up
    Point3 centre, lo, hi;
    double radius;
    Point3 rel{};      ///< the centre relative to the octree's origin (its Items' frame)
    double reach = 0;  ///< radius, grown to cover the roundings of balls_meet() and the octree's
  };
  Probe probe(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
              const Point3& pd, bool box_filter = true) const {
    const Point3 &pa = points_[a], &pb = points_[b], &pc = points_[c];
    const Ball s = ball(pa, pb, pc, pd);
    Probe t{{vertex(a, pa), vertex(c, pc), vertex(b, pb), vertex(d, pd)}, s.c,
            {-INFINITY, -INFINITY, -INFINITY}, {INFINITY, INFINITY, INFINITY}, std::sqrt(s.r2)};
    // The ball holds the tet up to roundings of 2^-50 of its radius; the octree's single
    // precision centres are within slack() of the faces' (relative to its origin o).
    const Point3& o = front_.octree().origin();
    t.rel = {s.c.x - o.x, s.c.y - o.y, s.c.z - o.z};
    t.reach = t.radius * (1 + 0x1p-40) + front_.octree().slack();
    if (box_filter) {
      t.lo = {std::min({pa.x, pb.x, pc.x, pd.x}), std::min({pa.y, pb.y, pc.y, pd.y}),
              std::min({pa.z, pb.z, pc.z, pd.z})};
      t.hi = {std::max({pa.x, pb.x, pc.x, pd.x}), std::max({pa.y, pb.y, pc.y, pd.y}),
              std::max({pa.z, pb.z, pc.z, pd.z})};
    }
    return t;
  }
  /// The tet is in conflict with front face g (balls and bounding boxes first).
  bool conflicts(const Probe& t, const FaceOctree::Item& g) {
    return balls_meet(t, g) && boxes_and_tet_meet(t, g);
  }
  /// Never false when the tet and the face meet: the tet's ball and the face's, grown by the
  /// roundings (Probe::reach) and by a relative 2^-40 for this test's own.
  static bool balls_meet(const Probe& t, const FaceOctree::Item& g) {
    const double lim = (t.reach + g.radius) * (1 + 0x1p-40);
    return !(dist2(t.rel, g.centre()) > lim * lim);
  }
  /// conflicts() after the balls' test.
  bool boxes_and_tet_meet(const Probe& t, const FaceOctree::Item& g) {
    // Disjoint bounding boxes (exact comparisons of the coordinates): no contact at all. The
    // six comparisons are combined without branches, and decide with one.
    const Point3 &x0 = points_[g.v[0]], &x1 = points_[g.v[1]], &x2 = points_[g.v[2]];
    if ((std::max({x0.x, x1.x, x2.x}) < t.lo.x) | (std::min({x0.x, x1.x, x2.x}) > t.hi.x) |
        (std::max({x0.y, x1.y, x2.y}) < t.lo.y) | (std::min({x0.y, x1.y, x2.y}) > t.hi.y) |
        (std::max({x0.z, x1.z, x2.z}) < t.lo.z) | (std::min({x0.z, x1.z, x2.z}) > t.hi.z))
      return false;
    ++stats_.conflict_tests;
    return t.tet(vertex(g.v[0], x0), vertex(g.v[1], x1), vertex(g.v[2], x2));
  }

  bool suitable(std::uint32_t fid, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                std::uint32_t d, const Point3& pd) {
    const Point3 &pa = points_[a], &pb = points_[b], &pc = points_[c];
    // The tet (a, c, b, d) is positively oriented when d is on the inner side of abc.
    if (Policy::orient3d(pa, pc, pb, pd).bits != SignSet::of(Sign::Positive).bits) {
      ++stats_.rejected_orientation;
      return false;
    }
    if (quality(pa, pc, pb, pd) < threshold_ * front_.face(fid).scale) {
      ++stats_.rejected_quality;
      return false;
    }
    // sides(): the tet's faces other than abc, oriented inward of the tet, i.e. as they would
    // enter the front. A front face on the same vertices must be the opposite one, the tet's own
    // outward face, which then leaves the front; one oriented as the side means the tet lies
    // outside the region to mesh.
    const auto side = sides(a, b, c, d);
    for (int i = 0; i < 3; ++i) {
      const auto& s = side[i];
      const std::uint32_t g = closing_faces_[i] = front_.find(s[0], s[1], s[2]);
      if (g != FrontState::kNone && aft::same_orientation(front_.face(g).v, s[0], s[1], s[2])) {
        ++stats_.rejected_inverted_face;
        return false;
      }
    }
    {
      Timer t(o_.profile, stats_.t_intersection);
      const Probe tet = probe(a, b, c, d, pd);
      // The balls first, for every near face without a branch on each (whether a face's ball
      // meets the tet's is as good as random to the branch predictor), then the rest of
      // conflicts() on those, in the same order.
      if (touching_.size() < near_.size) touching_.resize(near_.size);
      const FaceOctree::Item* items = near_.begin();
      std::size_t n = 0;
      for (std::size_t i = 0; i < near_.size; ++i) {
        touching_[n] = static_cast<std::uint32_t>(i);
        n += static_cast<std::size_t>(balls_meet(tet, items[i]));
      }
      for (std::size_t k = 0; k < n; ++k)
        if (boxes_and_tet_meet(tet, items[touching_[k]])) {
          ++stats_.rejected_intersection;
          return false;
        }
    }
    if (!front_dihedrals_ok(fid, d, pd, side, closing_faces_)) {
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
  /// `side`: sides(a, b, c, d); `closing`: the front faces on them (kNone where none), which
  /// this tet takes out of the front.
  bool front_dihedrals_ok(std::uint32_t fid, std::uint32_t d, const Point3& pd,
                          const std::array<std::array<std::uint32_t, 3>, 3>& side,
                          const std::array<std::uint32_t, 3>& closing) {
    // In the closing stage the check would forbid the last tets of small cavities.
    if (o_.min_front_dihedral_deg <= 0 || closing_) return true;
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

  /// `closing`: the front faces on the tet's sides as suitable() found them just before, or
  /// null to look them up here.
  void add_tet(std::uint32_t fid, std::uint32_t a, std::uint32_t b, std::uint32_t c,
               std::uint32_t d, const std::array<std::uint32_t, 3>* closing = nullptr) {
    Timer timer(o_.profile, stats_.t_update);
    mesh_.tets.push_back({VertexId(a), VertexId(c), VertexId(b), VertexId(d)});
    tets_alive_.push_back(1);
    front_.remove(fid);
    const auto side = sides(a, b, c, d);
    for (int i = 0; i < 3; ++i) {
      const auto& s = side[i];
      // Taking out fid or another side's face leaves the ids of the others as they were.
      const std::uint32_t g = closing ? (*closing)[i] : front_.find(s[0], s[1], s[2]);
      if (g != FrontState::kNone) {
        front_.remove(g);  // checked in suitable(): the tet's outward face, so it closes
      } else {
        add_face(s, 0, false);
      }
    }
  }

  VolumeResult result() {
    // The live tets, and the points they or the leftover front use (points of removed tets
    // may be used by nothing); input points keep their numbers.
    std::vector<std::uint32_t> renum(points_.size(), FrontState::kNone);
    for (std::uint32_t v = 0; v < input_points_; ++v) renum[v] = v;
    std::vector<Point3> points(points_.begin(), points_.begin() + input_points_);
    auto use = [&](std::uint32_t v) {
      if (renum[v] == FrontState::kNone) {
        renum[v] = static_cast<std::uint32_t>(points.size());
        points.push_back(points_[v]);
      }
      return VertexId(renum[v]);
    };
    // The live tets are renumbered in place and handed over (result() is the method's last
    // step): a second array (5 MB on cube_u_m107) would cost its first-touch page faults.
    VolumeResult r;
    std::size_t k = 0;
    for (std::size_t t = 0; t < mesh_.tets.size(); ++t) {
      if (!tets_alive_[t]) continue;
      const auto T = mesh_.tets[t];
      mesh_.tets[k++] = {use(T[0].value), use(T[1].value), use(T[2].value), use(T[3].value)};
    }
    mesh_.tets.resize(k);
    r.mesh.tets = std::move(mesh_.tets);
    r.mesh.region.assign(k, 1);
    std::unordered_set<FaceKey, FaceKeyHash> left;
    front_.for_each_live([&](std::uint32_t g) {
      const aft::FaceRec& f = front_.face(g);
      left.insert(face_key(f.v));
      r.leftover.triangles.push_back({{use(f.v[0]), use(f.v[1]), use(f.v[2])}, front_.label(g)});
    });
    // The input faces the tets took are the mesh's boundary, with their labels.
    r.mesh.boundary.reserve(input_boundary_.size());
    for (const auto& [key, label] : input_boundary_)
      if (!left.count(face_key(key)))
        r.mesh.boundary.push_back({{VertexId(key[0]), VertexId(key[1]), VertexId(key[2])}, label});
    r.mesh.points = points;
    r.leftover.points = std::move(points);
    r.surface_kept = true;
    aft::report(stats_, r.mesh.tets.size(), front_.max_alive(), r.leftover.triangles.size(), o_.profile,
                r.stats);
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
  double rho_ = 0;
  double threshold_ = 0;  ///< the quality this round demands
  double floor_ = 0;      ///< the lowest quality the rounds relax to, and stars accept, now
  bool closing_ = false;            ///< the closing stage: more new-point candidates
  std::vector<std::pair<std::array<std::uint32_t, 3>, int>> input_boundary_;  ///< in input order
  FaceMap<std::uint32_t> input_index_;  ///< input faces by vertex set: their index in input_boundary_
  std::vector<std::uint64_t> input_edges_;  ///< the input's edges (edge_key), sorted; see is_input_edge
  std::size_t budget_ = 0;       ///< tets at most (0: no budget)
  std::size_t test_budget_ = 0;  ///< conflict tests at most (with budget_)
  std::size_t front_budget_ = 0;  ///< front faces at most (0: no such limit)
  std::size_t removal_budget_ = SIZE_MAX;  ///< tets the repairs may take out
  std::size_t cycle_front_budget_ = 0;  ///< front faces at most in this repair cycle (0: none)
  std::size_t input_points_ = 0;
  std::vector<char> tets_alive_;
  std::vector<std::uint32_t> seen_;  ///< per vertex, the step that last looked at it as a candidate
  std::vector<std::uint32_t> fresh_;  ///< the step's near vertices, each once (only grows)
  std::vector<std::uint32_t> touching_;  ///< near_ faces whose balls meet a candidate's (only grows)
  FaceOctree::Hits near_;  ///< the front faces near the current face or star tet (copies)
  std::vector<Candidate> candidates_;
  std::array<std::uint32_t, 3> closing_faces_{};  ///< suitable()'s front faces on the sides
};

}  // namespace

VolumeResult mesh_aft(const Front& front, const AftOptions& options) {
  if (options.size.kind == SizeField::Kind::Background && !options.size.background)
    throw std::invalid_argument("aft: a background size field needs a background mesh");
  if ((options.size.kind == SizeField::Kind::Constant || options.size.kind == SizeField::Kind::Graded) &&
      !(options.size.h0 > 0))
    throw std::invalid_argument("aft: a size function needs h0 > 0");
  if (options.size.kind == SizeField::Kind::Coarsening && !(options.size.k > 0))
    throw std::invalid_argument("aft: the coarsening factor must be positive");
  reset_predicate_stats();
  return with_policy(options.predicates, [&](auto policy) {
    return Aft<decltype(policy)>(front, options).run();
  });
}

}  // namespace tetfront
