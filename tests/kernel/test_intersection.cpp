// Intersection tests: the exact policy against CGAL's exact intersections (with the meaning of
// shared vertices applied to CGAL's result), and the failsafe policy against the exact one: it
// must never miss a conflict, and its false-positive rate is reported.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "check/generators.hpp"
#include "support/random.hpp"
#include "tetfront/kernel/intersection.hpp"

namespace tetfront {
namespace {

using test::seeded_rng;
using check::uniform;
using check::uniform_int;
using Rng = std::mt19937_64;

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using EP3 = Epeck::Point_3;
using ESeg = Epeck::Segment_3;
using ETri = Epeck::Triangle_3;
using ETet = Epeck::Tetrahedron_3;

EP3 ep(const Vertex& v) { return {v.p.x, v.p.y, v.p.z}; }

int shared_count(std::initializer_list<const Vertex*> x, std::initializer_list<const Vertex*> y) {
  int n = 0;
  for (const Vertex* a : x)
    for (const Vertex* b : y) n += a->id == b->id;
  return n;
}

/// Conflict from CGAL's exact intersection object: more than the hull of the shared vertices.
template <class Result>
bool beyond_shared(const Result& res, int nshared, const std::vector<EP3>& shared) {
  if (!res) return false;
  if (boost::get<EP3>(&*res)) return nshared == 0;
  if (const ESeg* s = boost::get<ESeg>(&*res)) {
    if (nshared < 2) return true;
    return !((s->source() == shared[0] && s->target() == shared[1]) ||
             (s->source() == shared[1] && s->target() == shared[0]));
  }
  return true;  // a triangle or a polygon
}

std::vector<EP3> shared_points(std::initializer_list<const Vertex*> x,
                               std::initializer_list<const Vertex*> y) {
  std::vector<EP3> out;
  for (const Vertex* a : x)
    for (const Vertex* b : y)
      if (a->id == b->id) out.push_back(ep(*a));
  return out;
}

bool oracle_segment_triangle(const Vertex& p, const Vertex& q, const Vertex& a, const Vertex& b,
                             const Vertex& c) {
  const int n = shared_count({&p, &q}, {&a, &b, &c});
  if (n == 2) return false;
  const ESeg s(ep(p), ep(q));
  const ETri t(ep(a), ep(b), ep(c));
  if (n == 0) return CGAL::do_intersect(s, t);
  return beyond_shared(CGAL::intersection(s, t), n, shared_points({&p, &q}, {&a, &b, &c}));
}

bool oracle_triangle_triangle(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d,
                              const Vertex& e, const Vertex& f) {
  const int n = shared_count({&a, &b, &c}, {&d, &e, &f});
  if (n == 3) return false;
  const ETri t1(ep(a), ep(b), ep(c)), t2(ep(d), ep(e), ep(f));
  if (n == 0) return CGAL::do_intersect(t1, t2);
  return beyond_shared(CGAL::intersection(t1, t2), n, shared_points({&a, &b, &c}, {&d, &e, &f}));
}

bool oracle_tetrahedron_triangle(const Vertex& a, const Vertex& b, const Vertex& c,
                                 const Vertex& d, const Vertex& e, const Vertex& f,
                                 const Vertex& g) {
  const int n = shared_count({&a, &b, &c, &d}, {&e, &f, &g});
  if (n == 3) return false;
  const ETet t(ep(a), ep(b), ep(c), ep(d));
  const ETri tri(ep(e), ep(f), ep(g));
  if (n == 0) return CGAL::do_intersect(t, tri);
  return beyond_shared(CGAL::intersection(t, tri), n,
                       shared_points({&a, &b, &c, &d}, {&e, &f, &g}));
}

bool oracle_point_in_tetrahedron(const Vertex& x, const Vertex& a, const Vertex& b,
                                 const Vertex& c, const Vertex& d) {
  if (shared_count({&x}, {&a, &b, &c, &d}) > 0) return false;
  return !ETet(ep(a), ep(b), ep(c), ep(d)).has_on_unbounded_side(ep(x));
}

// ---------------------------------------------------------------------------------------------
// Configurations: small integer grids make coplanar, collinear and touching cases common;
// ulp jiggles make them nearly so; uniform points are the generic case.

struct Gen {
  Rng rng;
  std::uint64_t next_id = 0;
  int mode = 0;  // 0 grid, 1 grid + ulp jiggle, 2 uniform

