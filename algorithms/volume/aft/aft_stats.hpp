// The advancing front's statistics (AftOptions::profile adds its timings): the counters one run
// keeps, and their names in VolumeResult::stats. Internal to algorithms/volume/aft/.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <string>

namespace tetfront::aft {

struct Stats {
  std::size_t rounds = 0, steps = 0, candidates = 0, new_points = 0;
  std::size_t rejected_orientation = 0, rejected_quality = 0, rejected_intersection = 0,
              rejected_inverted_face = 0, rejected_front_dihedral = 0, visited = 0;
  std::size_t near_faces = 0, conflict_tests = 0, repairs = 0, tets_removed = 0, stars = 0;
  bool over_budget = false;
  bool repair_cascade = false;  ///< over budget by AftOptions::max_repair_growth
  bool early_test_rate = false;  ///< over budget by AftOptions::early_max_tests_per_step
  bool repair_removals = false;  ///< over budget by AftOptions::max_removed_per_face
  std::size_t strict_skipped = 0;  ///< strict repair cycles skipped (AftOptions::skip_stalled_strict)
  std::size_t left_by_advance = 0;  ///< the front the first advancing stage left (the paper's)
  double t_octree = 0, t_intersection = 0, t_update = 0, t_total = 0;
};

/// Accumulates wall time into a counter when profiling.
class Timer {
 public:
  Timer(bool on, double& into) : on_(on), into_(into) {
    if (on_) t0_ = std::chrono::steady_clock::now();
  }
  ~Timer() {
    if (on_) into_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  bool on_;
  double& into_;
  std::chrono::steady_clock::time_point t0_;
};

/// The counters under their names in `out`, with the predicates' layer counts (kernel/stats.hpp)
/// and the run's tets, largest front and leftover faces.
void report(const Stats& st, std::size_t tets, std::size_t max_front, std::size_t leftover_faces,
            bool profile, std::map<std::string, double>& out);

}  // namespace tetfront::aft
