// aft_bench: the advancing front technique (mesh_aft, coarsening k = 1.2) on the unstructured
// cube fronts of Table 1 (/work/shared/data/cube-fronts/cube_u_m*.off.gz), for both predicate
// policies.
//
// Rows are named aft/<exact|failsafe>/cube_u_m<M>. m3, m7, m14 and m26 are registered by
// default; m53 and m107 only when TETFRONT_BENCH_LARGE=1 is set in the environment.
//
// Each front is read with read_surface (which reads .off.gz) once, outside the timed loop, and
// turned into as many of its 48 images under the cube's symmetries (axes permuted, signs
// flipped: exact in floating point, orientation kept) as the row has iterations (m107's one
// iteration meshes the front as read; 48 copies of it took 250 MB). Iteration i meshes image i:
// the same problem in another order of steps, so that a small front is not learnt by the
// branch predictor from one iteration to the next (cube_u_m3, 99 tets in 0.3 ms, then ran some
// 35% faster per tet after 20 runs of the very same input than the first time; no mesh is made
// twice in real use). The rows aft_same/<policy>/cube_u_m<M> (m3 and m7) mesh the front as read
// every time, as the rows did before. The timed loop is one mesh_aft call per iteration, without
// profiling.
// Counters:
//   faces               input front triangles (N_F)
//   tets                tets of the last timed run
//   tets_per_s          tets / wall time of the mesh_aft call (averaged over the iterations)
//   us_per_tet          wall microseconds per tet
//   leftover_faces      front faces the last timed run could not mesh
//   share_octree        from separate runs with AftOptions::profile = true (as many as the
//   share_intersection  row's timed iterations), done once per front and policy before the
//   share_update        timed loop: the phase's time over the total (sums of time_*_s over sums
//                       of time_s; the rest is candidate generation, quality and front checks,
//                       heap work). The profiled runs also warm the caches for the timed loop.
#include <benchmark/benchmark.h>


#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>


#include "tetfront/mesh/io.hpp"
#include "tetfront/volume/aft.hpp"

#ifndef TETFRONT_CUBE_FRONTS_DIR
#error "TETFRONT_CUBE_FRONTS_DIR must name the folder of the cube_u_m*.off.gz fronts"
#endif

namespace {

using tetfront::AftOptions;
using tetfront::Front;
using tetfront::PolicyKind;
using tetfront::VolumeResult;

constexpr double kCoarsening = 1.2;

/// Reads <dir>/<name>.off.gz (read_surface reads gzipped files).
Front load_front(const std::string& name) {
  return tetfront::read_surface(std::filesystem::path(TETFRONT_CUBE_FRONTS_DIR) / (name + ".off.gz"));
}

/// The front under symmetry s of the cube (0 <= s < 48; 0 is the identity): coordinate k of a
/// point is +-(coordinate perm[k] of the original), signs from the bits of s / 6; triangles are
/// reversed where the map reverses orientation, so that they still face out.
Front symmetric_image(const Front& f, int s) {
  static constexpr int kPerm[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}};
  const int* perm = kPerm[s % 6];
  const int signs = s / 6;
  int flips = s % 6 >= 3 ? 1 : 0;  // the last three permutations are odd
  for (int k = 0; k < 3; ++k) flips += (signs >> k) & 1;
  Front g = f;
  for (auto& p : g.points) {
    const double c[3] = {p.x, p.y, p.z};
    double q[3];
    for (int k = 0; k < 3; ++k) q[k] = (signs >> k) & 1 ? -c[perm[k]] : c[perm[k]];
    p = {q[0], q[1], q[2]};
  }
  if (flips % 2)
    for (auto& t : g.triangles) std::swap(t.v[1], t.v[2]);
  return g;
}

/// The front named and its first `count` symmetric images, at most 48 (images[0] is the front
/// as read); cached by name, grown when a row asks for more.
const std::vector<Front>& fronts_named(const std::string& name, int count) {
  static std::map<std::string, std::vector<Front>> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, std::vector<Front>{load_front(name)}).first;
  std::vector<Front>& images = it->second;
  for (int s = static_cast<int>(images.size()); s < std::min(count, 48); ++s)
    images.push_back(symmetric_image(images.front(), s));
  return images;
}

