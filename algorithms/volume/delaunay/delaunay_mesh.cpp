// The Delaunay method (recovery.hpp: stages 1 and 2; conformity.hpp: stage 3) and the paper's
// pipeline, AFT then the Delaunay method on what it left.
#include "tetfront/volume/delaunay_mesh.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "conformity.hpp"
#include "recovery.hpp"
#include "tetfront/improve/improve.hpp"
#include "tetfront/kernel/cancel.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/mesh/tet_mesh.hpp"

namespace tetfront {
namespace {

using delaunay_detail::conform;
using delaunay_detail::Conformed;
using delaunay_detail::kNone;
using delaunay_detail::Recovery;
using delaunay_detail::u32;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The Delaunay method's last step, sliver removal (improve.hpp), on m; its counters into
/// stats as improve_* and q_min_before_improve. (Run on the pipeline's merged mesh instead, so
/// that the AFT's points around a cavity could move too, it gave q_min >= 1e-4 on as many of
/// the 23 corpus models below it, 12, in more time: the cavities are meshed alone.)
void remove_slivers(TetMesh& m, const DelaunayMeshOptions& options, std::map<std::string, double>& stats) {
  if (!(options.improve_quality > 0)) return;
  const auto t0 = std::chrono::steady_clock::now();
  ImproveOptions io;
  io.target = options.improve_quality;
  io.max_passes = options.improve_passes;
  io.focus_target = options.improve_focus_quality;
  io.focus_passes = options.improve_focus_passes;
  io.collapse_first = options.improve_collapse_first;
  const ImproveStats imp = improve_mesh(m, io);
  stats["improve_edge_removals"] = double(imp.edge_removals);
  stats["improve_flips23"] = double(imp.flips23);
  stats["improve_flips32"] = double(imp.flips32);
  stats["improve_smoothed"] = double(imp.smoothed);
  stats["improve_inserted"] = double(imp.inserted);
  stats["improve_inserted_above"] = double(imp.inserted_above);
  stats["improve_collapsed"] = double(imp.collapsed);
  stats["improve_passes"] = double(imp.passes);
  stats["improve_focus_passes"] = double(imp.focus_passes);
  stats["improve_bad_before"] = double(imp.bad_before);
  stats["improve_attempts"] = double(imp.attempts);
  stats["improve_seconds"] = seconds_since(t0);
  stats["q_min_before_improve"] = imp.q_before;
}

}  // namespace

VolumeResult mesh_delaunay(const TriangleSoup& surface, const DelaunayMeshOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  VolumeResult result;
  result.mesh.points = surface.points;
  if (surface.triangles.empty()) return result;
  // The vertices the triangles use, numbered compactly for the triangulation.
  std::vector<u32> local(surface.points.size(), kNone), global;
  std::vector<std::array<u32, 3>> faces;
  std::vector<int> labels;
  for (const Triangle& t : surface.triangles) {
    std::array<u32, 3> f;
    for (int i = 0; i < 3; ++i) {
      const u32 v = t.v[i].value;
      if (local[v] == kNone) {
        local[v] = static_cast<u32>(global.size());
        global.push_back(v);
      }
      f[i] = local[v];
    }
    faces.push_back(f);
    labels.push_back(t.label);
  }
  std::vector<Point3> pts;
  for (u32 v : global) pts.push_back(surface.points[v]);

  std::optional<Recovery> rec_once;
  // Recovery and the cells' labels; false where patches are asked for and there are none.
  const auto recover = [&](bool patches) {
    try {
      rec_once.emplace(pts, faces, options, false, patches);
      if (patches && rec_once->patch_joins() == 0) return false;
      rec_once->recover();
    } catch (const delaunay_detail::FacePointsOnEdges&) {
      rec_once.emplace(pts, faces, options, true, patches);
      rec_once->recover();
    }
    rec_once->classify();
    return true;
  };
  try {
    recover(false);
  } catch (const std::runtime_error& first) {
    // Again with the faces coplanar to rounding joined into patches (Recovery's
    // find_patches), where there are such: CAD planes off the axes.
    bool again = false;
    try {
      again = recover(true);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string(first.what()) + "; again with faces coplanar to rounding as one: " + e.what());
    }
    if (!again) throw;
  }
  Recovery& rec = *rec_once;
  const double t_recover = seconds_since(t0);
  const auto t_refine0 = std::chrono::steady_clock::now();
  // Refinement's points are capped at N_V + 1000 unless the caller sets the cap: sliver removal
  // collapses most of them again (cheese: 35,516 under 4 N_V + 1000 took sliver removal from
  // 27 s to 38 s and q_min from 1.4e-3 to 6e-4). Where that leaves Steiner points on the
  // surface the method runs again with 4 N_V + 1000: their room came from those points
  // (hinge.stl: 3,392 of them, and none left on the surface; 1,608, and some left).
  const std::size_t refine_cap = options.max_refine_points ? options.max_refine_points : pts.size() + 1000;
  const std::size_t refined = options.refine_quality > 0 ? rec.refine(options.refine_quality, refine_cap) : 0;
  const double t_refine = seconds_since(t_refine0);
  const auto t_conform0 = std::chrono::steady_clock::now();
  Conformed conf = conform(rec, rec.inside_cells(), labels, options.placement_floor);
  const double t_conform = seconds_since(t_conform0);
  const std::size_t left = conf.left;
  if (left > 0 && options.max_refine_points == 0 && refined == refine_cap) {
    DelaunayMeshOptions more = options;
    more.max_refine_points = 4 * pts.size() + 1000;
    VolumeResult again = mesh_delaunay(surface, more);
    again.stats["refinement_retried"] = 1;
    again.stats["seconds"] = seconds_since(t0);
    return again;
  }
  TetMesh& m = conf.mesh;
  // Only a mesh that keeps the surface: the pipeline discards the others or, with
  // split_surface, keeps one whose worst tets lie flat on the points left, which no flip mends.
  if (left == 0) remove_slivers(m, options, result.stats);

