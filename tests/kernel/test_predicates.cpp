// The predicates against an exact oracle (CGAL's exact kernels) on random and near-degenerate
// inputs: points on lines, planes, circles and spheres, exactly or up to rounding, perturbed by
// 1-4 ulp, and scaled to magnitudes near 1e-150 and 1e+150. Zero sign mismatches allowed.

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "check/generators.hpp"
#include "check/oracle.hpp"
#include "support/random.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

using namespace check;
using test::seeded_rng;

std::string hex(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}
std::string hex(const Point2& p) { return "(" + hex(p.x) + ", " + hex(p.y) + ")"; }
std::string hex(const Point3& p) {
  return "(" + hex(p.x) + ", " + hex(p.y) + ", " + hex(p.z) + ")";
}

/// Runs `count` cases; each case returns (ours, oracle, description-on-demand).
struct Tally {
  std::size_t cases = 0, mismatches = 0, zeros = 0;
  void report(const char* what) const {
    std::cout << "[ tally    ] " << what << ": " << cases << " cases, " << zeros
              << " exactly degenerate, " << mismatches << " mismatches\n";
  }
};

template <class Case>
Tally run(std::size_t count, Case&& one_case) {
  Tally t;
  for (std::size_t i = 0; i < count; ++i) {
    std::string where;
    const auto [ours, truth] = one_case(where);
    ++t.cases;
    if (truth == Sign::Zero) ++t.zeros;
    if (ours != truth) {
      if (++t.mismatches <= 5)
        ADD_FAILURE() << "case " << i << ": ours " << ours << ", oracle " << truth << " at "
                      << where;
    }
  }
  return t;
}

void report_layers(PredicateKind k) {
  const auto& s = predicate_stats();
  std::cout << "[ layers   ] " << name(k) << ":";
  for (int l = 0; l < static_cast<int>(Layer::Count); ++l)
    std::cout << " " << name(static_cast<Layer>(l)) << "=" << s.at(k, static_cast<Layer>(l));
  std::cout << "\n";
}

/// A coordinate of random sign and mantissa at one of a dozen exponents from -1060 to 700.
template <class Rng>
double mixed_magnitude(Rng& rng) {
  static constexpr int kE[] = {-1060, -700, -500, -300, -150, -30, 0, 30, 150, 300, 500, 700};
  return std::ldexp(uniform(rng, -1, 1), kE[uniform_int(rng, 0, 11)]);
}

constexpr std::size_t kRandomCases = 1'000'000;
constexpr std::size_t kDegenerateCases = 250'000;

// ---------------------------------------------------------------------------------------------

TEST(Predicates, Orient2dRandom) {
  auto rng = seeded_rng(1);
  reset_predicate_stats();
  const Tally t = run(kRandomCases, [&](std::string& where) {
    const Point2 a = random2(rng), b = random2(rng), c = random2(rng);
    where = hex(a) + hex(b) + hex(c);
    return std::pair{orient2d(a, b, c), oracle_orient2d(a, b, c)};
  });
  t.report("orient2d random");
  report_layers(PredicateKind::Orient2d);
  EXPECT_EQ(t.mismatches, 0u);
}

TEST(Predicates, Orient2dNearDegenerate) {
  auto rng = seeded_rng(2);
  reset_predicate_stats();
  const Tally t = run(kDegenerateCases, [&](std::string& where) {
    const auto p = finish(rng, near_line(rng, 3));
    where = hex(p[0]) + hex(p[1]) + hex(p[2]);
    return std::pair{orient2d(p[0], p[1], p[2]), oracle_orient2d(p[0], p[1], p[2])};
  });
  t.report("orient2d near-degenerate");
  report_layers(PredicateKind::Orient2d);
  EXPECT_EQ(t.mismatches, 0u);
  EXPECT_GT(t.zeros, kDegenerateCases / 20) << "the generator should make exact degeneracies";
  EXPECT_GT(predicate_stats().at(PredicateKind::Orient2d, Layer::Expansion), 0u);
  EXPECT_GT(predicate_stats().at(PredicateKind::Orient2d, Layer::Gmp), 0u);
}

