// `tetfront selftest`: the kernel against its exact oracle on seeded random and near-degenerate
// inputs, and the failsafe intersection policy against the exact one. Prints a summary table and
// exits non-zero on any disagreement.

#include <boost/program_options.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>

#include "check/generators.hpp"
#include "check/oracle.hpp"
#include "commands.hpp"
#include "tetfront/kernel/intersection.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront::cli {
namespace po = boost::program_options;
using namespace check;

namespace {

struct Row {
  std::string name;
  std::size_t cases = 0, mismatches = 0, zeros = 0;
  PredicateStats layers;
  PredicateKind kind = PredicateKind::Orient2d;
};

/// Runs `cases` random and `cases` near-degenerate cases of one predicate. `one(rng, degenerate)`
/// returns {ours, oracle}.
Row check_predicate(const std::string& name, PredicateKind kind, std::size_t cases, Rng& rng,
                    const std::function<std::pair<Sign, Sign>(Rng&, bool)>& one) {
  Row row;
  row.name = name;
  row.kind = kind;
  reset_predicate_stats();
  for (std::size_t i = 0; i < 2 * cases; ++i) {
    const auto [ours, truth] = one(rng, i >= cases);
    ++row.cases;
    row.zeros += truth == Sign::Zero;
    row.mismatches += ours != truth;
  }
  row.layers = predicate_stats();
  return row;
}

std::array<Point2, 4> take2(const std::vector<Point2>& v) { return {v[0], v[1], v[2], v[3 % v.size()]}; }

}  // namespace