AftOptions options_for(PolicyKind policy, bool profile) {
  AftOptions o;
  o.predicates = policy;
  o.size.kind = tetfront::SizeField::Kind::Coarsening;
  o.size.k = kCoarsening;
  o.profile = profile;
  return o;
}

struct Shares {
  double octree = 0, intersection = 0, update = 0;
};

/// Profiled runs per (front, policy), `runs` of them with their times summed (one run of a
/// small front takes a millisecond or so, too short for one run to give stable shares); cached.
const Shares& shares_for(const std::string& name, PolicyKind policy, const Front& front, int runs) {
  static std::map<std::pair<std::string, int>, Shares> cache;
  const auto key = std::make_pair(name, static_cast<int>(policy));
  auto it = cache.find(key);
  if (it == cache.end()) {
    double total = 0, octree = 0, intersection = 0, update = 0;
    for (int i = 0; i < runs; ++i) {
      const VolumeResult r = tetfront::mesh_aft(front, options_for(policy, true));
      const auto stat = [&](const char* k) {
        const auto s = r.stats.find(k);
        return s == r.stats.end() ? 0.0 : s->second;
      };
      total += stat("time_s");
      octree += stat("time_octree_s");
      intersection += stat("time_intersection_s");
      update += stat("time_update_s");
    }
    Shares s;
    if (total > 0) s = {octree / total, intersection / total, update / total};
    it = cache.emplace(key, s).first;
  }
  return it->second;
}

void bm_aft(benchmark::State& state, std::string name, PolicyKind policy, int profiled_runs,
            bool same) {
  const std::vector<Front>* images = nullptr;
  const Shares* shares = nullptr;
  try {
    images = &fronts_named(name, same ? 1 : profiled_runs);
    shares = &shares_for(name, policy, images->front(), profiled_runs);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const AftOptions options = options_for(policy, false);
  double wall = 0, tets_total = 0, tets = 0, leftover = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const Front& front = (*images)[same ? 0 : i++ % images->size()];
    const auto t0 = std::chrono::steady_clock::now();
    VolumeResult r = tetfront::mesh_aft(front, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(r.mesh.tets.data());
    tets = double(r.mesh.tets.size());
    leftover = double(r.leftover.triangles.size());
    tets_total += tets;
  }
  state.counters["faces"] = double(images->front().triangles.size());
  state.counters["tets"] = tets;
  state.counters["tets_per_s"] = wall > 0 ? tets_total / wall : 0;
  state.counters["us_per_tet"] = tets_total > 0 ? 1e6 * wall / tets_total : 0;
  state.counters["leftover_faces"] = leftover;
  state.counters["share_octree"] = shares->octree;
  state.counters["share_intersection"] = shares->intersection;
  state.counters["share_update"] = shares->update;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  const char* large = std::getenv("TETFRONT_BENCH_LARGE");
  const bool with_large = large && std::string(large) == "1";
  // (front, iterations): a few iterations where one run takes milliseconds, one otherwise.
  std::vector<std::pair<int, int>> fronts{{3, 20}, {7, 5}, {14, 2}, {26, 1}};
  if (with_large) {
    fronts.push_back({53, 1});
    fronts.push_back({107, 1});
  }
  for (const auto& [m, iterations] : fronts) {
    const std::string name = "cube_u_m" + std::to_string(m);
    for (const auto& [pname, policy] :
         {std::pair{"exact", PolicyKind::Exact}, std::pair{"failsafe", PolicyKind::Failsafe}}) {
      for (const bool same : {false, true}) {
        if (same && m > 7) continue;
        const std::string row = std::string(same ? "aft_same/" : "aft/") + pname + "/" + name;
        benchmark::RegisterBenchmark(row.c_str(), bm_aft, name, policy, iterations, same)
            ->Iterations(iterations)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