  // Back to the surface's numbering; the Steiner points the tets use after its points (points
  // collapsed or remeshed away are used by none).
  std::vector<u32> to_global(m.points.size(), kNone);
  std::vector<bool> used(m.points.size(), false);
  for (const auto& t : m.tets)
    for (VertexId x : t) used[x.value] = true;
  for (u32 i = 0; i < m.points.size(); ++i) {
    if (i < global.size()) {
      to_global[i] = global[i];
    } else if (used[i]) {
      to_global[i] = static_cast<u32>(result.mesh.points.size());
      result.mesh.points.push_back(m.points[i]);
    }
  }
  for (const auto& t : m.tets)
    result.mesh.tets.push_back({VertexId(to_global[t[0].value]), VertexId(to_global[t[1].value]),
                                VertexId(to_global[t[2].value]), VertexId(to_global[t[3].value])});
  result.mesh.region = m.region;
  for (const auto& b : m.boundary)
    result.mesh.boundary.push_back({{VertexId(to_global[b.v[0].value]), VertexId(to_global[b.v[1].value]),
                                     VertexId(to_global[b.v[2].value])},
                                    b.label});
  result.surface_kept = left == 0;
  result.surface_split = left > 0;
  auto& s = result.stats;
  s["tets"] = double(result.mesh.tets.size());
  s["steiner_on_edges"] = double(rec.steiner_edges());
  s["steiner_on_faces"] = double(rec.steiner_faces());
  s["hole_points"] = double(rec.hole_points());
  s["patch_joins"] = double(rec.patch_joins());
  s["steiner_left_on_surface"] = double(left);
  s["steiner_copies"] = double(conf.copies);
  s["steiner_collapsed"] = double(conf.collapsed);
  s["steiner_stars_remeshed"] = double(conf.remeshed);
  s["steiner_stars_smoothed"] = double(conf.smoothed);
  s["layered_faces"] = double(rec.layered_faces());
  s["recovery_rounds"] = double(rec.rounds());
  s["recovery_onto_edges"] = rec.onto_edges() ? 1 : 0;
  s["refinement_points"] = double(refined);
  s["conformity_failed_fan"] = double(conf.failures.fan);
  s["conformity_failed_polygon"] = double(conf.failures.polygon);
  s["conformity_failed_position"] = double(conf.failures.position);
  s["conformity_failed_fit"] = double(conf.failures.fit);
  s["recovery_seconds"] = t_recover;
  s["refinement_seconds"] = t_refine;
  s["conformity_seconds"] = t_conform;
  s["seconds"] = seconds_since(t0);
  return result;
}

