// kernel_bench: the cost per call of tetfront's exact predicates against CGAL's
// Exact_predicates_inexact_constructions_kernel (Epick), on two input families:
//   random      points uniform in [-1, 1)^d, random tuples of distinct points: the filter decides;
//   degenerate  points of a line / plane / circle / sphere with small integer coordinates, a
//               quarter of them moved by 1-4 ulp: (almost) every call needs the exact layers.
//
// Rows are named <predicate>/<ours|cgal_epick>/<random|degenerate>. Each iteration evaluates the
// same pre-generated list of kCallsPerIteration index tuples; ours and CGAL read the same
// coordinates (CGAL's points are built from the same doubles before timing). "per_call" is the
// CPU time per predicate call; the "ours" rows also report the share of calls decided by each
// exact layer (tetfront::predicate_stats()). After the run, a table of ours/cgal_epick ratios
// (real time per call) is printed: to stdout after the console output, or to stderr when the
// display format is json or csv, so that stdout stays machine-readable.
#include <benchmark/benchmark.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <unistd.h>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/kernel/stats.hpp"
#include "tetfront/kernel/types.hpp"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using tetfront::Point2;
using tetfront::Point3;
using tetfront::PredicateKind;

constexpr std::uint64_t kSeed = 0x7e7f'2024'0b5eULL;  // every workload derives its stream from it
constexpr std::size_t kRandomPoints = 4096;
constexpr std::size_t kCallsPerIteration = 4096;  // index tuples per workload = calls per iteration
constexpr double kPerturbedShare = 0.25;          // share of degenerate points moved by 1-4 ulp

// ---------------------------------------------------------------------------------------------
// Workloads

template <int D>
struct Traits;
template <>
struct Traits<2> {
  using Ours = Point2;
  using Cgal = K::Point_2;
  static Cgal to_cgal(const Ours& p) { return Cgal(p.x, p.y); }
  static double* coord(Ours& p, int i) { return i == 0 ? &p.x : &p.y; }
};
template <>
struct Traits<3> {
  using Ours = Point3;
  using Cgal = K::Point_3;
  static Cgal to_cgal(const Ours& p) { return Cgal(p.x, p.y, p.z); }
  static double* coord(Ours& p, int i) { return i == 0 ? &p.x : i == 1 ? &p.y : &p.z; }
};

template <int D, std::size_t Arity>
struct Workload {
  using Ours = typename Traits<D>::Ours;
  using Cgal = typename Traits<D>::Cgal;
  std::vector<Ours> ours;
  std::vector<Cgal> cgal;  // cgal[i] has exactly the coordinates of ours[i]
  std::vector<std::array<std::uint32_t, Arity>> tuples;
};

// Uniform in [-1, 1): (k - 2^52) * 2^-52 for k uniform in [0, 2^53), exact and portable.
double uniform_pm1(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1p-52 - 1.0;
}

template <int D>
std::vector<typename Traits<D>::Ours> random_points(std::mt19937_64& rng) {
  std::vector<typename Traits<D>::Ours> pts(kRandomPoints);
  for (auto& p : pts)
    for (int i = 0; i < D; ++i) *Traits<D>::coord(p, i) = uniform_pm1(rng);
  return pts;
}

// Move one non-zero coordinate of a kPerturbedShare of the points by 1-4 ulp, up or down.
template <int D>
void perturb(std::vector<typename Traits<D>::Ours>& pts, std::mt19937_64& rng) {
  std::bernoulli_distribution pick(kPerturbedShare);
  for (auto& p : pts) {
    if (!pick(rng)) continue;
    const int first = static_cast<int>(rng() % D);
    for (int k = 0; k < D; ++k) {
      double* c = Traits<D>::coord(p, (first + k) % D);
      if (*c == 0) continue;  // nextafter(0) would be a subnormal: not a near-degeneracy
      const int ulps = 1 + static_cast<int>(rng() % 4);
      const double dir = (rng() & 1) ? std::numeric_limits<double>::infinity()
                                     : -std::numeric_limits<double>::infinity();
      for (int u = 0; u < ulps; ++u) *c = std::nextafter(*c, dir);
      break;
    }
  }
}

// Collinear: (7 + 3t, -3 + 5t) / 8, t = -40..40.
std::vector<Point2> line_points(std::mt19937_64& rng) {
  std::vector<Point2> pts;
  for (int t = -40; t <= 40; ++t) pts.push_back({(7.0 + 3 * t) / 8, (-3.0 + 5 * t) / 8});
  perturb<2>(pts, rng);
  return pts;
}

