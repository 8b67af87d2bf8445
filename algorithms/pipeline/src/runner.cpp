#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tetfront/kernel/measures.hpp"
#include "tetfront/mesh/surface_check.hpp"
#include "tetfront/pipeline/experiment.hpp"
#include "tetfront/volume/result.hpp"

namespace tetfront {
namespace {

constexpr int kHistogramBins = 32;  // log10 q in [-8, 0], a quarter decade each

std::vector<std::size_t> log_q_histogram(const TetMesh& m) {
  std::vector<std::size_t> h(kHistogramBins + 1, 0);
  for (const auto& t : m.tets) {
    const double q =
        quality_exact_sign(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]));
    if (!(q > 1e-8)) {
      ++h[0];
      continue;
    }
    const int bin = std::clamp(static_cast<int>(std::floor((std::log10(q) + 8) * 4)), 0,
                               kHistogramBins - 1);
    ++h[1 + bin];
  }
  return h;
}

std::string reasons(const SurfaceReport& r) {
  std::string s;
  for (std::size_t i = 0; i < r.problems.size() && i < 5; ++i) s += "\n  " + r.problems[i].message;
  if (r.problems_total > 5) s += "\n  ... (" + std::to_string(r.problems_total) + " problems)";
  return s;
}

}  // namespace

Spread spread(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
  return {median, v.front(), v.back()};
}

std::vector<RunRecord> run_experiment(const Experiment& e, const RunOptions& o) {
  std::vector<RunRecord> records;
  const std::size_t total = e.points.size() * static_cast<std::size_t>(e.repeats);
  std::size_t done = 0;
  for (const RunPoint& p : e.points) {
    const TriangleSoup surface = p.source();
    const SurfaceReport check = check_surface(surface);
    if (!check.valid())
      throw ConfigError(e.file.string() + ": the surface of run '" + p.label() +
                        "' cannot be meshed:" + reasons(check));
    RunRecord r;
    r.n_faces = surface.triangles.size();
    VolumeResult result;
    for (int rep = 0; rep < e.repeats; ++rep) {
      if (o.progress)
        std::fprintf(stderr, "\r[%zu/%zu] %s: %s, repeat %d/%d   ", ++done, total,
                     p.mesher_name.c_str(), p.label().c_str(), rep + 1, e.repeats);
      const auto t0 = std::chrono::steady_clock::now();
      result = p.mesher(surface);
      r.seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    r.n_tets = result.mesh.tets.size();
    r.n_vertices = result.mesh.points.size();
    r.leftover_faces = result.leftover.triangles.size();
    r.stats = result.stats;
    r.surface_kept = result.surface_kept;
    const Certificate c = certify_result(result, surface);
    r.valid = c.valid;
    if (!c.problems.empty()) r.first_problem = c.problems.front();
    r.volume_fraction = c.volume / enclosed_volume(surface);
    r.quality = quality_report(result.mesh);
    r.log_q_histogram = log_q_histogram(result.mesh);
    records.push_back(std::move(r));
  }
  if (o.progress) std::fprintf(stderr, "\r%*s\r", 70, "");
  return records;
}

}  // namespace tetfront