namespace {

/// The region the AFT left, grown by `layers` layers of its tets (those with a vertex on the
/// region's boundary): the tets kept, and the region's outward boundary.
void grow_cavity(const TetMesh& mesh, const Front& leftover, int layers, std::vector<bool>& keep,
                 TriangleSoup& cavity) {
  const bool all = layers >= (1 << 30);  // the whole domain
  keep.assign(mesh.tets.size(), !all);
  std::vector<bool> on(mesh.points.size(), false);
  for (const Triangle& t : leftover.triangles)
    for (VertexId v : t.v) on[v.index()] = true;
  for (int l = 0; l < layers && !all; ++l) {
    std::vector<bool> next = on;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      if (!keep[t]) continue;
      const auto& T = mesh.tets[t];
      if (on[T[0].index()] || on[T[1].index()] || on[T[2].index()] || on[T[3].index()]) {
        keep[t] = false;
        for (VertexId v : T) next[v.index()] = true;
      }
    }
    on = std::move(next);
  }
  // Oriented faces: the leftover's and the taken tets' outward faces; opposite pairs cancel.
  std::unordered_map<FaceKey, std::pair<std::array<u32, 3>, int>, FaceKeyHash> faces;
  auto add = [&](const std::array<u32, 3>& f, int label) {
    int o;
    const FaceKey k = face_key(f, o);
    const auto it = faces.find(k);
    if (it == faces.end()) {
      faces.emplace(k, std::make_pair(f, label));
    } else {
      int o2;
      face_key(it->second.first, o2);
      if (o2 != o) faces.erase(it);  // an inner face of the grown region
    }
  };
  for (const Triangle& t : leftover.triangles) add({t.v[0].value, t.v[1].value, t.v[2].value}, t.label);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (keep[t]) continue;
    const auto& T = mesh.tets[t];
    for (const auto& l : kTetFaces) add({T[l[0]].value, T[l[1]].value, T[l[2]].value}, 0);
  }
  cavity.points = mesh.points;
  cavity.triangles.clear();
  for (const auto& [k, f] : faces)
    cavity.triangles.push_back({{VertexId(f.first[0]), VertexId(f.first[1]), VertexId(f.first[2])}, f.second});
  std::sort(cavity.triangles.begin(), cavity.triangles.end(), [](const Triangle& a, const Triangle& b) {
    return std::tie(a.v[0], a.v[1], a.v[2]) < std::tie(b.v[0], b.v[1], b.v[2]);
  });
}

/// The Delaunay fallback on what the AFT left (r), merged with the AFT's tets; throws when no
/// attempt keeps the surface (or, with split_surface, refines it). `whole`: whether the whole
/// domain (the Delaunay method alone) is among the attempts, or the only one.
enum class Whole { Also, Only, Not };
/// Where mesh_aft_delaunay's time went, over all its AFT runs and fallback attempts (the kept
/// attempt's own counters are the delaunay_* stats; this adds those of the discarded ones).
struct FallbackLog {
  double aft_seconds = 0;       ///< every AFT run
  int attempts = 0;             ///< the Delaunay method's runs, kept or not
  double attempt_seconds = 0;   ///< their time
  bool whole_in_parallel = false;  ///< the whole domain's attempt was taken from the second thread
  void write(std::map<std::string, double>& stats) const {
    stats["aft_seconds"] = aft_seconds;
    if (whole_in_parallel) stats["whole_in_parallel"] = 1;
    stats["fallback_attempts"] = attempts;
    stats["fallback_seconds"] = attempt_seconds;
  }
};
/// The whole domain's attempt, the Delaunay method on the input surface as fall_back makes it,
/// on a thread of its own from the start of mesh_aft_delaunay (whole_in_parallel). take() waits
/// for it and hands back what the attempt made in turn gives: its mesh or its exception (the
/// method is deterministic and keeps no state between calls; its counters are thread-local).
/// Where it is not taken, the destructor cancels it (throw_if_cancelled in the method's loops)
/// and waits for the thread.
class WholeInParallel {
 public:
  WholeInParallel(const TriangleSoup& surface, const DelaunayMeshOptions& o)
      : thread_([this, &surface, o] { run(surface, o); }) {}
  ~WholeInParallel() {
    cancel_.store(true, std::memory_order_relaxed);
    if (thread_.joinable()) thread_.join();
  }
  WholeInParallel(const WholeInParallel&) = delete;
  WholeInParallel& operator=(const WholeInParallel&) = delete;