// Coplanar: (o + i u + j v) / 16 with u = (2, 1, -1), v = (-1, 3, 2), i, j = -10..10 (441 points;
// the plane is oblique, so no axis has all differences zero).
std::vector<Point3> plane_points(std::mt19937_64& rng) {
  std::vector<Point3> pts;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      pts.push_back({(5.0 + 2 * i - j) / 16, (-7.0 + i + 3 * j) / 16, (3.0 - i + 2 * j) / 16});
  perturb<3>(pts, rng);
  return pts;
}

// Cocircular: the 48 integer points with x^2 + y^2 = 5525 (= 5^2 * 13 * 17), centre (3, -2).
std::vector<Point2> circle_points(std::mt19937_64& rng) {
  constexpr int n = 5525;
  std::vector<Point2> pts;
  for (int x = -75; x <= 75; ++x)
    for (int y = -75; y <= 75; ++y)
      if (x * x + y * y == n) pts.push_back({3.0 + x, -2.0 + y});
  perturb<2>(pts, rng);
  return pts;
}

// Cospherical: the 1008 integer points with x^2 + y^2 + z^2 = 2609, centre (2, -3, 5).
std::vector<Point3> sphere_points(std::mt19937_64& rng) {
  constexpr int n = 2609;
  std::vector<Point3> pts;
  for (int x = -51; x <= 51; ++x)
    for (int y = -51; y <= 51; ++y)
      for (int z = -51; z <= 51; ++z)
        if (x * x + y * y + z * z == n) pts.push_back({2.0 + x, -3.0 + y, 5.0 + z});
  perturb<3>(pts, rng);
  return pts;
}

template <int D, std::size_t A>
Workload<D, A> make_workload(std::vector<typename Traits<D>::Ours> pts, std::mt19937_64& rng) {
  Workload<D, A> w;
  w.ours = std::move(pts);
  w.cgal.reserve(w.ours.size());
  for (const auto& p : w.ours) w.cgal.push_back(Traits<D>::to_cgal(p));
  const auto n = static_cast<std::uint32_t>(w.ours.size());
  w.tuples.resize(kCallsPerIteration);
  for (auto& t : w.tuples)
    for (std::size_t i = 0; i < A; ++i) {
      std::uint32_t k;
      do k = static_cast<std::uint32_t>(rng() % n);
      while (std::find(t.begin(), t.begin() + i, k) != t.begin() + i);  // distinct points
      t[i] = k;
    }
  return w;
}

struct Workloads {
  Workload<2, 3> orient2d_random, orient2d_degenerate;
  Workload<3, 4> orient3d_random, orient3d_degenerate;
  Workload<2, 4> incircle_random, incircle_degenerate;
  Workload<3, 5> insphere_random, insphere_degenerate;  // also used by insphere_sos
};

Workloads make_workloads() {
  auto stream = [](std::uint64_t k) { return std::mt19937_64(kSeed + k); };
  Workloads w;
  {
    auto r = stream(1);
    w.orient2d_random = make_workload<2, 3>(random_points<2>(r), r);
  }
  {
    auto r = stream(2);
    w.orient2d_degenerate = make_workload<2, 3>(line_points(r), r);
  }
  {
    auto r = stream(3);
    w.orient3d_random = make_workload<3, 4>(random_points<3>(r), r);
  }
  {
    auto r = stream(4);
    w.orient3d_degenerate = make_workload<3, 4>(plane_points(r), r);
  }
  {
    auto r = stream(5);
    w.incircle_random = make_workload<2, 4>(random_points<2>(r), r);
  }
  {
    auto r = stream(6);
    w.incircle_degenerate = make_workload<2, 4>(circle_points(r), r);
  }
  {
    auto r = stream(7);
    w.insphere_random = make_workload<3, 5>(random_points<3>(r), r);
  }
  {
    auto r = stream(8);
    w.insphere_degenerate = make_workload<3, 5>(sphere_points(r), r);
  }
  return w;
}

// ---------------------------------------------------------------------------------------------
// Predicate calls: every functor returns the sign as an int.

