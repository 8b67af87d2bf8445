// delaunay_bench: Delaunay3 (Bowyer-Watson on tetfront's exact kernel, BRIO order) against CGAL's
// Delaunay_triangulation_3 on the same uniformly random points, 10^4 to 10^6 of them (10^6 only
// with TETFRONT_BENCH_LARGE=1). Reports points per second; compare the two in the same run.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <vector>

#include "tetfront/volume/delaunay.hpp"

namespace {

std::vector<tetfront::Point3> random_points(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<tetfront::Point3> pts(n);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  return pts;
}

void BM_Delaunay3(benchmark::State& state) {
  const auto pts = random_points(static_cast<std::size_t>(state.range(0)));
  std::size_t cells = 0;
  for (auto _ : state) {
    tetfront::Delaunay3 dt(pts);
    cells = dt.n_finite_cells();
    benchmark::DoNotOptimize(cells);
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(pts.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tets"] = static_cast<double>(cells);
}

void BM_CgalDelaunay(benchmark::State& state) {
  const auto pts = random_points(static_cast<std::size_t>(state.range(0)));
  std::size_t cells = 0;
  for (auto _ : state) {
    cells = tetfront::delaunay_cgal(pts).size();
    benchmark::DoNotOptimize(cells);
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(pts.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tets"] = static_cast<double>(cells);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10000)->Arg(100000);
  if (std::getenv("TETFRONT_BENCH_LARGE")) b->Arg(1000000);
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Delaunay3)->Apply(sizes);
BENCHMARK(BM_CgalDelaunay)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