  bool available() const { return thread_.joinable(); }
  /// The attempt's result (once: then available() is false); `seconds` its own run time.
  VolumeResult take(double& seconds) {
    thread_.join();
    seconds = seconds_;
    if (error_) std::rethrow_exception(error_);
    return std::move(result_);
  }

 private:
  void run(const TriangleSoup& surface, const DelaunayMeshOptions& o) {
    const CancelScope scope(cancel_);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      result_ = mesh_delaunay(surface, o);
    } catch (const Cancelled&) {
    } catch (...) {
      error_ = std::current_exception();
    }
    seconds_ = seconds_since(t0);
  }
  std::atomic<bool> cancel_{false};
  VolumeResult result_;
  std::exception_ptr error_;
  double seconds_ = 0;
  std::thread thread_;  // last: the members above exist before the thread starts
};

VolumeResult fall_back(const TriangleSoup& surface, VolumeResult r, const DelaunayMeshOptions& delaunay,
                       std::chrono::steady_clock::time_point t0, Whole whole_attempt, FallbackLog& log,
                       WholeInParallel* parallel = nullptr) {
  r.stats["delaunay_tets"] = 0;
  r.stats["delaunay_layers"] = 0;
  if (r.leftover.triangles.empty()) {
    log.write(r.stats);
    r.stats["seconds"] = seconds_since(t0);
    return r;
  }
  // The Delaunay method on the leftover; where it cannot keep the cavity's surface (thin,
  // badly shaped cavities), on the cavity grown by layers of the AFT's tets around it.
  // A valid cavity mesh whose worst tet is below accept_quality is kept as a candidate while
  // up to quality_layers more layers are tried for a better one.
  std::string why;
  VolumeResult best;
  double best_q = -1;
  int first_ok = -1;
  // split_surface: the attempt with the fewest Steiner points left on the surface, should none
  // keep it.
  VolumeResult split;
  double split_left = INFINITY;
  // Layer counts min_layers..max_layers, then the whole domain (the Delaunay method alone).
  // An AFT stopped by its work budget (ever smaller tets, or a front that tests on without
  // advancing) leaves a large, ragged front (femur: 148,000 faces from 7,798): the whole domain
  // is tried first.
  constexpr int kWhole = 1 << 30;
  const bool whole_first = delaunay.whole_first_over_budget && r.stats.count("over_budget") &&
                           r.stats.at("over_budget") > 0;
  std::vector<int> attempts;
  if (whole_attempt == Whole::Only) {
    attempts.push_back(kWhole);
  } else {
    if (whole_first && whole_attempt == Whole::Also) attempts.push_back(kWhole);
    for (int l = delaunay.min_layers; l <= delaunay.max_layers; ++l) attempts.push_back(l);
    if (!whole_first && whole_attempt == Whole::Also) attempts.push_back(kWhole);
  }
  bool tried_whole = false;
  for (const int layers : attempts) {
    if (tried_whole && !whole_first) break;  // the last try was made
    if (first_ok >= 0 && layers > first_ok + delaunay.quality_layers) break;
    std::vector<bool> keep;
    TriangleSoup cavity;
    grow_cavity(r.mesh, r.leftover, layers, keep, cavity);
    const bool whole = std::find(keep.begin(), keep.end(), true) == keep.end();
    if (whole && (tried_whole || whole_attempt == Whole::Not)) continue;  // made already
    tried_whole = tried_whole || whole;
    // The whole domain is the input itself, as given (the Delaunay method depends on the order
    // of points and faces: so the pipeline fails only where `--mesher delaunay` fails too).
    if (whole) cavity = surface;
    // A cavity that needs more Steiner points than this is better grown than recovered: the
    // AFT's thin leftovers can make recovery run on to its cap (couplingdown: 27,000 points in
    // 28 s, then a collision; two layers more: 2,400 points in 1 s). The whole domain gets the
    // full cap.
    DelaunayMeshOptions o = delaunay;
    if (!whole && o.max_steiner == 0) {
      std::unordered_set<std::uint32_t> used;
      for (const Triangle& t : cavity.triangles)
        for (VertexId x : t.v) used.insert(x.value);
      o.max_steiner = 5 * used.size() + 1000;
    }
    VolumeResult d;
    const auto ta = std::chrono::steady_clock::now();
    ++log.attempts;
    // The whole domain's attempt may be running beside the AFT already: its time is its own run's.
    const bool from_thread = whole && parallel != nullptr && parallel->available();
    double thread_seconds = 0;
    if (from_thread) log.whole_in_parallel = true;
    try {
      d = from_thread ? parallel->take(thread_seconds) : mesh_delaunay(cavity, o);
      log.attempt_seconds += from_thread ? thread_seconds : seconds_since(ta);
    } catch (const std::runtime_error& e) {
      log.attempt_seconds += from_thread ? thread_seconds : seconds_since(ta);
      why = e.what();
      continue;
    }
    const double left = d.stats.count("steiner_left_on_surface") ? d.stats.at("steiner_left_on_surface") : 0;
    if (!d.surface_kept && !(delaunay.split_surface && d.surface_split && left < split_left)) {
      why = "Steiner points left on the cavity's surface";
      continue;
    }
    const Certificate c = certify_result(d, cavity);
    if (!c.valid) {
      why = c.problems.empty() ? "invalid cavity mesh" : c.problems.front();
      continue;
    }
    // Merge: the AFT's kept tets, the fallback's tets, its new points after the AFT's.
    VolumeResult out;
    out.mesh.points = d.mesh.points;
    for (std::size_t t = 0; t < r.mesh.tets.size(); ++t)
      if (keep[t]) {
        out.mesh.tets.push_back(r.mesh.tets[t]);
        out.mesh.region.push_back(r.mesh.region[t]);
      }
    for (std::size_t t = 0; t < d.mesh.tets.size(); ++t) {
      out.mesh.tets.push_back(d.mesh.tets[t]);
      out.mesh.region.push_back(d.mesh.region[t]);
    }
    out.stats = r.stats;
    if (d.surface_kept) {
      out.mesh.boundary = surface.triangles;  // the whole surface, kept
      out.surface_kept = true;
    } else {
      // The boundary faces, labelled from the input's triangles and the cavity mesh's (those on
      // the cavity's faces between AFT tets are inner faces now).
      out.surface_kept = false;
      out.surface_split = true;
      out.mesh.boundary = surface.triangles;
      out.mesh.boundary.insert(out.mesh.boundary.end(), d.mesh.boundary.begin(), d.mesh.boundary.end());
      out.mesh.boundary = boundary_of(out.mesh).triangles;
    }
    for (const auto& [k, v] : d.stats) out.stats["delaunay_" + k] = v;
    out.stats["delaunay_tets"] = double(d.mesh.tets.size());
    out.stats["delaunay_layers"] = layers;
    out.stats["delaunay_cavity_faces"] = double(cavity.triangles.size());
    out.stats["tets"] = double(out.mesh.tets.size());
    const double q = quality_report(out.mesh).q_min;
    out.stats["q_min"] = q;
    if (!d.surface_kept) {  // a candidate should no attempt keep the surface
      why = "Steiner points left on the cavity's surface";
      // Points left on the cavity's faces between it and the AFT's tets split those faces on
      // one side only: the merged mesh must refine the input surface itself.
      if (certify_refinement(out.mesh, surface).valid) {
        split_left = left;
        split = std::move(out);
      }
      continue;
    }
    if (first_ok < 0) first_ok = layers;
    if (q > best_q) best_q = q, best = std::move(out);
    if (best_q >= delaunay.accept_quality || (whole_first && whole)) break;
  }
  if (best_q >= -0.5) {
    log.write(best.stats);
    best.stats["seconds"] = seconds_since(t0);
    return best;
  }
  if (split_left < INFINITY) {
    log.write(split.stats);
    split.stats["seconds"] = seconds_since(t0);
    return split;
  }
  throw std::runtime_error("aft+delaunay: the Delaunay fallback could not mesh the " +
                           std::to_string(r.leftover.triangles.size()) +
                           " leftover faces with their surface kept (" + why + ")" +
                           (delaunay.split_surface ? "" : "; split_surface = true (--split-surface) keeps the Steiner points on it instead"));
}

}  // namespace