struct OursOrient2d {
  int operator()(const Point2& a, const Point2& b, const Point2& c) const {
    return tetfront::to_int(tetfront::orient2d(a, b, c));
  }
};
struct OursOrient3d {
  int operator()(const Point3& a, const Point3& b, const Point3& c, const Point3& d) const {
    return tetfront::to_int(tetfront::orient3d(a, b, c, d));
  }
};
struct OursIncircle {
  int operator()(const Point2& a, const Point2& b, const Point2& c, const Point2& d) const {
    return tetfront::to_int(tetfront::incircle(a, b, c, d));
  }
};
struct OursInsphere {
  int operator()(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                 const Point3& e) const {
    return tetfront::to_int(tetfront::insphere(a, b, c, d, e));
  }
};
struct OursInsphereSos {
  int operator()(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                 const Point3& e) const {
    return tetfront::to_int(tetfront::insphere_sos(a, b, c, d, e));
  }
};

// CGAL's functors, obtained once from the kernel object; they return CGAL::Sign-valued enums.
template <class F>
struct CgalCall {
  F f;
  template <class... P>
  int operator()(const P&... p) const {
    return static_cast<int>(f(p...));
  }
};
template <class F>
CgalCall<F> cgal_call(F f) {
  return CgalCall<F>{f};
}

template <class Call, class Pt, std::size_t A, std::size_t... I>
inline int call_tuple(const Call& call, const Pt* pts, const std::array<std::uint32_t, A>& t,
                      std::index_sequence<I...>) {
  return call(pts[t[I]]...);
}

