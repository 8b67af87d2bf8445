// Intersection tests between the simplices of a mesh, aware of shared vertices.
//
// Two simplices *conflict* when their intersection is more than the convex hull of the vertices
// they share (shared = same id). Two front triangles that share an edge and touch only along it
// do not conflict; a segment and a triangle that share one vertex conflict only when the segment
// runs into the triangle from that vertex; disjoint simplices conflict on any contact.
//
// Every test is written once, over a predicate policy:
//   Exact     every sign from the exact predicates: the answer is the true one;
//   Failsafe  floating point only, with the filters' derived error bounds as the tolerance: a sign
//             the filter cannot certify is "any of -, 0, +", and the logic is evaluated in
//             three-valued (Kleene) logic, answering "conflict" whenever some sign assignment
//             consistent with the uncertain ones would. It may report a conflict that is not
//             there; it never misses one. (The paper's Section 4 fail-safe test, made provable.)
// The policy is a template parameter; PolicyKind and the dispatching overloads at the end pick
// it by name at run time.
//
// Preconditions: triangles are not degenerate (not collinear), segments have distinct ends,
// tetrahedra are positively oriented, and equal ids mean equal coordinates.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "tetfront/kernel/predicates.hpp"

namespace tetfront {

/// A simplex vertex: its coordinates and its identity in the mesh.
struct Vertex {
  Point3 p;
  std::uint64_t id;
};

// ---------------------------------------------------------------------------------------------
// Sign sets and three-valued logic.

/// The set of signs a determinant may have: bit 0 negative, bit 1 zero, bit 2 positive.
struct SignSet {
  std::uint8_t bits;
  static constexpr SignSet of(Sign s) { return {static_cast<std::uint8_t>(1u << (to_int(s) + 1))}; }
  static constexpr SignSet any() { return {7}; }
};

/// A truth value that may be unknown: which of true and false are possible.
struct Maybe {
  bool can_true, can_false;
  static constexpr Maybe yes() { return {true, false}; }
  static constexpr Maybe no() { return {false, true}; }
  static constexpr Maybe of(bool b) { return {b, !b}; }
  constexpr bool certain() const { return can_true && !can_false; }
  constexpr bool possible() const { return can_true; }
  friend constexpr Maybe operator&&(Maybe a, Maybe b) {
    return {a.can_true && b.can_true, a.can_false || b.can_false};
  }
  friend constexpr Maybe operator||(Maybe a, Maybe b) {
    return {a.can_true || b.can_true, a.can_false && b.can_false};
  }
  friend constexpr Maybe operator!(Maybe a) { return {a.can_false, a.can_true}; }
};

namespace sign_set {
constexpr std::uint8_t kNeg = 1, kZero = 2, kPos = 4;
constexpr Maybe is(SignSet s, std::uint8_t wanted) {
  return {(s.bits & wanted) != 0, (s.bits & ~wanted & 7) != 0};
}
constexpr Maybe pos(SignSet s) { return is(s, kPos); }
constexpr Maybe neg(SignSet s) { return is(s, kNeg); }
constexpr Maybe zero(SignSet s) { return is(s, kZero); }
constexpr Maybe ge0(SignSet s) { return is(s, kPos | kZero); }
constexpr Maybe le0(SignSet s) { return is(s, kNeg | kZero); }
}  // namespace sign_set

// ---------------------------------------------------------------------------------------------
// The two policies.

struct Exact {
  static constexpr std::string_view name = "exact";
  static SignSet orient2d(const Point2& a, const Point2& b, const Point2& c) {
    return SignSet::of(tetfront::orient2d(a, b, c));
  }
  static SignSet orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    return SignSet::of(tetfront::orient3d(a, b, c, d));
  }
  /// orient3d(a, b, c, x), with s = filter::plane(a, b, c).
  static SignSet orient3d(const filter::Plane& s, const Point3& a, const Point3& b,
                          const Point3& c, const Point3& x) {
    Sign o;
    if (detail::decided(filter::orient3d(s, x), PredicateKind::Orient3d, o)) return SignSet::of(o);
    return SignSet::of(orient3d_exact(a, b, c, x));
  }
};

