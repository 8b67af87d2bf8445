// The result tables (Markdown and CSV) with provenance, and the quality histogram plot.

#include <sys/utsname.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tetfront/mesh/atomic_file.hpp"
#include "tetfront/pipeline/build_info.hpp"
#include "tetfront/pipeline/experiment.hpp"

namespace tetfront {
namespace {

std::string run_command(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 256> buf;
  while (fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string git_commit() {
  const std::string dir = TETFRONT_SOURCE_DIR;
  std::string commit = run_command("git -C '" + dir + "' rev-parse --short=12 HEAD 2>/dev/null");
  if (commit.empty()) return "unknown (not a git checkout)";
  // Changes to results/ itself (an earlier run's tables) do not make the code uncommitted.
  if (!run_command("git -C '" + dir + "' status --porcelain --untracked-files=no -- . ':!results' 2>/dev/null").empty())
    commit += " (with uncommitted changes)";
  return commit;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string fmt(double x, int digits = 4) {
  std::ostringstream os;
  os << std::setprecision(digits) << x;
  return os.str();
}

/// Runs scripts/SCRIPT with the quoted arguments under Debian's python3; throws naming `what`.
void run_plot(const std::string& script, const std::vector<std::string>& args, const char* what) {
  std::string cmd = std::string("/usr/bin/python3 '") + TETFRONT_SOURCE_DIR + "/scripts/" + script + "'";
  for (const std::string& a : args) cmd += " '" + a + "'";
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error(std::string("the ") + what + " plot failed: " + cmd +
                             " (needs Debian's python3-matplotlib; run scripts/install-deps)");
}

const char* kHistogramHeads[8] = {"q>1e-1", "q>1e-2", "q>1e-3", "q>1e-4",
                                  "q>1e-5", "q>1e-6", "q>1e-7", "q>1e-8"};

}  // namespace

std::vector<std::filesystem::path> write_results(const Experiment& e,
                                                 const std::vector<RunRecord>& records,
                                                 const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> written;

  std::vector<std::string> heads = e.sweep_keys;
  for (auto& h : heads) h = h.substr(h.find('.') + 1);
  const std::vector<std::string> cols = {"N_F", "N_V", "N_T", "time (s)", "spread (s)",
                                         "time/N_T (us)", "tets/s", "volume fraction", "leftover faces",
                                         "q_min"};

  // Markdown.
  write_file_atomically(dir / "table.md", [&](std::ostream& md) {
    md << "# " << e.name << "\n\n";
    if (!e.description.empty()) md << e.description << "\n\n";
    std::vector<std::string> meshers;  // distinct, in order of appearance
    for (const RunPoint& p : e.points) {
      const std::string m = p.mesher_label == p.mesher_name || p.mesher_label.empty()
                                ? "`" + p.mesher_name + "`"
                                : p.mesher_label + " (`" + p.mesher_name + "`)";
      if (std::find(meshers.begin(), meshers.end(), m) == meshers.end()) meshers.push_back(m);
    }
    md << (meshers.size() > 1 ? "Meshers " : "Mesher ");
    for (std::size_t i = 0; i < meshers.size(); ++i) md << (i ? ", " : "") << meshers[i];
    md << " on source `" << (e.points.empty() ? "" : e.points.front().source_name)
       << "`; time is the median of "
       << e.repeats << " run" << (e.repeats > 1 ? "s" : "") << ", spread is min-max.\n\n|";
    for (const auto& h : heads) md << " " << h << " |";
    for (const auto& c : cols) md << " " << c << " |";
    for (const auto& c : e.stat_columns) md << " " << c << " |";
    for (const char* h : kHistogramHeads) md << " " << h << " |";
    md << " min dihedral | max dihedral | valid | surface kept |\n|";
    for (std::size_t i = 0; i < heads.size() + cols.size() + e.stat_columns.size() + 8 + 4; ++i)
      md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < records.size(); ++i) {
      const RunRecord& r = records[i];
      const Spread s = spread(r.seconds);
      md << "|";
      for (const auto& [k, v] : e.points[i].sweep) md << " " << v << " |";
      md << " " << r.n_faces << " | " << r.n_vertices << " | " << r.n_tets << " | " << fmt(s.median)
         << " | " << fmt(s.min) << "-" << fmt(s.max) << " | "
         << (r.n_tets ? fmt(1e6 * s.median / double(r.n_tets)) : "-") << " | "
         << (r.n_tets && s.median > 0 ? fmt(double(r.n_tets) / s.median, 3) : "-") << " | "
         << fmt(r.volume_fraction, 8) << " | " << r.leftover_faces << " | " << fmt(r.quality.q_min)
         << " |";
      for (const auto& c : e.stat_columns) {
        const auto it = r.stats.find(c);
        md << " " << (it == r.stats.end() ? "-" : fmt(it->second, 6)) << " |";
      }
      for (std::size_t c : r.quality.above) md << " " << c << " |";
      md << " " << fmt(r.quality.min_dihedral_deg) << " | " << fmt(r.quality.max_dihedral_deg)
         << " | " << (r.valid ? "yes" : "NO: " + r.first_problem) << " | "
         << (r.surface_kept ? "yes" : "no (remeshed)") << " |\n";
    }
    const auto& ref = e.reference;
    if (!ref.columns.empty()) {
      md << "\n## Reference: " << ref.title << "\n\n";
      if (!ref.note.empty()) md << ref.note << "\n\n";
      md << "|";
      for (const auto& c : ref.columns) md << " " << c << " |";
      md << "\n|";
      for (std::size_t i = 0; i < ref.columns.size(); ++i) md << "---|";
      md << "\n";
      for (const auto& row : ref.rows) {
        md << "|";
        for (const auto& c : row) md << " " << c << " |";
        md << "\n";
      }
    }
    utsname u{};
    uname(&u);
    md << "\n## Provenance\n\n"
       << "- config: `" << e.file.string() << "`\n"
       << "- git commit: " << git_commit() << "\n"
       << "- compiler: " << TETFRONT_COMPILER << ", build type " << TETFRONT_BUILD_TYPE
       << ", flags `" << TETFRONT_CXX_FLAGS << "`\n"
       << "- date: " << utc_now() << "\n"
       << "- machine: " << cpu_model() << ", " << std::thread::hardware_concurrency()
       << " hardware threads, " << u.sysname << " " << u.release << "\n"
       << "- repeats: " << e.repeats << "\n\n"
       << "```toml\n" << e.config_text << (e.config_text.ends_with('\n') ? "" : "\n") << "```\n";
  });
  written.push_back(dir / "table.md");

  // CSV: full precision, one header line.
  write_file_atomically(dir / "table.csv", [&](std::ostream& csv) {
    csv << std::setprecision(17);
    for (const auto& h : heads) csv << h << ",";
    csv << "N_F,N_V,N_T,time_median_s,time_min_s,time_max_s,time_per_tet_s,tets_per_s,volume_fraction,"
           "leftover_faces,q_min,q_mean";
    for (const auto& c : e.stat_columns) csv << "," << c;
    for (const char* h : kHistogramHeads) csv << "," << h;
    csv << ",min_dihedral_deg,max_dihedral_deg,valid,surface_kept\n";
    for (std::size_t i = 0; i < records.size(); ++i) {
      const RunRecord& r = records[i];
      const Spread s = spread(r.seconds);
      for (const auto& [k, v] : e.points[i].sweep) csv << v << ",";
      csv << r.n_faces << "," << r.n_vertices << "," << r.n_tets << "," << s.median << "," << s.min
          << "," << s.max << "," << (r.n_tets ? s.median / double(r.n_tets) : 0.0) << ","
          << (r.n_tets && s.median > 0 ? double(r.n_tets) / s.median : 0.0) << ","
          << r.volume_fraction << "," << r.leftover_faces << "," << r.quality.q_min << ","
          << r.quality.q_mean;
      for (const auto& c : e.stat_columns) {
        const auto it = r.stats.find(c);
        csv << ",";
        if (it != r.stats.end()) csv << it->second;
      }
      for (std::size_t c : r.quality.above) csv << "," << c;
      csv << "," << r.quality.min_dihedral_deg << "," << r.quality.max_dihedral_deg << ","
          << (r.valid ? 1 : 0) << "," << (r.surface_kept ? 1 : 0) << "\n";
    }
  });
  written.push_back(dir / "table.csv");

  // The histogram of log10 q per run point, and its plot.
  write_file_atomically(dir / "quality.csv", [&](std::ostream& q) {
    q << "run,log10_q_low,log10_q_high,count\n";
    for (std::size_t i = 0; i < records.size(); ++i) {
      const auto& h = records[i].log_q_histogram;
      const std::string label = e.points[i].label();
      q << '"' << label << "\",-inf,-8," << (h.empty() ? 0 : h[0]) << "\n";
      for (std::size_t b = 1; b < h.size(); ++b)
        q << '"' << label << "\"," << -8 + 0.25 * double(b - 1) << "," << -8 + 0.25 * double(b)
          << "," << h[b] << "\n";
    }
  });
  written.push_back(dir / "quality.csv");
  run_plot("plot-quality", {(dir / "quality.csv").string(), (dir / "quality.png").string(), e.name},
           "quality");
  written.push_back(dir / "quality.png");

  if (!e.reference.columns.empty()) {
    write_file_atomically(dir / "reference.csv", [&](std::ostream& csv) {
      for (std::size_t i = 0; i < e.reference.columns.size(); ++i)
        csv << (i ? "," : "") << '"' << e.reference.columns[i] << '"';
      csv << "\n";
      for (const auto& row : e.reference.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) csv << (i ? "," : "") << '"' << row[i] << '"';
        csv << "\n";
      }
    });
    written.push_back(dir / "reference.csv");
  }
  // Time per tet against front size, when the front size varies: the paper's Table 1 shape.
  std::set<std::size_t> sizes;
  for (const RunRecord& r : records) sizes.insert(r.n_faces);
  if (sizes.size() > 1) {
    run_plot("plot-scaling", {dir.string(), e.name}, "scaling");
    written.push_back(dir / "scaling.png");
  }
  return written;
}

}  // namespace tetfront