  Vertex vertex() {
    Point3 p;
    if (mode == 2) {
      p = {uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
    } else {
      p = {double(uniform_int(rng, 1, 4)), double(uniform_int(rng, 1, 4)),
           double(uniform_int(rng, 1, 4))};
      if (mode == 1) p = {check::jiggle(rng, p.x), check::jiggle(rng, p.y), check::jiggle(rng, p.z)};
    }
    return {p, next_id++};
  }
  /// A fresh vertex, or (with probability share) one of `pool`.
  Vertex maybe_shared(const std::vector<Vertex>& pool, double share) {
    if (!pool.empty() && uniform(rng, 0, 1) < share)
      return pool[uniform_int(rng, 0, int(pool.size()) - 1)];
    return vertex();
  }
  void new_mode() { mode = uniform_int(rng, 0, 2); }
};

bool degenerate_triangle(const Vertex& a, const Vertex& b, const Vertex& c) {
  const ETri t(ep(a), ep(b), ep(c));
  return t.is_degenerate();
}

bool distinct_ids(std::initializer_list<const Vertex*> v) {
  for (auto i = v.begin(); i != v.end(); ++i)
    for (auto j = std::next(i); j != v.end(); ++j)
      if ((*i)->id == (*j)->id) return false;
  return true;
}

/// Ids are identities: two vertices with equal coordinates but different ids are different
/// vertices that touch. Keep the precondition "equal ids mean equal coordinates" (always true
/// here) and avoid degenerate simplices.
struct Counts {
  std::size_t cases = 0, conflicts = 0, mismatches = 0, missed = 0, false_positives = 0;
  void print(const char* what) const {
    std::cout << "[ tally    ] " << what << ": " << cases << " cases, " << conflicts
              << " conflicts, " << mismatches << " mismatches with the oracle\n";
  }
};

constexpr std::size_t kOracleCases = 150'000;

TEST(Intersection, SegmentTriangleExactMatchesOracle) {
  Gen g{seeded_rng(21)};
  Counts c;
  while (c.cases < kOracleCases) {
    g.new_mode();
    const Vertex a = g.vertex(), b = g.vertex(), t = g.vertex();
    if (degenerate_triangle(a, b, t)) continue;
    const std::vector<Vertex> pool{a, b, t};
    const Vertex p = g.maybe_shared(pool, 0.3), q = g.maybe_shared(pool, 0.3);
    if (p.id == q.id || p.p == q.p) continue;
    ++c.cases;
    const bool ours = segment_triangle_conflict<Exact>(p, q, a, b, t);
    const bool truth = oracle_segment_triangle(p, q, a, b, t);
    c.conflicts += truth;
    if (ours != truth && ++c.mismatches <= 5)
      ADD_FAILURE() << "segment (" << p.p.x << "," << p.p.y << "," << p.p.z << ")-(" << q.p.x
                    << "," << q.p.y << "," << q.p.z << ") ours " << ours << " oracle " << truth;
  }
  c.print("segment-triangle");
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_GT(c.conflicts, c.cases / 20);
}

TEST(Intersection, TriangleTriangleExactMatchesOracle) {
  Gen g{seeded_rng(22)};
  Counts c;
  while (c.cases < kOracleCases) {
    g.new_mode();
    const Vertex a = g.vertex(), b = g.vertex(), t = g.vertex();
    if (degenerate_triangle(a, b, t)) continue;
    const std::vector<Vertex> pool{a, b, t};
    const Vertex d = g.maybe_shared(pool, 0.4), e = g.maybe_shared(pool, 0.4),
                 f = g.maybe_shared(pool, 0.2);
    if (!distinct_ids({&d, &e, &f}) || degenerate_triangle(d, e, f)) continue;
    ++c.cases;
    const bool ours = triangle_triangle_conflict<Exact>(a, b, t, d, e, f);
    const bool truth = oracle_triangle_triangle(a, b, t, d, e, f);
    c.conflicts += truth;
    if (ours != truth && ++c.mismatches <= 5)
      ADD_FAILURE() << "triangle pair with " << shared_count({&a, &b, &t}, {&d, &e, &f})
                    << " shared: ours " << ours << " oracle " << truth;
  }
  c.print("triangle-triangle");
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_GT(c.conflicts, c.cases / 20);
}

/// A positively oriented, non-degenerate tetrahedron.
bool make_tet(Gen& g, std::array<Vertex, 4>& t) {
  for (auto& v : t) v = g.vertex();
  const Sign s = orient3d(t[0].p, t[1].p, t[2].p, t[3].p);
  if (s == Sign::Zero) return false;
  if (s == Sign::Negative) std::swap(t[0], t[1]);
  return true;
}

TEST(Intersection, TetrahedronTriangleExactMatchesOracle) {
  Gen g{seeded_rng(23)};
  Counts c;
  while (c.cases < kOracleCases / 2) {
    g.new_mode();
    std::array<Vertex, 4> t;
    if (!make_tet(g, t)) continue;
    const std::vector<Vertex> pool(t.begin(), t.end());
    const Vertex e = g.maybe_shared(pool, 0.35), f = g.maybe_shared(pool, 0.35),
                 h = g.maybe_shared(pool, 0.2);
    if (!distinct_ids({&e, &f, &h}) || degenerate_triangle(e, f, h)) continue;
    ++c.cases;
    const bool ours = tetrahedron_triangle_conflict<Exact>(t[0], t[1], t[2], t[3], e, f, h);
    const bool truth = oracle_tetrahedron_triangle(t[0], t[1], t[2], t[3], e, f, h);
    c.conflicts += truth;
    if (ours != truth && ++c.mismatches <= 5)
      ADD_FAILURE() << "tet-triangle with "
                    << shared_count({&t[0], &t[1], &t[2], &t[3]}, {&e, &f, &h})
                    << " shared: ours " << ours << " oracle " << truth;
  }
  c.print("tetrahedron-triangle");
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_GT(c.conflicts, c.cases / 20);
}

TEST(Intersection, PointInTetrahedronExactMatchesOracle) {
  Gen g{seeded_rng(24)};
  Counts c;
  while (c.cases < kOracleCases) {
    g.new_mode();
    std::array<Vertex, 4> t;
    if (!make_tet(g, t)) continue;
    const std::vector<Vertex> pool(t.begin(), t.end());
    const Vertex x = g.maybe_shared(pool, 0.1);
    ++c.cases;
    const bool ours = point_in_tetrahedron<Exact>(x, t[0], t[1], t[2], t[3]);
    const bool truth = oracle_point_in_tetrahedron(x, t[0], t[1], t[2], t[3]);
    c.conflicts += truth;
    c.mismatches += ours != truth;
  }
  c.print("point-in-tetrahedron");
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_GT(c.conflicts, c.cases / 50);
}

// Hand-made cases whose answer is known without an oracle.
TEST(Intersection, SharedEdgeAndVertexCases) {
  const Vertex a{{0, 0, 0}, 0}, b{{1, 0, 0}, 1}, c{{0, 1, 0}, 2}, d{{1, 1, 0}, 3},
      e{{0, 0, 1}, 4}, m{{0.25, 0.25, 0}, 5};
  // Two front triangles sharing edge bc, coplanar, on opposite sides: no conflict.
  EXPECT_FALSE(triangle_triangle_conflict<Exact>(a, b, c, b, d, c));
  // Folded onto the same side: conflict.
  const Vertex d2{{0.5, 0.1, 0}, 6};
  EXPECT_TRUE(triangle_triangle_conflict<Exact>(a, b, c, b, d2, c));
  // Sharing only vertex a, perpendicular: touch at a only.
  EXPECT_FALSE(triangle_triangle_conflict<Exact>(a, b, c, a, e, Vertex{{-1, -1, 0.5}, 7}));
  // A segment from a into the triangle's angle at a, in its plane: conflict.
  EXPECT_TRUE(segment_triangle_conflict<Exact>(a, Vertex{{0.3, 0.3, 0}, 8}, a, b, c));
  // Along the edge ab beyond b: it overlaps ab, conflict.
  EXPECT_TRUE(segment_triangle_conflict<Exact>(a, Vertex{{2, 0, 0}, 9}, a, b, c));
  // Away from the angle in the plane: no conflict.
  EXPECT_FALSE(segment_triangle_conflict<Exact>(a, Vertex{{-1, -0.5, 0}, 10}, a, b, c));
  // An edge of the triangle is no conflict; the same points with other ids touch.
  EXPECT_FALSE(segment_triangle_conflict<Exact>(a, b, a, b, c));
  EXPECT_TRUE(segment_triangle_conflict<Exact>(Vertex{a.p, 11}, Vertex{b.p, 12}, a, b, c));
  // The point m is inside the closed triangle abc, a face of tet abce... (positively oriented).
  ASSERT_EQ(orient3d(a.p, b.p, c.p, e.p), Sign::Positive);
  EXPECT_TRUE(point_in_tetrahedron<Exact>(m, a, b, c, e));
  EXPECT_FALSE(point_in_tetrahedron<Exact>(a, a, b, c, e));
  // A triangle through the tet's interior whose vertices are all outside.
  const Vertex p{{-1, 0.2, 0.2}, 13}, q{{2, 0.2, 0.2}, 14}, r{{0.2, 5, 0.2}, 15};
  EXPECT_TRUE(tetrahedron_triangle_conflict<Exact>(a, b, c, e, p, q, r));
  // A face of the tet is no conflict; the neighbour across a face is none either.
  EXPECT_FALSE(tetrahedron_triangle_conflict<Exact>(a, b, c, e, a, c, b));
  const Vertex below{{0.2, 0.2, -1}, 16};
  EXPECT_FALSE(tetrahedron_triangle_conflict<Exact>(a, b, c, e, a, b, below));
}

TEST(Intersection, PolicyByName) {
  EXPECT_EQ(policy_from_name("exact"), PolicyKind::Exact);
  EXPECT_EQ(policy_from_name("failsafe"), PolicyKind::Failsafe);
  EXPECT_THROW(policy_from_name("fast"), std::invalid_argument);
  const Vertex a{{0, 0, 0}, 0}, b{{1, 0, 0}, 1}, c{{0, 1, 0}, 2};
  const Vertex p{{0.2, 0.2, -1}, 3}, q{{0.2, 0.2, 1}, 4};
  for (auto k : {PolicyKind::Exact, PolicyKind::Failsafe})
    EXPECT_TRUE(with_policy(k, [&](auto policy) {
      return segment_triangle_conflict<decltype(policy)>(p, q, a, b, c);
    }));
}

// The failsafe policy counts its calls: decided by the filter, or uncertain (a point one ulp off
// a plane through three others, which no error bound can separate from the plane); the exact
// policy never counts an uncertain call.
TEST(Intersection, FailsafeCountsItsUncertainCalls) {
  const Point3 a{0.1, 0.2, 0.3}, b{1.7, 0.4, 0.9}, c{0.3, 1.9, 0.6};
  const Point3 on{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
  const Point3 off{on.x, on.y, on.z + 1};
  reset_predicate_stats();
  EXPECT_EQ(Failsafe::orient3d(a, b, c, off).bits, SignSet::of(orient3d(a, b, c, off)).bits);
  EXPECT_EQ(Failsafe::orient3d(a, b, c, on).bits, SignSet::any().bits);
  const filter::Plane s = filter::plane(a, b, c);
  EXPECT_EQ(Failsafe::orient3d(s, a, b, c, on).bits, SignSet::any().bits);
  const PredicateStats& st = predicate_stats();
  const auto exact_filter = st.at(PredicateKind::Orient3d, Layer::Filter);  // orient3d() above
  EXPECT_EQ(st.at(PredicateKind::Orient3d, Layer::Uncertain), 2u);
  EXPECT_EQ(exact_filter, 2u);  // Failsafe's certain call and the exact oracle's
  reset_predicate_stats();
  EXPECT_NE(Exact::orient3d(a, b, c, on).bits, SignSet::any().bits);
  EXPECT_EQ(predicate_stats().at(PredicateKind::Orient3d, Layer::Uncertain), 0u);
  EXPECT_EQ(predicate_stats().calls(PredicateKind::Orient3d), 1u);
}

// The failsafe policy never misses a conflict the exact one finds: 10^6 mixed cases, most of
// them on grids (touching, coplanar) or one ulp from them.
TEST(Intersection, FailsafeNeverMissesAConflict) {
  Gen g{seeded_rng(25)};
  std::array<Counts, 4> c;  // segment-triangle, triangle-triangle, tet-triangle, point-in-tet
  std::array<Counts, 4> uniform_c;
  std::size_t total = 0;
  auto tally = [&](int kind, bool exact, bool failsafe) {
    Counts& k = g.mode == 2 ? uniform_c[kind] : c[kind];
    ++k.cases;
    k.conflicts += exact;
    k.missed += exact && !failsafe;
    k.false_positives += failsafe && !exact;
    ++total;
  };
  while (total < 1'000'000) {
    g.new_mode();
    std::array<Vertex, 4> t;
    if (!make_tet(g, t)) continue;
    const std::vector<Vertex> pool(t.begin(), t.end());
    const Vertex e = g.maybe_shared(pool, 0.3), f = g.maybe_shared(pool, 0.3),
                 h = g.maybe_shared(pool, 0.15);
    if (!distinct_ids({&e, &f, &h}) || degenerate_triangle(e, f, h)) continue;
    if (e.p == f.p) continue;
    tally(0, segment_triangle_conflict<Exact>(e, f, t[0], t[1], t[2]),
          segment_triangle_conflict<Failsafe>(e, f, t[0], t[1], t[2]));
    tally(1, triangle_triangle_conflict<Exact>(t[0], t[1], t[2], e, f, h),
          triangle_triangle_conflict<Failsafe>(t[0], t[1], t[2], e, f, h));
    tally(2, tetrahedron_triangle_conflict<Exact>(t[0], t[1], t[2], t[3], e, f, h),
          tetrahedron_triangle_conflict<Failsafe>(t[0], t[1], t[2], t[3], e, f, h));
    tally(3, point_in_tetrahedron<Exact>(h, t[0], t[1], t[2], t[3]),
          point_in_tetrahedron<Failsafe>(h, t[0], t[1], t[2], t[3]));
  }
  const char* names[] = {"segment-triangle", "triangle-triangle", "tetrahedron-triangle",
                         "point-in-tetrahedron"};
  for (int k = 0; k < 4; ++k) {
    for (const auto* set : {&c[k], &uniform_c[k]}) {
      const double non = double(set->cases - set->conflicts);
      std::cout << "[ failsafe ] " << names[k] << (set == &c[k] ? " (grid/ulp)" : " (uniform)")
                << ": " << set->cases << " cases, " << set->conflicts << " conflicts, missed "
                << set->missed << ", false-positive rate "
                << (non > 0 ? double(set->false_positives) / non : 0.0) << "\n";
      EXPECT_EQ(set->missed, 0u) << names[k];
    }
    // On generic inputs the filter almost always certifies: false positives stay rare.
    const double non = double(uniform_c[k].cases - uniform_c[k].conflicts);
    EXPECT_LT(double(uniform_c[k].false_positives), 1e-3 * non + 1) << names[k];
  }
}

}  // namespace
}  // namespace tetfront