struct Failsafe {
  static constexpr std::string_view name = "failsafe";
  /// The filter's answer as a sign set, counted in the predicate statistics (Layer::Filter or
  /// Layer::Uncertain).
  static SignSet from(filter::Filtered f, PredicateKind k) {
    const bool uncertain = f == filter::Filtered::Uncertain;
    detail::count(k, uncertain ? Layer::Uncertain : Layer::Filter);
    return uncertain ? SignSet::any() : SignSet::of(static_cast<Sign>(static_cast<int>(f)));
  }
  static SignSet orient2d(const Point2& a, const Point2& b, const Point2& c) {
    return from(filter::orient2d(a, b, c), PredicateKind::Orient2d);
  }
  static SignSet orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    return from(filter::orient3d(a, b, c, d), PredicateKind::Orient3d);
  }
  static SignSet orient3d(const filter::Plane& s, const Point3&, const Point3&, const Point3&,
                          const Point3& x) {
    return from(filter::orient3d(s, x), PredicateKind::Orient3d);
  }
};

// ---------------------------------------------------------------------------------------------
// The tests, as Maybe-valued functions over a policy.

namespace intersect_detail {

using namespace sign_set;

inline Point2 drop(const Point3& p, int axis) {
  switch (axis) {
    case 0: return {p.y, p.z};
    case 1: return {p.z, p.x};
    default: return {p.x, p.y};
  }
}

/// An axis to drop so that triangle abc projects to a non-degenerate triangle, tried in order of
/// the largest normal component; -1 when no projection is certainly non-degenerate. `orient`
/// receives the projected triangle's orientation.
template <class P>
int projection_axis(const Point3& a, const Point3& b, const Point3& c, SignSet& orient) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double n[3] = {std::fabs(uy * vz - uz * vy), std::fabs(uz * vx - ux * vz),
                       std::fabs(ux * vy - uy * vx)};
  int order[3] = {2, 1, 0};
  if (n[order[1]] > n[order[0]]) std::swap(order[0], order[1]);
  if (n[order[2]] > n[order[1]]) std::swap(order[1], order[2]);
  if (n[order[1]] > n[order[0]]) std::swap(order[0], order[1]);
  for (int axis : order) {
    orient = P::orient2d(drop(a, axis), drop(b, axis), drop(c, axis));
    if (!zero(orient).possible()) return axis;
  }
  return -1;
}

/// Maybe "x and y have opposite signs or one is zero".
inline Maybe straddle(SignSet x, SignSet y) { return (le0(x) && ge0(y)) || (ge0(x) && le0(y)); }

inline bool lex_less2(const Point2& a, const Point2& b) {
  return a.x != b.x ? a.x < b.x : a.y < b.y;
}

/// Closed 2D segments pq and ab intersect.
template <class P>
Maybe segments_2d(const Point2& p, const Point2& q, const Point2& a, const Point2& b) {
  const SignSet o1 = P::orient2d(p, q, a), o2 = P::orient2d(p, q, b);
  const Maybe collinear = zero(o1) && zero(o2);
  Maybe result = Maybe::no();
  if (!collinear.certain()) {
    const SignSet o3 = P::orient2d(a, b, p), o4 = P::orient2d(a, b, q);
    result = !collinear && straddle(o1, o2) && straddle(o3, o4);
  }
  if (collinear.possible()) {
    // Collinear: the segments overlap iff their lexicographic intervals do (exact comparisons).
    const Point2 lo1 = lex_less2(q, p) ? q : p, hi1 = lex_less2(q, p) ? p : q;
    const Point2 lo2 = lex_less2(b, a) ? b : a, hi2 = lex_less2(b, a) ? a : b;
    const Point2 lo = lex_less2(lo1, lo2) ? lo2 : lo1;
    const Point2 hi = lex_less2(hi1, hi2) ? hi1 : hi2;
    result = result || (collinear && Maybe::of(!lex_less2(hi, lo)));
  }
  return result;
}