TEST(Predicates, Orient3dRandom) {
  auto rng = seeded_rng(3);
  reset_predicate_stats();
  const Tally t = run(kRandomCases, [&](std::string& where) {
    const Point3 a = random3(rng), b = random3(rng), c = random3(rng), d = random3(rng);
    where = hex(a) + hex(b) + hex(c) + hex(d);
    return std::pair{orient3d(a, b, c, d), oracle_orient3d(a, b, c, d)};
  });
  t.report("orient3d random");
  report_layers(PredicateKind::Orient3d);
  EXPECT_EQ(t.mismatches, 0u);
}

TEST(Predicates, Orient3dNearDegenerate) {
  auto rng = seeded_rng(4);
  reset_predicate_stats();
  const Tally t = run(kDegenerateCases, [&](std::string& where) {
    const auto p = finish(rng, near_plane(rng, 4));
    where = hex(p[0]) + hex(p[1]) + hex(p[2]) + hex(p[3]);
    return std::pair{orient3d(p[0], p[1], p[2], p[3]), oracle_orient3d(p[0], p[1], p[2], p[3])};
  });
  t.report("orient3d near-degenerate");
  report_layers(PredicateKind::Orient3d);
  EXPECT_EQ(t.mismatches, 0u);
  EXPECT_GT(t.zeros, kDegenerateCases / 20);
  EXPECT_GT(predicate_stats().at(PredicateKind::Orient3d, Layer::Adaptive), 0u);
  EXPECT_GT(predicate_stats().at(PredicateKind::Orient3d, Layer::Expansion), 0u);
  EXPECT_GT(predicate_stats().at(PredicateKind::Orient3d, Layer::Gmp), 0u);
}

TEST(Predicates, IncircleRandom) {
  auto rng = seeded_rng(5);
  reset_predicate_stats();
  const Tally t = run(kRandomCases, [&](std::string& where) {
    const Point2 a = random2(rng), b = random2(rng), c = random2(rng), d = random2(rng);
    where = hex(a) + hex(b) + hex(c) + hex(d);
    return std::pair{incircle(a, b, c, d), oracle_incircle(a, b, c, d)};
  });
  t.report("incircle random");
  report_layers(PredicateKind::Incircle);
  EXPECT_EQ(t.mismatches, 0u);
}

TEST(Predicates, IncircleNearDegenerate) {
  auto rng = seeded_rng(6);
  reset_predicate_stats();
  const Tally t = run(kDegenerateCases, [&](std::string& where) {
    // Mostly cocircular sets; some collinear ones, which are degenerate in another way.
    const auto p = finish(rng, uniform_int(rng, 0, 4) ? near_circle(rng, 4) : near_line(rng, 4));
    where = hex(p[0]) + hex(p[1]) + hex(p[2]) + hex(p[3]);
    return std::pair{incircle(p[0], p[1], p[2], p[3]), oracle_incircle(p[0], p[1], p[2], p[3])};
  });
  t.report("incircle near-degenerate");
  report_layers(PredicateKind::Incircle);
  EXPECT_EQ(t.mismatches, 0u);
  EXPECT_GT(t.zeros, kDegenerateCases / 20);
  EXPECT_GT(predicate_stats().at(PredicateKind::Incircle, Layer::Expansion), 0u);
  EXPECT_GT(predicate_stats().at(PredicateKind::Incircle, Layer::Gmp), 0u);
}

TEST(Predicates, InsphereRandom) {
  auto rng = seeded_rng(7);
  reset_predicate_stats();
  const Tally t = run(kRandomCases, [&](std::string& where) {
    const Point3 a = random3(rng), b = random3(rng), c = random3(rng), d = random3(rng), e = random3(rng);
    where = hex(a) + hex(b) + hex(c) + hex(d) + hex(e);
    return std::pair{insphere(a, b, c, d, e), oracle_insphere(a, b, c, d, e)};
  });
  t.report("insphere random");
  report_layers(PredicateKind::Insphere);
  EXPECT_EQ(t.mismatches, 0u);
}

TEST(Predicates, InsphereNearDegenerate) {
  auto rng = seeded_rng(8);
  reset_predicate_stats();
  const Tally t = run(kDegenerateCases, [&](std::string& where) {
    const auto p = finish(rng, uniform_int(rng, 0, 4) ? near_sphere(rng, 5) : near_plane(rng, 5));
    where = hex(p[0]) + hex(p[1]) + hex(p[2]) + hex(p[3]) + hex(p[4]);
    return std::pair{insphere(p[0], p[1], p[2], p[3], p[4]),
                     oracle_insphere(p[0], p[1], p[2], p[3], p[4])};
  });
  t.report("insphere near-degenerate");
  report_layers(PredicateKind::Insphere);
  EXPECT_EQ(t.mismatches, 0u);
  EXPECT_GT(t.zeros, kDegenerateCases / 20);
  EXPECT_GT(predicate_stats().at(PredicateKind::Insphere, Layer::Adaptive), 0u);
  EXPECT_GT(predicate_stats().at(PredicateKind::Insphere, Layer::Expansion), 0u);
  EXPECT_GT(predicate_stats().at(PredicateKind::Insphere, Layer::Gmp), 0u);
}

