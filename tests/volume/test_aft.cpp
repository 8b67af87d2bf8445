// The advancing front: every result is a certified partial mesh (tets plus leftover front bound
// the input exactly), for both predicate policies; labels are kept; runs are deterministic; with
// its stars and repairs it closes the fronts below completely, with no tet worse than the first
// round's quality while the repairs are strict.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/mesh/surface_check.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/aft.hpp"
#include "support/meshes.hpp"

namespace tetfront {
namespace {

struct Outcome {
  VolumeResult r;
  Certificate c;
  QualityReport q;
};

Outcome mesh(const TriangleSoup& s, AftOptions o) {
  Outcome out{mesh_aft(s, o), {}, {}};
  out.c = certify_partial(out.r.mesh, out.r.leftover, s);
  out.q = quality_report(out.r.mesh);
  return out;
}

/// The certificate's first problem, for a failure message.
std::string first_problem(const Certificate& c) { return c.problems.empty() ? "" : c.problems.front(); }

void report(const char* what, const TriangleSoup& s, const Outcome& x) {
  std::cout << "[ aft      ] " << what << ": N_F " << s.triangles.size() << ", N_T "
            << x.r.mesh.tets.size() << ", leftover " << x.r.leftover.triangles.size()
            << ", volume meshed " << x.c.volume / x.c.enclosed_volume << ", q_min " << x.q.q_min
            << ", rounds " << x.r.stats.at("rounds") << "\n";
}

class AftPolicies : public ::testing::TestWithParam<PolicyKind> {};

TEST_P(AftPolicies, StructuredCubeIsCertified) {
  const TriangleSoup box = make_box(5);
  AftOptions o;
  o.predicates = GetParam();
  o.size.k = 1.2;
  const Outcome x = mesh(box, o);
  report("box(5)", box, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  if (GetParam() == PolicyKind::Exact) {
    EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
    EXPECT_EQ(x.c.volume, x.c.enclosed_volume);
  } else {  // see StructuredCubeCloses
    EXPECT_LE(x.r.leftover.triangles.size(), box.triangles.size() / 10);
  }
  EXPECT_GE(x.q.q_min, o.min_quality);
}

TEST_P(AftPolicies, StructuredCubeCloses) {
  const TriangleSoup box = make_box(9);
  AftOptions o;
  o.predicates = GetParam();
  o.size.k = 1.2;
  const Outcome x = mesh(box, o);
  report("box(9)", box, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  if (GetParam() == PolicyKind::Exact) {
    EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  } else {
    // The failsafe filter calls every coplanar configuration uncertain, so on a structured
    // front it refuses more tets and may leave a little.
    EXPECT_LE(x.r.leftover.triangles.size(), box.triangles.size() / 20);
  }
  EXPECT_GE(x.q.q_min, o.min_quality);
  // Stars and repairs did the closing: the stuck places were there.
  EXPECT_GT(x.r.stats.at("stars") + x.r.stats.at("repairs"), 0);
}

// sphere(4) with k = 2 is coarser than its surface allows: the AFT leaves 14 faces. After the
// strict cycles, the repairs come to a cycle that opens the same cavity and leaves the same
// front as the one before; they stop there (21 cycles, not all 24, the same 7,338 tets).
TEST(Aft, RepairsStopAtARepeatedCycle) {
  const TriangleSoup s = make_icosphere(4);
  AftOptions o;
  o.size.k = 2.0;
  const Outcome x = mesh(s, o);
  report("sphere(4), k = 2", s, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_GT(x.r.leftover.triangles.size(), 0u);
  EXPECT_GT(x.r.stats.at("repairs"), o.strict_repairs);
  EXPECT_LT(x.r.stats.at("repairs"), o.repairs);
}

// A repair cycle whose front grows past max_repair_growth times the cavity it opened (plus the
// slack) is a cascade: the method ends there, over budget, with a certified partial mesh. On
// box(8), k = 1.2, at growth 1 and no slack the third cycle's front outgrows its cavity; at the
// defaults no cycle comes near the limit and the box is closed in 6 cycles.
TEST(Aft, ARepairCycleThatCascadesEndsTheMethod) {
  const TriangleSoup box = make_box(8);
  AftOptions o;
  o.size.k = 1.2;
  AftOptions tight = o;
  tight.max_repair_growth = 1;
  tight.repair_growth_slack = 0;
  const Outcome x = mesh(box, o), y = mesh(box, tight);
  report("box(8)", box, x);
  report("box(8), repair growth 1", box, y);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  EXPECT_EQ(x.r.stats.at("repair_cascade"), 0);
  EXPECT_EQ(x.r.stats.at("over_budget"), 0);
  EXPECT_TRUE(y.c.valid) << first_problem(y.c);
  EXPECT_EQ(y.r.stats.at("repair_cascade"), 1);
  EXPECT_EQ(y.r.stats.at("over_budget"), 1);
  EXPECT_GT(y.r.leftover.triangles.size(), 0u);
  EXPECT_LT(y.r.stats.at("repairs"), x.r.stats.at("repairs"));
}

// A strict repair cycle at the widest opening that opens the same cavity and leaves the same
// front as the one before would repeat itself to the last strict cycle: the relaxed cycles
// come next. A prism over 64 random points on a circle stalls so from its third strict cycle;
// skipping the repeats gives the same tets (in another order) with a fraction of the tests.
TEST(Aft, AStalledStrictCycleEndsTheStrictCycles) {
  const TriangleSoup s = test::random_fan_prism(64, 0.5, 2);
  AftOptions all;
  all.skip_stalled_strict = false;
  all.early_max_tests_per_step = 0;  // the repeats would run into it
  const Outcome x = mesh(s, AftOptions{}), y = mesh(s, all);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_TRUE(y.c.valid) << first_problem(y.c);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  EXPECT_EQ(y.r.leftover.triangles.size(), 0u);
  EXPECT_GT(y.r.stats.at("repairs"), all.strict_repairs);
  EXPECT_LT(x.r.stats.at("repairs"), 8);
  EXPECT_LT(2 * x.r.stats.at("conflict_tests"), y.r.stats.at("conflict_tests"));
  auto tets = [](const TetMesh& m) {
    std::vector<std::array<std::array<double, 3>, 4>> out;
    for (const auto& t : m.tets) {
      std::array<std::array<double, 3>, 4> c;
      for (int i = 0; i < 4; ++i) {
        const Point3& p = m.points[t[i].index()];
        c[i] = {p.x, p.y, p.z};
      }
      std::sort(c.begin(), c.end());
      out.push_back(c);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_TRUE(tets(x.r.mesh) == tets(y.r.mesh));
  EXPECT_FALSE(x.r.mesh.tets == y.r.mesh.tets);  // the order differs
}

TEST_P(AftPolicies, PlainMethodLeavesACertifiedPartialMesh) {
  // The paper's method alone (no stars, no repairs) stops where it is stuck; what it leaves
  // is still exactly the rest of the volume.
  const TriangleSoup box = make_box(9);
  AftOptions o;
  o.predicates = GetParam();
  o.size.k = 1.2;
  o.repairs = 0;
  o.star_faces = 0;
  o.strict_repairs = 0;
  const Outcome x = mesh(box, o);
  report("box(9), plain", box, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_EQ(x.r.stats.at("stars"), 0);
  EXPECT_GE(x.q.q_min, o.min_quality);
}

// The first round demands 0.05 (the default), not 0.1: the first stage leaves less to the
// repairs, and they take out fewer tets, while nearly every tet stays above 0.1 (box(13), k = 1.2:
// 236 faces left and 1,046 tets taken out against 288 and 3,706; 99.6% of tets above 0.1).
TEST(Aft, AMilderFirstRoundLeavesLessToTheRepairs) {
  const TriangleSoup box = make_box(13);
  AftOptions o;
  o.size.k = 1.2;
  AftOptions strict = o;
  strict.first_round_quality = 0.1;
  const Outcome x = mesh(box, o), y = mesh(box, strict);
  report("box(13), first round 0.05", box, x);
  report("box(13), first round 0.1", box, y);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_TRUE(y.c.valid) << first_problem(y.c);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  EXPECT_LT(x.r.stats.at("leftover_before_repairs"), y.r.stats.at("leftover_before_repairs"));
  EXPECT_LT(2 * x.r.stats.at("tets_removed"), y.r.stats.at("tets_removed"));
  EXPECT_GE(double(x.q.above[0]), 0.995 * double(x.r.mesh.tets.size()));  // q > 0.1
  EXPECT_GE(x.q.q_min, o.min_quality);
}

TEST_P(AftPolicies, SphereIsCertified) {
  const TriangleSoup s = make_icosphere(3);
  AftOptions o;
  o.predicates = GetParam();
  const Outcome x = mesh(s, o);
  report("sphere(3)", s, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  EXPECT_GE(x.q.q_min, o.first_round_quality);
}

TEST(Aft, SchoenhardtPolyhedronNeedsAndGetsASteinerPoint) {
  const TriangleSoup s = test::schoenhardt();
  ASSERT_EQ(s.triangles.size(), 8u);
  // No tet on the polyhedron's own vertices fits: every one of the 15 is outside or crosses it.
  AftOptions o;
  o.repairs = 0;
  o.star_faces = 0;
  o.closing = false;
  o.vicinity = 1e9;  // no new points: the finiteness rule turns every ideal point down
  const Outcome plain = mesh(s, o);
  EXPECT_TRUE(plain.c.valid) << first_problem(plain.c);
  EXPECT_EQ(plain.r.mesh.tets.size(), 0u);
  // The default method closes it.
  const Outcome x = mesh(s, AftOptions{});
  report("Schoenhardt", s, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  EXPECT_GT(x.r.mesh.points.size(), s.points.size());
  EXPECT_GE(x.q.q_min, AftOptions{}.min_quality);
}

INSTANTIATE_TEST_SUITE_P(Policies, AftPolicies,
                         ::testing::Values(PolicyKind::Exact, PolicyKind::Failsafe),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST(Aft, DeterministicBitForBit) {
  const TriangleSoup s = make_icosphere(2);
  AftOptions o;
  o.size.k = 1.3;
  const VolumeResult a = mesh_aft(s, o), b = mesh_aft(s, o);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i) EXPECT_EQ(a.mesh.points[i], b.mesh.points[i]);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  ASSERT_EQ(a.leftover.triangles.size(), b.leftover.triangles.size());
}

TEST(Aft, KeepsBoundaryLabels) {
  const TriangleSoup box = make_box(3);
  AftOptions o;
  const VolumeResult r = mesh_aft(box, o);
  // Every listed boundary triangle is an input triangle with the input's label.
  for (const Triangle& t : r.mesh.boundary) {
    const Point3 a = r.mesh.point(t.v[0]), b = r.mesh.point(t.v[1]), c = r.mesh.point(t.v[2]);
    const int face = a.x == 0 && b.x == 0 && c.x == 0   ? 1
                     : a.x == 1 && b.x == 1 && c.x == 1 ? 2
                     : a.y == 0 && b.y == 0 && c.y == 0 ? 3
                     : a.y == 1 && b.y == 1 && c.y == 1 ? 4
                     : a.z == 0 && b.z == 0 && c.z == 0 ? 5
                                                        : 6;
    EXPECT_EQ(t.label, face);
  }
  EXPECT_EQ(r.mesh.boundary.size() + 0, box.triangles.size() - [&] {
    std::size_t left_input = 0;
    for (const Triangle& t : r.leftover.triangles) left_input += t.label != 0;
    return left_input;
  }());
}

TEST(Aft, CavityBetweenNestedSurfaces) {
  // An outer box and an inner one facing into the cavity it bounds.
  TriangleSoup s = make_box(4);
  TriangleSoup inner = make_box(2);
  const std::size_t offset = s.points.size();
  for (const Point3& p : inner.points) s.points.push_back({0.3 + 0.4 * p.x, 0.3 + 0.4 * p.y, 0.3 + 0.4 * p.z});
  for (Triangle t : inner.triangles) {
    for (auto& v : t.v) v = VertexId(v.index() + offset);
    std::swap(t.v[1], t.v[2]);  // inward
    t.label = 7;
    s.triangles.push_back(t);
  }
  AftOptions o;
  const Outcome x = mesh(s, o);
  report("box with cavity", s, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_NEAR(x.c.enclosed_volume, 1 - 0.064, 1e-12);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
}

/// 4 sqrt(3) area / sum of squared edges: 1 for the equilateral triangle.
double triangle_quality(const Point3& a, const Point3& b, const Point3& c) {
  const Point3 u{b.x - a.x, b.y - a.y, b.z - a.z}, v{c.x - a.x, c.y - a.y, c.z - a.z};
  const Point3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  const double area = 0.5 * std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  auto d2 = [](const Point3& p, const Point3& q) {
    return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z);
  };
  return 4 * std::sqrt(3.0) * area / (d2(a, b) + d2(b, c) + d2(c, a));
}

TEST(Aft, ANeedleFaceGetsItsBestTetNotTheFallback) {
  // One tet whose bottom face is a cap (its third vertex 0.004 off the long edge): its quality
  // is below min_quality, and no other tet fills the volume. With absolute thresholds the
  // method leaves the whole front; the face's own shape scales its thresholds (shape_scale).
  TriangleSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.004, 0}, {0.5, 0.3, 0.8}};
  s.triangles = {{{VertexId(0), VertexId(2), VertexId(1)}, 1}, {{VertexId(0), VertexId(1), VertexId(3)}, 1},
                 {{VertexId(1), VertexId(2), VertexId(3)}, 1}, {{VertexId(2), VertexId(0), VertexId(3)}, 1}};
  ASSERT_TRUE(check_surface(s).valid());
  const double q_tet = quality(s.points[0], s.points[1], s.points[2], s.points[3]);
  ASSERT_GT(q_tet, 0);
  ASSERT_LT(q_tet, AftOptions{}.min_quality);
  AftOptions absolute;
  absolute.shape_scale = 0;
  const Outcome a = mesh(s, absolute);
  EXPECT_TRUE(a.c.valid) << first_problem(a.c);
  EXPECT_EQ(a.r.mesh.tets.size(), 0u);
  EXPECT_EQ(a.r.leftover.triangles.size(), 4u);
  const Outcome x = mesh(s, AftOptions{});
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  ASSERT_EQ(x.r.mesh.tets.size(), 1u);
  EXPECT_EQ(x.q.q_min, q_tet);
}

TEST(Aft, NeedlesOnABoxFaceAreMeshedByTheAdvancingFront) {
  // A box whose bottom face has a vertex moved next to another (an input edge of 1e-3 of the
  // face size): the triangles on that edge are needles, no tet on them reaches min_quality.
  TriangleSoup s = make_box(4);
  std::size_t moved = s.points.size(), anchor = s.points.size();
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Point3& p = s.points[i];
    if (p.z == 0 && p.x == 0.5 && p.y == 0.5) moved = i;
    if (p.z == 0 && p.x == 0.5 && p.y == 0.25) anchor = i;
  }
  ASSERT_LT(moved, s.points.size());
  ASSERT_LT(anchor, s.points.size());
  s.points[moved] = {0.5, 0.25 + 1e-3, 0};
  double worst = 1;
  for (const Triangle& t : s.triangles)
    worst = std::min(worst, triangle_quality(s.points[t.v[0].index()], s.points[t.v[1].index()],
                                             s.points[t.v[2].index()]));
  ASSERT_LT(worst, 0.01);  // needles there
  ASSERT_TRUE(check_surface(s).valid()) << "the moved vertex folded a triangle";
  AftOptions absolute;
  absolute.shape_scale = 0;
  const Outcome a = mesh(s, absolute);
  report("box(4) with needles, absolute thresholds", s, a);
  EXPECT_TRUE(a.c.valid) << first_problem(a.c);
  EXPECT_GT(a.r.leftover.triangles.size(), 0u);
  const Outcome x = mesh(s, AftOptions{});
  report("box(4) with needles", s, x);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_EQ(x.r.leftover.triangles.size(), 0u);
  // No tet worse than the needles' scaled floor: min_quality * shape_scale * q_tri / q_first.
  const AftOptions d;
  EXPECT_GE(x.q.q_min, d.min_quality * d.shape_scale * worst / d.first_round_quality);
}

TEST(Aft, RejectsBadOptions) {
  const TriangleSoup s = make_box(1);
  AftOptions o;
  o.size.kind = SizeField::Kind::Constant;
  EXPECT_THROW(mesh_aft(s, o), std::invalid_argument);  // h0 = 0
  o.size.h0 = 0.25;
  EXPECT_NO_THROW(mesh_aft(s, o));
}

}  // namespace
}  // namespace tetfront

namespace tetfront {
namespace {

TEST(Aft, WorkBudgetStopsWithACertifiedPartialMesh) {
  const TriangleSoup s = make_box(30);  // 10,800 faces: some 30,000 tets unbounded
  AftOptions o;
  o.max_tets_per_face = 1e-9;  // the floor of the budget: 10^4 tets
  o.repairs = 0;
  const Outcome x = mesh(s, o);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_EQ(x.r.stats.at("over_budget"), 1);
  EXPECT_GT(x.r.leftover.triangles.size(), 0u);
  EXPECT_LE(x.r.mesh.tets.size(), 10001u);
  const Outcome free = mesh(s, AftOptions{});
  EXPECT_EQ(free.r.stats.at("over_budget"), 0);
}

// The budget's early rules: a front that tests on without advancing (conflict tests per step)
// and, with the coarsening size only, a front grown past max_front_per_face * N_F + 10^4.
TEST(Aft, WorkBudgetStopsATestingOrGrowingFrontEarly) {
  const TriangleSoup s = make_box(30);  // 10,800 faces, some 27 conflict tests per step
  AftOptions o;
  o.repairs = 0;
  // Past 10^5 tests at more than `per_step` per step: by the rule, or by its early twin.
  auto with_rate = [&](bool early, double per_step) {
    AftOptions x = o;
    (early ? x.early_rate_after_tests : x.rate_after_tests) = 1e5;
    (early ? x.early_max_tests_per_step : x.max_tests_per_step) = per_step;
    return mesh(s, x);
  };
  const Outcome r = with_rate(false, 20), e = with_rate(true, 20);
  for (const Outcome* x : {&r, &e}) {
    EXPECT_TRUE(x->c.valid) << first_problem(x->c);
    EXPECT_EQ(x->r.stats.at("over_budget"), 1);
    EXPECT_GT(x->r.stats.at("conflict_tests"), 1e5);
    EXPECT_LT(x->r.stats.at("conflict_tests"), 2e5);
    EXPECT_GT(x->r.leftover.triangles.size(), 0u);
  }
  EXPECT_EQ(r.r.stats.at("early_test_rate"), 0);
  EXPECT_EQ(e.r.stats.at("early_test_rate"), 1);
  EXPECT_TRUE(e.r.mesh.tets == r.r.mesh.tets);
  for (bool early : {false, true})  // 40 per step is above the box's rate: no stop
    EXPECT_EQ(with_rate(early, 40).r.stats.at("over_budget"), 0) << early;

  AftOptions grow = o;
  grow.max_front_per_face = 1e-9;  // 10^4 faces at most: the box's own front is more
  const Outcome g = mesh(s, grow);
  EXPECT_TRUE(g.c.valid) << first_problem(g.c);
  EXPECT_EQ(g.r.stats.at("over_budget"), 1);
  EXPECT_EQ(g.r.leftover.triangles.size(), s.triangles.size());  // stopped before the first tet
  grow.size.kind = SizeField::Kind::Constant;  // a size function may ask for a larger front
  grow.size.h0 = 1.0 / 30;
  EXPECT_EQ(mesh(s, grow).r.stats.at("over_budget"), 0);
}

// Repairs that keep failing: no cycle starts once the cycles before it have taken out more than
// max_removed_per_face * N_F + removed_slack tets. Below that the run is the same as without
// the rule.
TEST(Aft, WorkBudgetEndsRepairsThatTakeOutTooManyTets) {
  const TriangleSoup s = make_box(8);
  AftOptions o;
  o.size.k = 1.2;  // the structured box leaves a front to the repairs
  o.max_removed_per_face = 0;
  const Outcome free = mesh(s, o);
  const double removed = free.r.stats.at("tets_removed"), repairs = free.r.stats.at("repairs");
  ASSERT_GE(repairs, 2) << "the test needs a run with two repair cycles or more";
  ASSERT_GT(removed, 0);
  EXPECT_EQ(free.r.stats.at("repair_removals"), 0);

  AftOptions one = o;  // any tet taken out ends the repairs: one cycle only
  one.max_removed_per_face = 1e-9;
  one.removed_slack = 0;
  const Outcome x = mesh(s, one);
  EXPECT_TRUE(x.c.valid) << first_problem(x.c);
  EXPECT_EQ(x.r.stats.at("repairs"), 1);
  EXPECT_EQ(x.r.stats.at("over_budget"), 1);
  EXPECT_EQ(x.r.stats.at("repair_removals"), 1);
  EXPECT_LT(x.r.stats.at("tets_removed"), removed);

  AftOptions enough = o;  // the whole run's removals are within the budget
  enough.max_removed_per_face = 1e-9;
  enough.removed_slack = removed;
  const Outcome y = mesh(s, enough);
  EXPECT_EQ(y.r.stats.at("repair_removals"), 0);
  EXPECT_EQ(y.r.stats.at("over_budget"), free.r.stats.at("over_budget"));
  EXPECT_TRUE(y.r.mesh.tets == free.r.mesh.tets);
}

}  // namespace
}  // namespace tetfront