// The timed loop, identical for both implementations: one pass over the tuple list per iteration.
template <class Call, class Pt, std::size_t A>
void timed_loop(benchmark::State& state, const Call& call, const std::vector<Pt>& pts,
                const std::vector<std::array<std::uint32_t, A>>& tuples) {
  std::int64_t acc = 0;
  for (auto _ : state) {
    const Pt* p = pts.data();
    for (const auto& t : tuples) acc += call_tuple(call, p, t, std::make_index_sequence<A>{});
    benchmark::DoNotOptimize(acc);
  }
  const auto calls = static_cast<double>(tuples.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(tuples.size()));
  state.counters["per_call"] = benchmark::Counter(
      calls, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Call, int D, std::size_t A>
void bench_ours(benchmark::State& state, const Workload<D, A>& w, Call call, PredicateKind kind) {
  tetfront::reset_predicate_stats();
  timed_loop(state, call, w.ours, w.tuples);
  const tetfront::PredicateStats& st = tetfront::predicate_stats();
  const auto n = static_cast<double>(st.calls(kind));
  auto share = [&](tetfront::Layer l) { return n == 0 ? 0.0 : st.at(kind, l) / n; };
  state.counters["fallback"] = st.fallback_rate(kind);
  state.counters["adaptive"] = share(tetfront::Layer::Adaptive);
  state.counters["expansion"] = share(tetfront::Layer::Expansion);
  state.counters["gmp"] = share(tetfront::Layer::Gmp);
  state.counters["perturbation"] = share(tetfront::Layer::Perturbation);
}

template <class Call, int D, std::size_t A>
void bench_cgal(benchmark::State& state, const Workload<D, A>& w, Call call) {
  timed_loop(state, call, w.cgal, w.tuples);
}

// Signs of ours against Epick on every tuple of a workload, outside any timing. insphere_sos may
// differ from Epick exactly where Epick says Zero (that is what the perturbation is for).
struct Agreement {
  std::size_t tuples = 0, mismatches = 0, cgal_zero = 0, ours_zero = 0;
};

template <class OursF, class CgalF, int D, std::size_t A>
Agreement check(const Workload<D, A>& w, OursF ours, CgalF cgal, bool sos) {
  Agreement a;
  for (const auto& t : w.tuples) {
    const int so = call_tuple(ours, w.ours.data(), t, std::make_index_sequence<A>{});
    const int sc = call_tuple(cgal, w.cgal.data(), t, std::make_index_sequence<A>{});
    ++a.tuples;
    a.cgal_zero += sc == 0;
    a.ours_zero += so == 0;
    if (so != sc && !(sos && sc == 0)) ++a.mismatches;
  }
  return a;
}

std::map<std::string, Agreement>& agreements() {
  static std::map<std::string, Agreement> m;
  return m;
}

template <class OursF, class CgalF, int D, std::size_t A>
void register_predicate(const std::string& pred, PredicateKind kind, const Workload<D, A>& random,
                        const Workload<D, A>& degenerate, OursF ours, CgalF cgal) {
  const bool sos = kind == PredicateKind::InsphereSos;
  for (const auto& [family, w] : {std::pair<std::string, const Workload<D, A>*>{"random", &random},
                                  {"degenerate", &degenerate}}) {
    const Workload<D, A>* wp = w;
    benchmark::RegisterBenchmark((pred + "/ours/" + family).c_str(),
                                 [wp, ours, kind](benchmark::State& s) {
                                   bench_ours(s, *wp, ours, kind);
                                 })
        ->Unit(benchmark::kNanosecond);
    benchmark::RegisterBenchmark((pred + "/cgal_epick/" + family).c_str(),
                                 [wp, cgal](benchmark::State& s) { bench_cgal(s, *wp, cgal); })
        ->Unit(benchmark::kNanosecond);
    agreements()[pred + " " + family] = check(*wp, ours, cgal, sos);
  }
}

// ---------------------------------------------------------------------------------------------
// Reporting

// Forwards everything to the reporter the command line asked for and keeps, per row, the real
// time per call of each (non-aggregate) run, and the ours rows' layer counters.
class RatioReporter : public benchmark::BenchmarkReporter {
 public:
  explicit RatioReporter(std::unique_ptr<benchmark::BenchmarkReporter> inner)
      : inner_(std::move(inner)) {}

  bool ReportContext(const Context& context) override { return inner_->ReportContext(context); }

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      Row& row = rows_[r.run_name.function_name];
      const double ns = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit) *
                        1e9 / static_cast<double>(kCallsPerIteration);
      if (r.run_type == Run::RT_Iteration) {
        row.per_call_ns.push_back(ns);
        row.counters = r.counters;
      } else if (r.aggregate_name == "median") {
        row.median_ns = ns;
      } else if (r.aggregate_name == "mean") {
        row.mean_ns = ns;
        if (row.counters.empty()) row.counters = r.counters;
      }
    }
    inner_->ReportRuns(runs);
  }

  void Finalize() override { inner_->Finalize(); }

  void print_ratios(std::ostream& out) const {
    // Rows in registration order of the predicates, random before degenerate.
    const char* predicates[] = {"orient2d", "orient3d", "incircle", "insphere", "insphere_sos"};
    const char* families[] = {"random", "degenerate"};
    std::ostringstream s;
    int lines = 0;
    for (const char* p : predicates)
      for (const char* f : families) {
        const std::string ours = std::string(p) + "/ours/" + f;
        const std::string cgal = std::string(p) + "/cgal_epick/" + f;
        double to = 0, tc = 0;
        if (!time_of(ours, to) || !time_of(cgal, tc)) continue;
        if (lines++ == 0)
          s << "\nratio ours/cgal_epick (real time per call; median over repetitions; " << "seed 0x"
            << std::hex << kSeed << std::dec << ", " << kCallsPerIteration
            << " calls per iteration)\n";
        const auto& c = rows_.at(ours).counters;
        auto counter = [&](const char* name) {
          const auto it = c.find(name);
          return it == c.end() ? 0.0 : it->second.value;
        };
        s << std::fixed << std::setprecision(2);
        s << p << ' ' << f << ": ours " << std::setprecision(to < 100 ? 2 : 1) << to
          << " ns, cgal_epick " << std::setprecision(tc < 100 ? 2 : 1) << tc << " ns, ratio "
          << std::setprecision(2) << to / tc << "  | ours fallback " << std::setprecision(1)
          << 100 * counter("fallback") << "% (adaptive " << 100 * counter("adaptive")
          << "%, expansion " << 100 * counter("expansion")
          << "%, gmp " << 100 * counter("gmp") << "%, perturbation "
          << 100 * counter("perturbation") << "%)";
        const auto a = agreements().find(std::string(p) + " " + f);
        if (a != agreements().end())
          s << "  | vs Epick: " << a->second.mismatches << " sign mismatches / " << a->second.tuples
            << ", exact zeros " << a->second.cgal_zero;
        s << '\n';
      }
    out << s.str() << std::flush;
  }

 private:
  struct Row {
    std::vector<double> per_call_ns;
    double median_ns = -1, mean_ns = -1;
    benchmark::UserCounters counters;
  };

  bool time_of(const std::string& name, double& ns) const {
    const auto it = rows_.find(name);
    if (it == rows_.end()) return false;
    const Row& r = it->second;
    if (!r.per_call_ns.empty()) {
      std::vector<double> v = r.per_call_ns;
      std::sort(v.begin(), v.end());
      const std::size_t m = v.size() / 2;
      ns = v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
      return true;
    }
    if (r.median_ns >= 0) return ns = r.median_ns, true;
    if (r.mean_ns >= 0) return ns = r.mean_ns, true;
    return false;
  }

  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  std::map<std::string, Row> rows_;
};