/// Point p in the closed 2D triangle abc of orientation `o` (certainly not zero).
template <class P>
Maybe point_in_triangle_2d(const Point2& p, const Point2& a, const Point2& b, const Point2& c,
                           SignSet o) {
  const SignSet s1 = P::orient2d(a, b, p), s2 = P::orient2d(b, c, p), s3 = P::orient2d(c, a, p);
  if (pos(o).certain()) return ge0(s1) && ge0(s2) && ge0(s3);
  return le0(s1) && le0(s2) && le0(s3);
}

/// Closed segment pq and closed triangle abc, all four coplanar.
template <class P>
Maybe segment_triangle_coplanar(const Point3& p, const Point3& q, const Point3& a,
                                const Point3& b, const Point3& c) {
  SignSet o;
  const int axis = projection_axis<P>(a, b, c, o);
  if (axis < 0) return {true, true};
  const Point2 p2 = drop(p, axis), q2 = drop(q, axis);
  const Point2 a2 = drop(a, axis), b2 = drop(b, axis), c2 = drop(c, axis);
  Maybe r = point_in_triangle_2d<P>(p2, a2, b2, c2, o);
  if (r.certain()) return r;
  r = r || point_in_triangle_2d<P>(q2, a2, b2, c2, o);
  if (r.certain()) return r;
  r = r || segments_2d<P>(p2, q2, a2, b2);
  if (r.certain()) return r;
  r = r || segments_2d<P>(p2, q2, b2, c2);
  if (r.certain()) return r;
  return r || segments_2d<P>(p2, q2, c2, a2);
}

/// Closed segment pq meets closed triangle abc (no shared vertices).
template <class P>
Maybe segment_triangle_closed(const Point3& p, const Point3& q, const Point3& a, const Point3& b,
                              const Point3& c) {
  const SignSet op = P::orient3d(a, b, c, p), oq = P::orient3d(a, b, c, q);
  const Maybe same_side = (pos(op) && pos(oq)) || (neg(op) && neg(oq));
  if (same_side.certain()) return Maybe::no();
  const Maybe coplanar = zero(op) && zero(oq);
  Maybe result = Maybe::no();
  if (!coplanar.certain()) {
    const SignSet s1 = P::orient3d(p, q, a, b), s2 = P::orient3d(p, q, b, c),
                  s3 = P::orient3d(p, q, c, a);
    const Maybe pierce = (ge0(s1) && ge0(s2) && ge0(s3)) || (le0(s1) && le0(s2) && le0(s3));
    result = !same_side && !coplanar && pierce;
  }
  if (coplanar.possible() && !result.certain())
    result = result || (coplanar && segment_triangle_coplanar<P>(p, q, a, b, c));
  return result;
}

/// Segment (s, o) and triangle (s, b, c) share the vertex s: they conflict iff o is coplanar
/// with the triangle and the direction s->o lies in the triangle's closed angle at s.
template <class P>
Maybe segment_triangle_one_shared(const Point3& s, const Point3& o, const Point3& b,
                                  const Point3& c) {
  const Maybe coplanar = zero(P::orient3d(s, b, c, o));
  if (!coplanar.possible()) return Maybe::no();
  SignSet orient;
  const int axis = projection_axis<P>(s, b, c, orient);
  if (axis < 0) return coplanar;
  const Point2 s2 = drop(s, axis), o2 = drop(o, axis), b2 = drop(b, axis), c2 = drop(c, axis);
  const SignSet t1 = P::orient2d(s2, b2, o2), t2 = P::orient2d(s2, c2, o2);
  const Maybe cone = pos(orient).certain() ? (ge0(t1) && le0(t2)) : (le0(t1) && ge0(t2));
  return coplanar && cone;
}

