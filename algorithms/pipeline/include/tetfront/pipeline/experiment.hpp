// An experiment: a config file (TOML) naming a surface source and a volume mesher by strategy
// name with their parameters, parameter sweeps (any parameter given as an array), and repeats.
//
//   name = "smoke"              # results/<name>/; default: the file's stem
//   description = "..."
//   repeats = 3                 # timings are the median over repeats
//   [source]
//   strategy = "box"
//   n = [2, 4, 8]               # a sweep: one run point per value (cartesian product)
//   [mesher]
//   strategy = "cgal-mesh3"
//   cell_size = 0.2
//   stat_columns = ["repairs"]  # (top level) mesher statistics shown as extra columns
// or, to run several meshers side by side on every source point (their parameters cannot be
// swept; the label, default the strategy, is a column "mesher" in the tables):
//   [[mesher]]
//   strategy = "aft"
//   [[mesher]]
//   label = "cgal"
//   strategy = "cgal-mesh3"
//   [reference]                 # another package's published numbers, set beside ours
//   title = "the paper's Table 1"
//   columns = ["N_F", "N_T", "time/N_T (us)"]
//   rows = [[132, 132, 227.3], ...]
//
// Loading checks everything (unknown keys, unknown strategies, wrong types: errors name the file
// and line) before any run.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tetfront/mesh/certificate.hpp"
#include "tetfront/pipeline/registry.hpp"

namespace tetfront {

struct RunPoint {
  std::vector<std::pair<std::string, std::string>> sweep;  ///< ("source.n", "8"), ...
  std::string source_name, mesher_name;
  std::string mesher_label;  ///< the [[mesher]] label (default: the strategy)
  SourceStage source;
  VolumeStage mesher;
  std::string label() const;  ///< "n=8" or "base" without sweep
};

struct Experiment {
  std::string name, description;
  std::filesystem::path file;
  std::string config_text;
  int repeats = 1;
  std::vector<RunPoint> points;
  std::vector<std::string> sweep_keys;  ///< the swept parameters, in order of appearance
  std::vector<std::string> stat_columns;  ///< mesher statistics shown as columns
  struct Reference {
    std::string title, note;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
  } reference;  ///< empty columns: none
};

Experiment load_experiment(const std::filesystem::path& file);

/// A volume mesher from a config file holding only a [mesher] table (its 'strategy' optional,
/// default `strategy`); with an empty path, `strategy` with its defaults. `overrides` (from the
/// command line) replace the file's values.
VolumeStage load_mesher(const std::filesystem::path& file, const std::string& strategy,
                        const std::vector<std::pair<std::string, ParamValue>>& overrides = {});

struct RunRecord {
  std::size_t n_faces = 0;            ///< input surface triangles
  std::size_t n_tets = 0, n_vertices = 0, leftover_faces = 0;
  std::vector<double> seconds;        ///< mesher wall time per repeat
  double volume_fraction = 0;         ///< tet volume / volume enclosed by the input
  bool surface_kept = true, valid = false;
  std::string first_problem;          ///< the certificate's first complaint, if any
  QualityReport quality;
  std::map<std::string, double> stats;  ///< the mesher's statistics (last repeat)
  std::vector<std::size_t> log_q_histogram;  ///< counts per bin of log10 q in [-8, 0], 32 bins,
                                             ///< plus a first bin for q <= 1e-8
};

struct RunOptions {
  bool progress = false;  ///< progress lines on stderr
};

/// Runs every point `repeats` times; the input surface of each point must pass the surface
/// checks (ConfigError otherwise, with the reasons); every result is certified.
std::vector<RunRecord> run_experiment(const Experiment& e, const RunOptions& o);

/// Writes table.md, table.csv, quality.csv and quality.png into dir (atomically, file by file).
/// Returns the files written.
std::vector<std::filesystem::path> write_results(const Experiment& e,
                                                 const std::vector<RunRecord>& records,
                                                 const std::filesystem::path& dir);

/// Median and extremes of a sample.
struct Spread {
  double median = 0, min = 0, max = 0;
};
Spread spread(std::vector<double> v);

}  // namespace tetfront