int selftest(const Args& args) {
  po::options_description opts(
      "usage: tetfront selftest [OPTIONS]\n\n"
      "Checks every predicate of the kernel against an exact oracle (CGAL's exact kernel; a\n"
      "rational determinant for the symbolic perturbation) on random and near-degenerate inputs\n"
      "(points on lines, planes, circles, spheres, perturbed by 1-4 ulp, scaled to 1e+-150), and\n"
      "that the failsafe intersection policy never misses a conflict the exact one finds.\n\n"
      "options");
  std::size_t cases = 2000;
  std::uint64_t seed = 1;
  opts.add_options()("help,h", "show this help")(
      "cases,n", po::value(&cases)->default_value(cases), "random and near-degenerate cases each")(
      "seed,s", po::value(&seed)->default_value(seed), "random seed")("quiet,q", "print only failures");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(opts).run(), vm);
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return 0;
  }
  po::notify(vm);
  const bool quiet = vm.count("quiet") > 0;
  const auto start = std::chrono::steady_clock::now();
  Rng rng(seed);

  std::vector<Row> rows;
  rows.push_back(check_predicate("orient2d", PredicateKind::Orient2d, cases, rng, [](Rng& r, bool deg) {
    const auto p = deg ? finish(r, near_line(r, 3)) : std::vector{random2(r), random2(r), random2(r)};
    return std::pair{orient2d(p[0], p[1], p[2]), oracle_orient2d(p[0], p[1], p[2])};
  }));
  rows.push_back(check_predicate("orient3d", PredicateKind::Orient3d, cases, rng, [](Rng& r, bool deg) {
    const auto p = deg ? finish(r, near_plane(r, 4))
                       : std::vector{random3(r), random3(r), random3(r), random3(r)};
    return std::pair{orient3d(p[0], p[1], p[2], p[3]), oracle_orient3d(p[0], p[1], p[2], p[3])};
  }));
  rows.push_back(check_predicate("incircle", PredicateKind::Incircle, cases, rng, [](Rng& r, bool deg) {
    const auto v = deg ? finish(r, near_circle(r, 4))
                       : std::vector{random2(r), random2(r), random2(r), random2(r)};
    const auto p = take2(v);
    return std::pair{incircle(p[0], p[1], p[2], p[3]), oracle_incircle(p[0], p[1], p[2], p[3])};
  }));
  rows.push_back(check_predicate("insphere", PredicateKind::Insphere, cases, rng, [](Rng& r, bool deg) {
    const auto p = deg ? finish(r, near_sphere(r, 5))
                       : std::vector{random3(r), random3(r), random3(r), random3(r), random3(r)};
    return std::pair{insphere(p[0], p[1], p[2], p[3], p[4]),
                     oracle_insphere(p[0], p[1], p[2], p[3], p[4])};
  }));
  // Symbolic perturbation on exactly cospherical lattice points (never zero), else as insphere.
  static const auto lattice = sphere_lattice(27);
  rows.push_back(check_predicate("insphere_sos", PredicateKind::InsphereSos, cases, rng, [](Rng& r, bool deg) {
    std::array<Point3, 5> p;
    for (;;) {
      for (auto& x : p) {
        if (deg) {
          const auto& l = lattice[uniform_int(r, 0, int(lattice.size()) - 1)];
          x = {double(l[0]), double(l[1]), double(l[2])};
        } else {
          x = random3(r);
        }
      }
      bool ok = orient3d(p[0], p[1], p[2], p[3]) != Sign::Zero;
      for (int i = 0; i < 5; ++i)
        for (int j = i + 1; j < 5; ++j) ok &= !(p[i] == p[j]);
      if (ok) break;
    }
    const Sign ours = insphere_sos(p[0], p[1], p[2], p[3], p[4]);
    return std::pair{ours, oracle_insphere_sos(p)};
  }));

  // Failsafe against exact on grid configurations (touching, coplanar) and jiggled ones.
  std::size_t icases = 0, missed = 0, false_pos = 0, conflicts = 0;
  std::uint64_t id = 0;
  while (icases < 2 * cases) {
    auto vertex = [&] {
      Point3 p{double(uniform_int(rng, 1, 4)), double(uniform_int(rng, 1, 4)),
               double(uniform_int(rng, 1, 4))};
      if (icases % 2) p = {jiggle(rng, p.x), jiggle(rng, p.y), jiggle(rng, p.z)};
      return Vertex{p, id++};
    };
    std::array<Vertex, 4> t{vertex(), vertex(), vertex(), vertex()};
    const Sign s = orient3d(t[0].p, t[1].p, t[2].p, t[3].p);
    if (s == Sign::Zero) continue;
    if (s == Sign::Negative) std::swap(t[0], t[1]);
    const Vertex e = uniform_int(rng, 0, 2) ? vertex() : t[0], f = vertex(), g = vertex();
    if (orient2d({e.p.x, e.p.y}, {f.p.x, f.p.y}, {g.p.x, g.p.y}) == Sign::Zero &&
        orient2d({e.p.y, e.p.z}, {f.p.y, f.p.z}, {g.p.y, g.p.z}) == Sign::Zero &&
        orient2d({e.p.z, e.p.x}, {f.p.z, f.p.x}, {g.p.z, g.p.x}) == Sign::Zero)
      continue;  // a degenerate triangle
    ++icases;
    const bool exact = tetrahedron_triangle_conflict<Exact>(t[0], t[1], t[2], t[3], e, f, g);
    const bool safe = tetrahedron_triangle_conflict<Failsafe>(t[0], t[1], t[2], t[3], e, f, g);
    conflicts += exact;
    missed += exact && !safe;
    false_pos += safe && !exact;
  }

  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t failures = missed;
  for (const Row& r : rows) failures += r.mismatches;
  if (!quiet || failures) {
    std::printf("tetfront selftest: seed %llu, %zu random + %zu near-degenerate cases per predicate\n\n",
                static_cast<unsigned long long>(seed), cases, cases);
    std::printf("%-13s %8s %10s %8s %8s %9s %10s %8s %12s\n", "predicate", "cases", "mismatch",
                "zeros", "filter", "adaptive", "expansion", "gmp", "perturbation");
    for (const Row& r : rows)
      std::printf("%-13s %8zu %10zu %8zu %8llu %9llu %10llu %8llu %12llu\n", r.name.c_str(),
                  r.cases, r.mismatches, r.zeros,
                  static_cast<unsigned long long>(r.layers.at(r.kind, Layer::Filter)),
                  static_cast<unsigned long long>(r.layers.at(r.kind, Layer::Adaptive)),
                  static_cast<unsigned long long>(r.layers.at(r.kind, Layer::Expansion)),
                  static_cast<unsigned long long>(r.layers.at(r.kind, Layer::Gmp)),
                  static_cast<unsigned long long>(r.layers.at(r.kind, Layer::Perturbation)));
    const double non = double(icases - conflicts);
    std::printf("\ntetrahedron-triangle, failsafe vs exact: %zu cases, %zu conflicts, %zu missed, "
                "false-positive rate %.3f\n",
                icases, conflicts, missed, non > 0 ? double(false_pos) / non : 0.0);
    std::printf("\n%s (%.2f s)\n", failures ? "FAILED" : "all checks passed", secs);
  }
  return failures ? 1 : 0;
}

}  // namespace tetfront::cli