// The display options, read the way Google Benchmark reads them (flag --name=value, last one
// wins, else the environment variable NAME, else the default): the library does not expose its
// parsed flags, and a custom display reporter has to be built by the caller.
std::string flag(int argc, char** argv, const std::string& name, std::string def) {
  std::string env = name;
  for (char& ch : env) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (const char* e = std::getenv(env.c_str())) def = e;
  const std::string prefix = "--" + name;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == prefix)
      def = "true";  // bare boolean flag
    else if (a.size() > prefix.size() && a.substr(0, prefix.size()) == prefix &&
             a[prefix.size()] == '=')
      def = std::string(a.substr(prefix.size() + 1));
  }
  return def;
}

bool truthy(std::string v) {
  for (char& ch : v) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return v == "1" || v == "t" || v == "y" || v == "true" || v == "yes" || v == "on";
}

bool color_terminal() {
  const char* term = std::getenv("TERM");
  return isatty(fileno(stdout)) && term != nullptr && std::string_view(term) != "" &&
         std::string_view(term) != "dumb";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string format = flag(argc, argv, "benchmark_format", "console");
  const std::string color = flag(argc, argv, "benchmark_color", "auto");
  const bool tabular = truthy(flag(argc, argv, "benchmark_counters_tabular", "false"));

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  std::unique_ptr<benchmark::BenchmarkReporter> inner;
  if (format == "console") {
    int opts = 0;
    if (color == "auto" ? color_terminal() : truthy(color)) opts |= benchmark::ConsoleReporter::OO_Color;
    if (tabular) opts |= benchmark::ConsoleReporter::OO_Tabular;
    inner = std::make_unique<benchmark::ConsoleReporter>(
        static_cast<benchmark::ConsoleReporter::OutputOptions>(opts));
  } else if (format == "json") {
    inner = std::make_unique<benchmark::JSONReporter>();
  } else if (format == "csv") {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
    inner = std::make_unique<benchmark::CSVReporter>();
#pragma GCC diagnostic pop
  } else {
    std::cerr << "kernel_bench: unknown --benchmark_format '" << format
              << "' (console, json or csv)\n";
    return 1;
  }

  std::ostringstream seed;
  seed << "0x" << std::hex << kSeed;
  benchmark::AddCustomContext("seed", seed.str());
  benchmark::AddCustomContext("calls_per_iteration", std::to_string(kCallsPerIteration));
  benchmark::AddCustomContext("cgal", CGAL_VERSION_STR);

  static const Workloads w = make_workloads();  // outlives every benchmark run
  const K k;
  register_predicate("orient2d", PredicateKind::Orient2d, w.orient2d_random,
                     w.orient2d_degenerate, OursOrient2d{}, cgal_call(k.orientation_2_object()));
  register_predicate("orient3d", PredicateKind::Orient3d, w.orient3d_random,
                     w.orient3d_degenerate, OursOrient3d{}, cgal_call(k.orientation_3_object()));
  register_predicate("incircle", PredicateKind::Incircle, w.incircle_random,
                     w.incircle_degenerate, OursIncircle{},
                     cgal_call(k.side_of_oriented_circle_2_object()));
  register_predicate("insphere", PredicateKind::Insphere, w.insphere_random,
                     w.insphere_degenerate, OursInsphere{},
                     cgal_call(k.side_of_oriented_sphere_3_object()));
  // No Epick counterpart of a perturbed insphere: the reference row is the plain one.
  register_predicate("insphere_sos", PredicateKind::InsphereSos, w.insphere_random,
                     w.insphere_degenerate, OursInsphereSos{},
                     cgal_call(k.side_of_oriented_sphere_3_object()));

  for (const auto& [name, a] : agreements())
    if (a.mismatches != 0)
      std::cerr << "kernel_bench: WARNING: " << name << ": " << a.mismatches << " of " << a.tuples
                << " signs differ from CGAL Epick\n";

  RatioReporter reporter(std::move(inner));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::cout << std::flush;
  reporter.print_ratios(format == "console" ? std::cout : std::cerr);
  benchmark::Shutdown();
  return 0;
}