template <class P>
Maybe segment_triangle(const Vertex& p, const Vertex& q, const Vertex& a, const Vertex& b,
                       const Vertex& c) {
  const std::array<const Vertex*, 3> t{&a, &b, &c};
  int sp = -1, sq = -1;
  for (int i = 0; i < 3; ++i) {
    if (t[i]->id == p.id) sp = i;
    if (t[i]->id == q.id) sq = i;
  }
  if (sp >= 0 && sq >= 0) return Maybe::no();  // the segment is an edge of the triangle
  if (sp < 0 && sq < 0) return segment_triangle_closed<P>(p.p, q.p, a.p, b.p, c.p);
  const int s = sp >= 0 ? sp : sq;
  const Vertex& other = sp >= 0 ? q : p;
  return segment_triangle_one_shared<P>(t[s]->p, other.p, t[(s + 1) % 3]->p, t[(s + 2) % 3]->p);
}

/// Every vertex of w not marked in skip lies strictly on one side of the plane of abc.
template <class P>
Maybe strictly_one_side(const Point3& a, const Point3& b, const Point3& c,
                        const std::array<const Vertex*, 3>& w, const std::array<bool, 3>& skip) {
  Maybe all_pos = Maybe::yes(), all_neg = Maybe::yes();
  for (int i = 0; i < 3; ++i) {
    if (skip[i]) continue;
    const SignSet o = P::orient3d(a, b, c, w[i]->p);
    all_pos = all_pos && pos(o);
    all_neg = all_neg && neg(o);
    if (!all_pos.possible() && !all_neg.possible()) break;
  }
  return all_pos || all_neg;
}

template <class P>
Maybe triangle_triangle(const std::array<const Vertex*, 3>& t1,
                        const std::array<const Vertex*, 3>& t2) {
  std::array<bool, 3> shared1{}, shared2{};
  int nshared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t1[i]->id == t2[j]->id) {
        shared1[i] = shared2[j] = true;
        ++nshared;
      }
  if (nshared >= 3) return Maybe::no();
  if (nshared == 2) {
    int u = 0;
    while (!shared1[u] || !shared1[(u + 1) % 3]) ++u;  // t1 = (u, v, c), edge uv shared
    const Point3& up = t1[u]->p;
    const Point3& vp = t1[(u + 1) % 3]->p;
    const Point3& cp = t1[(u + 2) % 3]->p;
    int k = 0;
    while (shared2[k]) ++k;
    const Point3& dp = t2[k]->p;
    const Maybe coplanar = zero(P::orient3d(up, vp, cp, dp));
    if (!coplanar.possible()) return Maybe::no();
    SignSet sc;
    const int axis = projection_axis<P>(up, vp, cp, sc);
    if (axis < 0) return coplanar;
    const SignSet sd = P::orient2d(drop(up, axis), drop(vp, axis), drop(dp, axis));
    return coplanar && (pos(sc).certain() ? pos(sd) : neg(sd));
  }
  if (strictly_one_side<P>(t1[0]->p, t1[1]->p, t1[2]->p, t2, shared2).certain())
    return Maybe::no();
  if (strictly_one_side<P>(t2[0]->p, t2[1]->p, t2[2]->p, t1, shared1).certain())
    return Maybe::no();
  Maybe r = Maybe::no();
  for (int i = 0; i < 3 && !r.certain(); ++i) {
    r = r || segment_triangle<P>(*t1[i], *t1[(i + 1) % 3], *t2[0], *t2[1], *t2[2]);
    if (r.certain()) break;
    r = r || segment_triangle<P>(*t2[i], *t2[(i + 1) % 3], *t1[0], *t1[1], *t1[2]);
  }
  return r;
}

/// The orientation of tetrahedron t with vertex i replaced by x (x's barycentric numerator i).
template <class P>
SignSet barycentric(const std::array<const Vertex*, 4>& t, int i, const Point3& x) {
  std::array<const Point3*, 4> v{&t[0]->p, &t[1]->p, &t[2]->p, &t[3]->p};
  v[i] = &x;
  return P::orient3d(*v[0], *v[1], *v[2], *v[3]);
}