// filter::orient3d(filter::plane(p, q, r), x): the plane set up once, tested against many
// points. Wherever it is certain it must be the oracle's sign, on random points, points within
// ulps of the plane, and mixed magnitudes; on random points it decides as often as the direct
// filter.
TEST(Predicates, PlaneFilterIsSound) {
  auto rng = seeded_rng(12);
  std::size_t certain = 0, direct_certain = 0, wrong = 0, cases = 0;
  auto one = [&](const Point3& p, const Point3& q, const Point3& r, const Point3& x) {
    const filter::Filtered f = filter::orient3d(filter::plane(p, q, r), x);
    ++cases;
    direct_certain += filter::orient3d(p, q, r, x) != filter::Filtered::Uncertain;
    if (f == filter::Filtered::Uncertain) return;
    ++certain;
    const Sign truth = oracle_orient3d(p, q, r, x);
    if (static_cast<int>(f) != static_cast<int>(truth) && ++wrong <= 5)
      ADD_FAILURE() << "plane filter " << int(f) << ", oracle " << truth << " at " << hex(p)
                    << hex(q) << hex(r) << hex(x);
  };
  for (std::size_t i = 0; i < 200'000; ++i)
    one(random3(rng), random3(rng), random3(rng), random3(rng));
  EXPECT_GE(certain, direct_certain - direct_certain / 10000);  // as sharp on random points
  for (std::size_t i = 0; i < 200'000; ++i) {
    const auto p = finish(rng, near_plane(rng, 4));
    one(p[0], p[1], p[2], p[3]);
  }
  const Point3 b3{12, 12, 12}, c3{24, 24, 24.5}, d3{-3, 7, 12};
  const Point3 m{(b3.x + c3.x) / 2, (b3.y + c3.y) / 2, (b3.z + c3.z) / 2};
  for (int i = 0; i < 256; ++i)
    for (int j = 0; j < 256; ++j) one(b3, c3, d3, {ulps(m.x, i - 128), ulps(m.y, j - 128), m.z});
  for (int i = 0; i < 20000; ++i) {
    auto mag = [&] { return mixed_magnitude(rng); };
    Point3 p[4];
    for (auto& x : p) x = {mag(), mag(), mag()};
    if (i % 3 == 0)
      for (auto& x : p) x.z = p[0].z;
    one(p[0], p[1], p[2], p[3]);
  }
  std::cout << "[ tally    ] plane filter: " << cases << " cases, " << certain << " certain ("
            << direct_certain << " by the direct filter), " << wrong << " wrong\n";
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(cases - certain, 10000u) << "the near-degenerate cases should reach the uncertain band";
}

// Shewchuk's classic stress: a grid of points one ulp apart near a line or a plane through
// distant points, where the plain double determinant gets most signs wrong.
TEST(Predicates, UlpGridAroundLineAndPlane) {
  std::size_t cases = 0, mismatches = 0;
  const Point2 b2{12, 12}, c2{24, 24};
  const Point3 b3{12, 12, 12}, c3{24, 24, 24.5}, d3{-3, 7, 12};
  for (int i = 0; i < 256; ++i)
    for (int j = 0; j < 256; ++j) {
      const Point2 a2{ulps(0.5, i), ulps(0.5, j)};
      mismatches += orient2d(a2, b2, c2) != oracle_orient2d(a2, b2, c2);
      // a point near the plane through b3, c3, d3
      const Point3 a3{ulps(0.5, i), ulps(0.5, j), ulps(0.5, i - j)};
      const Point3 m{(b3.x + c3.x) / 2, (b3.y + c3.y) / 2, (b3.z + c3.z) / 2};
      const Point3 q{ulps(m.x, i - 128), ulps(m.y, j - 128), m.z};
      mismatches += orient3d(a3, b3, c3, d3) != oracle_orient3d(a3, b3, c3, d3);
      mismatches += orient3d(q, b3, c3, d3) != oracle_orient3d(q, b3, c3, d3);
      cases += 3;
    }
  std::cout << "[ tally    ] ulp grid: " << cases << " cases, " << mismatches << " mismatches\n";
  EXPECT_EQ(mismatches, 0u);
}

// Extreme magnitudes of mixed size in one call, and the zero shortcuts of the filters.
TEST(Predicates, MixedMagnitudesAndAxisDegeneracies) {
  auto rng = seeded_rng(9);
  std::size_t mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    auto mag = [&] { return mixed_magnitude(rng); };
    Point3 p[5];
    for (auto& x : p) x = {mag(), mag(), mag()};
    if (i % 3 == 0)
      for (auto& x : p) x.z = p[0].z;  // all in one axis plane: filters answer zero directly
    mismatches += orient3d(p[0], p[1], p[2], p[3]) != oracle_orient3d(p[0], p[1], p[2], p[3]);
    mismatches += insphere(p[0], p[1], p[2], p[3], p[4]) !=
                  oracle_insphere(p[0], p[1], p[2], p[3], p[4]);
    const Point2 q[4] = {{p[0].x, p[0].y}, {p[1].x, p[1].y}, {p[2].x, p[2].y}, {p[3].x, p[3].y}};
    mismatches += orient2d(q[0], q[1], q[2]) != oracle_orient2d(q[0], q[1], q[2]);
    mismatches += incircle(q[0], q[1], q[2], q[3]) != oracle_incircle(q[0], q[1], q[2], q[3]);
  }
  EXPECT_EQ(mismatches, 0u);
}