VolumeResult mesh_aft_delaunay(const TriangleSoup& surface, const AftOptions& aft,
                               const DelaunayMeshOptions& delaunay) {
  const auto t0 = std::chrono::steady_clock::now();
  FallbackLog log;
  // Every path below may come to the whole domain's attempt (the AFT's first fallback): on a
  // second core it starts now.
  std::optional<WholeInParallel> parallel;
  if (delaunay.whole_in_parallel && std::thread::hardware_concurrency() > 1) {
    try {
      parallel.emplace(surface, delaunay);
    } catch (const std::system_error&) {  // no thread to be had: the attempt is made in turn
    }
  }
  WholeInParallel* beside = parallel ? &*parallel : nullptr;
  // The run's time includes the wait for a whole domain's attempt that was not taken to stop.
  auto done = [&](VolumeResult out) {
    parallel.reset();
    out.stats["seconds"] = seconds_since(t0);
    return out;
  };
  VolumeResult r = mesh_aft(surface, aft);
  log.aft_seconds = seconds_since(t0);
  auto stat = [&](const char* k) { return r.stats.count(k) && r.stats.at(k) > 0; };
  // The AFT stopped early, at a repair cycle's cascade (AftOptions::max_repair_growth),
  // testing far more than advancing (early_max_tests_per_step) or after repairs that took out
  // many tets (max_removed_per_face), where it would have gone on to the work budget and the
  // fallback would mesh the whole domain first: the same attempt, made sooner. Or it skipped
  // strict repair cycles that stalled (skip_stalled_strict), which on the corpus leaves the
  // same tets. Where the fallback then fails, the AFT runs again without these four shortcuts
  // and the fallback takes what it leaves (on the corpus only mpi.off: the Delaunay method fails
  // on it alone, and on the 116 faces the strict cycles leave, but meshes the front of its
  // cascade). The whole domain is not tried again: the same input, the same failure.
  const bool early = stat("repair_cascade") || stat("early_test_rate") || stat("repair_removals");
  if (!early && !stat("strict_cycles_skipped"))
    return done(fall_back(surface, std::move(r), delaunay, t0, Whole::Also, log, beside));
  try {
    return done(fall_back(surface, std::move(r), delaunay, t0, early ? Whole::Only : Whole::Also, log, beside));
  } catch (const std::runtime_error&) {
  }
  parallel.reset();  // not needed again (cancelled, where it was not taken)
  AftOptions again = aft;
  again.max_repair_growth = 0;
  again.early_max_tests_per_step = 0;
  again.max_removed_per_face = 0;
  again.skip_stalled_strict = false;
  const auto t1 = std::chrono::steady_clock::now();
  VolumeResult second = mesh_aft(surface, again);
  log.aft_seconds += seconds_since(t1);
  VolumeResult out = fall_back(surface, std::move(second), delaunay, t0, Whole::Not, log);
  out.stats["aft_runs"] = 2;
  return out;
}

}  // namespace tetfront