template <class P>
Maybe point_in_tetrahedron(const Vertex& x, const std::array<const Vertex*, 4>& t) {
  for (const Vertex* v : t)
    if (v->id == x.id) return Maybe::no();
  Maybe in = Maybe::yes();
  for (int i = 0; i < 4 && in.possible(); ++i) in = in && ge0(barycentric<P>(t, i, x.p));
  return in;
}

/// A positively oriented tetrahedron t set up for tests against many triangles: the planes of
/// its faces are computed once (filter::plane), and side(i, x), the sign of barycentric<P>(t, i,
/// x), costs a dot product where the filter decides.
template <class P>
class TetrahedronTriangles {
 public:
  explicit TetrahedronTriangles(const std::array<const Vertex*, 4>& t)
      : t_{*t[0], *t[1], *t[2], *t[3]} {
    for (int i = 0; i < 4; ++i) planes_[i] = filter::plane(at(i, 0), at(i, 1), at(i, 2));
  }

  SignSet side(int i, const Point3& x) const {
    return P::orient3d(planes_[i], at(i, 0), at(i, 1), at(i, 2), x);
  }

  /// The tetrahedron against triangle f.
  Maybe triangle(const std::array<const Vertex*, 3>& f) const {
    std::array<int, 3> shared{-1, -1, -1};  // for each triangle vertex, its index in t or -1
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i)
        if (f[j]->id == t_[i].id) shared[j] = i;
    if (shared[0] >= 0 && shared[1] >= 0 && shared[2] >= 0) return Maybe::no();  // a face of t

    // Separation by one face plane; the same signs tell whether a triangle vertex is inside.
    // Signs are computed on demand: a separating face usually shows after one or two of them.
    // The face opposite vertex 3 goes first (the advancing front passes its base face there).
    std::array<std::array<SignSet, 4>, 3> bary{};
    std::array<std::array<bool, 4>, 3> known{};
    auto sign = [&](int j, int i) __attribute__((always_inline)) -> SignSet {
      if (!known[j][i]) {
        known[j][i] = true;
        bary[j][i] = shared[j] >= 0 ? SignSet::of(shared[j] == i ? Sign::Positive : Sign::Zero)
                                    : side(i, f[j]->p);
      }
      return bary[j][i];
    };
    for (int i : {3, 0, 1, 2}) {
      Maybe outside = Maybe::yes();
      for (int j = 0; j < 3 && outside.certain(); ++j)
        outside = outside && (shared[j] >= 0 ? Maybe::of(shared[j] != i) : neg(sign(j, i)));
      if (outside.certain()) return Maybe::no();
    }
    Maybe r = Maybe::no();
    for (int j = 0; j < 3; ++j) {
      if (shared[j] >= 0) continue;
      r = r || (ge0(sign(j, 0)) && ge0(sign(j, 1)) && ge0(sign(j, 2)) && ge0(sign(j, 3)));
      if (r.certain()) return r;
    }
    // Triangle edges against the faces of t (face i is opposite vertex i; an edge with both
    // ends strictly on one side of its plane misses it), then edges of t against the triangle.
    static constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const SignSet s0 = sign(j, i), s1 = sign((j + 1) % 3, i);
        if ((pos(s0) && pos(s1)).certain() || (neg(s0) && neg(s1)).certain()) continue;
        const auto& face = kFaces[i];
        r = r || segment_triangle<P>(*f[j], *f[(j + 1) % 3], t_[face[0]], t_[face[1]],
                                     t_[face[2]]);
        if (r.certain()) return r;
      }
    // The tet's vertices against the triangle's plane (a vertex of both is on it): an edge with
    // both ends strictly on one side misses the triangle.
    const filter::Plane fp = filter::plane(f[0]->p, f[1]->p, f[2]->p);
    std::array<SignSet, 4> above;
    for (int i = 0; i < 4; ++i)
      above[i] = shared[0] == i || shared[1] == i || shared[2] == i
                     ? SignSet::of(Sign::Zero)
                     : P::orient3d(fp, f[0]->p, f[1]->p, f[2]->p, t_[i].p);
    static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& e : kEdges) {
      const SignSet s0 = above[e[0]], s1 = above[e[1]];
      if ((pos(s0) && pos(s1)).certain() || (neg(s0) && neg(s1)).certain()) continue;
      r = r || segment_triangle<P>(t_[e[0]], t_[e[1]], *f[0], *f[1], *f[2]);
      if (r.certain()) return r;
    }
    return r;
  }

 private:
  // Face i's vertices (those other than vertex i), ordered so that orient3d(face, x) is the
  // orientation of t with vertex i replaced by x.
  static constexpr int kIn[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
  const Point3& at(int i, int k) const { return t_[kIn[i][k]].p; }
  std::array<Vertex, 4> t_;
  std::array<filter::Plane, 4> planes_;
};