// Points that share coordinates with the first one: the differences have exact zeros in every
// pattern. Where the pattern alone makes the determinant zero (a point equal to the first, two
// differences along one axis: three points on an axis-parallel line, a column of zeros) the
// filters answer Zero themselves; elsewhere a certain answer is the oracle's sign. Checked for
// filter::orient3d, its plane form and filter::orient2d, with coordinates of mixed magnitudes.
TEST(Predicates, ZeroPatternsAreCertifiedByTheFilters) {
  auto rng = seeded_rng(27);
  auto coordinate = [&](int i) { return i % 4 == 0 ? mixed_magnitude(rng) : uniform(rng, -8, 8); };
  std::size_t wrong = 0, structural = 0, structural_zero = 0, cases = 0;
  auto check = [&](filter::Filtered f, Sign truth, bool singular, const char* what) {
    ++cases;
    structural += singular;
    structural_zero += singular && f == filter::Filtered::Zero;
    const bool ok = singular ? f == filter::Filtered::Zero && truth == Sign::Zero
                             : f == filter::Filtered::Uncertain || static_cast<int>(f) == static_cast<int>(truth);
    if (!ok && ++wrong <= 5) ADD_FAILURE() << what << ": filter " << int(f) << ", oracle " << truth;
  };
  for (int i = 0; i < 200'000; ++i) {
    const Point3 a{coordinate(i), coordinate(i), coordinate(i)};
    Point3 p[3];
    unsigned rows[3];
    for (int k = 0; k < 3; ++k) {
      const unsigned keep = static_cast<unsigned>(uniform_int(rng, 0, 7));  // axes equal to a's
      p[k] = {keep & 1 ? a.x : coordinate(i), keep & 2 ? a.y : coordinate(i), keep & 4 ? a.z : coordinate(i)};
      rows[k] = filter::nonzero_axes(p[k].x - a.x, p[k].y - a.y, p[k].z - a.z);
    }
    // Zero by its pattern: every one of the six terms of the expansion has a zero factor.
    bool singular = true;
    for (const auto& s : {std::array{0, 1, 2}, std::array{0, 2, 1}, std::array{1, 0, 2},
                          std::array{1, 2, 0}, std::array{2, 0, 1}, std::array{2, 1, 0}})
      singular = singular && !((rows[0] >> s[0] & 1) && (rows[1] >> s[1] & 1) && (rows[2] >> s[2] & 1));
    EXPECT_EQ(filter::singular_pattern(rows[0], rows[1], rows[2]), singular);
    const Sign truth = oracle_orient3d(a, p[0], p[1], p[2]);
    check(filter::orient3d(a, p[0], p[1], p[2]), truth, singular, "orient3d");
    check(filter::orient3d(filter::plane(a, p[0], p[1]), p[2]), truth, singular, "plane orient3d");
    const Point2 a2{a.x, a.y}, b2{p[0].x, p[0].y}, c2{p[1].x, p[1].y};
    const bool singular2 = (b2 == a2) || (c2 == a2) || (b2.x == a2.x && c2.x == a2.x) ||
                           (b2.y == a2.y && c2.y == a2.y);
    check(filter::orient2d(a2, b2, c2), oracle_orient2d(a2, b2, c2), singular2, "orient2d");
  }
  std::cout << "[ tally    ] zero patterns: " << cases << " cases, " << structural
            << " zero by their pattern, " << structural_zero << " certified zero, " << wrong
            << " wrong\n";
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(structural, 50'000u);
  // Three points on a line along z through a, the fourth anywhere: zero without the exact layers.
  const Point3 a{0.1, 0.3, 0.7}, b{0.1, 0.3, 1.9}, c{0.1, 0.3, -2.3}, d{5.2, -1.1, 0.4};
  EXPECT_EQ(filter::orient3d(a, b, d, c), filter::Filtered::Zero);
  EXPECT_EQ(filter::orient3d(filter::plane(a, d, b), c), filter::Filtered::Zero);
}

TEST(Predicates, NonFiniteInputIsRejected) {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, NAN};
  EXPECT_THROW(orient3d(a, b, c, d), std::invalid_argument);
  EXPECT_THROW(insphere(a, b, c, {INFINITY, 0, 0}, d), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Symbolic perturbation.

TEST(Predicates, InsphereSosOnCosphericalLattice) {
  auto rng = seeded_rng(10);
  const auto lattice = sphere_lattice(27);
  std::size_t cases = 0, zero_exact = 0, mismatches = 0, zeros = 0, antisym = 0;
  reset_predicate_stats();
  while (cases < 20000) {
    std::array<Point3, 5> p;
    const double ox = uniform_int(rng, -20, 20), oy = uniform_int(rng, -20, 20),
                 oz = uniform_int(rng, -20, 20);
    for (auto& x : p) {
      const auto& l = lattice[uniform_int(rng, 0, int(lattice.size()) - 1)];
      x = {ox + l[0], oy + l[1], oz + l[2]};
    }
    bool distinct = true;
    for (int i = 0; i < 5; ++i)
      for (int j = i + 1; j < 5; ++j) distinct &= !(p[i] == p[j]);
    if (!distinct || orient3d(p[0], p[1], p[2], p[3]) == Sign::Zero) continue;
    ++cases;
    const Sign s = insphere_sos(p[0], p[1], p[2], p[3], p[4]);
    zero_exact += insphere(p[0], p[1], p[2], p[3], p[4]) == Sign::Zero;
    zeros += s == Sign::Zero;
    if (s != oracle_insphere_sos(p) && ++mismatches <= 5)
      ADD_FAILURE() << "sos mismatch at " << hex(p[0]) << hex(p[1]) << hex(p[2]) << hex(p[3])
                    << hex(p[4]);
    // Swapping two of the first four points flips the orientation and so the sign.
    antisym += insphere_sos(p[1], p[0], p[2], p[3], p[4]) != -s;
  }
  std::cout << "[ tally    ] insphere_sos: " << cases << " cases, " << zero_exact
            << " exactly cospherical, " << mismatches << " mismatches\n";
  report_layers(PredicateKind::InsphereSos);
  EXPECT_EQ(zeros, 0u);
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(antisym, 0u);
  EXPECT_GT(zero_exact, cases / 2) << "the lattice should give mostly cospherical sets";
  EXPECT_GT(predicate_stats().at(PredicateKind::InsphereSos, Layer::Perturbation), 0u);
}

TEST(Predicates, InsphereSosAgreesWhereExactIsNotZero) {
  auto rng = seeded_rng(11);
  std::size_t mismatches = 0;
  for (int i = 0; i < 100000; ++i) {
    const auto p = finish(rng, near_sphere(rng, 5));
    const Sign exact = insphere(p[0], p[1], p[2], p[3], p[4]);
    if (exact != Sign::Zero) mismatches += insphere_sos(p[0], p[1], p[2], p[3], p[4]) != exact;
  }
  EXPECT_EQ(mismatches, 0u);
}

}  // namespace
}  // namespace tetfront