template <class P>
Maybe tetrahedron_triangle(const std::array<const Vertex*, 4>& t,
                           const std::array<const Vertex*, 3>& f) {
  return TetrahedronTriangles<P>(t).triangle(f);
}

}  // namespace intersect_detail

// ---------------------------------------------------------------------------------------------
// The public tests: true means "conflict" (exactly for Exact, possibly for Failsafe).

template <class P>
bool segment_triangle_conflict(const Vertex& p, const Vertex& q, const Vertex& a,
                               const Vertex& b, const Vertex& c) {
  return intersect_detail::segment_triangle<P>(p, q, a, b, c).possible();
}

template <class P>
bool triangle_triangle_conflict(const Vertex& a, const Vertex& b, const Vertex& c,
                                const Vertex& d, const Vertex& e, const Vertex& f) {
  return intersect_detail::triangle_triangle<P>({&a, &b, &c}, {&d, &e, &f}).possible();
}

/// Triangle def against the positively oriented tetrahedron abcd.
template <class P>
bool tetrahedron_triangle_conflict(const Vertex& a, const Vertex& b, const Vertex& c,
                                   const Vertex& d, const Vertex& e, const Vertex& f,
                                   const Vertex& g) {
  return intersect_detail::tetrahedron_triangle<P>({&a, &b, &c, &d}, {&e, &f, &g}).possible();
}

/// The positively oriented tetrahedron abcd against many triangles: tetrahedron_triangle_conflict
/// with the planes of the tetrahedron's faces set up once.
template <class P>
class TetrahedronConflicts {
 public:
  TetrahedronConflicts(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d)
      : t_({&a, &b, &c, &d}) {}
  /// Triangle efg conflicts with the tetrahedron.
  bool operator()(const Vertex& e, const Vertex& f, const Vertex& g) const {
    return t_.triangle({&e, &f, &g}).possible();
  }

 private:
  intersect_detail::TetrahedronTriangles<P> t_;
};

/// x lies in the closed, positively oriented tetrahedron abcd and is not one of its vertices.
template <class P>
bool point_in_tetrahedron(const Vertex& x, const Vertex& a, const Vertex& b, const Vertex& c,
                          const Vertex& d) {
  return intersect_detail::point_in_tetrahedron<P>(x, {&a, &b, &c, &d}).possible();
}

// ---------------------------------------------------------------------------------------------
// Run-time choice of the policy, by the names used in config files.

enum class PolicyKind { Exact, Failsafe };

inline PolicyKind policy_from_name(std::string_view name) {
  if (name == Exact::name) return PolicyKind::Exact;
  if (name == Failsafe::name) return PolicyKind::Failsafe;
  throw std::invalid_argument("unknown predicate policy '" + std::string(name) +
                              "' (expected 'exact' or 'failsafe')");
}

inline std::string_view name(PolicyKind k) {
  return k == PolicyKind::Exact ? Exact::name : Failsafe::name;
}

/// Calls f with the policy type chosen by k: f(Exact{}) or f(Failsafe{}).
template <class F>
decltype(auto) with_policy(PolicyKind k, F&& f) {
  if (k == PolicyKind::Exact) return f(Exact{});
  return f(Failsafe{});
}

}  // namespace tetfront
