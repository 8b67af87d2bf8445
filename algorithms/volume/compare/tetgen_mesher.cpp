// TetGen as a comparison mesher: Debian's `tetgen` program, run as a child process.
//
// Pipeline: check the soup is closed and outward; make a private folder (mkdtemp under the
// system's temporary folder); write the input as in.smesh (TetGen's simple PLC: the points,
// 0-based, with 17 significant digits so they read back bit for bit, and the triangles as
// facets, no holes, no regions); run `stdbuf -oL tetgen SWITCHES in.smesh` with stdout and
// stderr to a log file in the folder; read in.1.node and in.1.ele back; remove the folder. The
// output is matched to the input by exact coordinates (TetGen writes 17 digits, so its copies
// of the input points are the input's), tets are oriented with the exact orient3d, and whether
// the surface was kept is checked, not assumed (common.hpp).
//
// Traps:
// - Switches: "-pYq1.4Q" does what it says; "-pYqQ1.4" silently drops the 1.4 (q takes only
//   the number right after it). They are passed as one argument, so they must be one word.
//   -Y keeps the input triangles (without it TetGen may split them with Steiner points, and
//   surface_kept comes out false); -Q silences it, apart from "Opening in.smesh.".
// - On errors TetGen aborts (SIGABRT, from an uncaught exception) after printing its message on
//   stdout, which is lost with a fully buffered stdout: stdbuf -oL makes it line buffered. The
//   error names the signal or the exit status and quotes the end of the log.
// - The child is started with posix_spawn, not fork, so it is safe in a threaded program.

#include "tetfront/volume/tetgen_mesher.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "common.hpp"

extern char** environ;

namespace tetfront {
namespace {

namespace fs = std::filesystem;
constexpr const char* kWho = "mesh_tetgen";

[[noreturn]] void fail(const std::string& why) {
  throw std::runtime_error(std::string(kWho) + ": " + why);
}

/// `name` if it has a slash (checked to be executable), else the first executable of that name
/// on PATH; empty if none.
std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "/usr/bin:/bin";
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string dir(rest.substr(0, colon));
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    if (colon == std::string_view::npos) return "";
    rest.remove_prefix(colon + 1);
  }
}

/// A private folder, removed with everything in it on every way out.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "tetfront-tetgen-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      fail("cannot make a temporary folder " + pattern + ": " + std::strerror(errno));
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest that reads back exactly
  return std::string(buf, r.ptr);
}

void write_smesh(const fs::path& file, const TriangleSoup& s) {
  std::ofstream os(file);
  os << "# part 1: points (0-based)\n" << s.points.size() << " 3 0 0\n";
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Point3& p = s.points[i];
    os << i << ' ' << shortest(p.x) << ' ' << shortest(p.y) << ' ' << shortest(p.z) << '\n';
  }
  os << "# part 2: facets\n" << s.triangles.size() << " 0\n";
  for (const Triangle& t : s.triangles)
    os << "3 " << t.v[0].index() << ' ' << t.v[1].index() << ' ' << t.v[2].index() << '\n';
  os << "# part 3: holes\n0\n# part 4: regions\n0\n";
  if (!os.flush()) fail("cannot write " + file.string());
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

/// The last lines of a log, indented, for an error message.
std::string tail_of(const std::string& log) {
  std::string t = log.size() > 1500 ? "..." + log.substr(log.size() - 1500) : log;
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  if (t.empty()) return " (no output)";
  std::string out = "; its output:";
  std::istringstream lines(t);
  for (std::string line; std::getline(lines, line);) out += "\n  | " + line;
  return out;
}

/// The numbers of a TetGen output file, line by line, comments ('#') and blank lines skipped.
class NumberLines {
 public:
  explicit NumberLines(const fs::path& file) : file_(file), text_(read_text(file)) {
    if (text_.empty()) fail("TetGen wrote no " + file.filename().string());
  }
  /// The next non-empty line's numbers; false at the end.
  bool next(std::vector<double>& v) {
    v.clear();
    while (pos_ < text_.size() && v.empty()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view line(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
      const char* p = line.data();
      const char* e = line.data() + line.size();
      while (p < e) {
        if (std::isspace(static_cast<unsigned char>(*p))) {
          ++p;
          continue;
        }
        double x;
        const auto r = std::from_chars(p, e, x);
        if (r.ec != std::errc()) fail(where() + ": not a number");
        v.push_back(x);
        p = r.ptr;
      }
    }
    return !v.empty();
  }
  std::string where() const { return file_.filename().string() + ":" + std::to_string(line_); }

 private:
  fs::path file_;
  std::string text_;
  std::size_t pos_ = 0, line_ = 0;
};

compare::ForeignMesh read_output(const fs::path& node_file, const fs::path& ele_file) {
  compare::ForeignMesh out;
  std::vector<double> v;
  NumberLines nodes(node_file);
  if (!nodes.next(v) || v.size() < 2 || v[1] != 3) fail(nodes.where() + ": not a 3D .node header");
  const std::size_t np = std::size_t(v[0]);
  long first = 0;
  out.points.reserve(np);
  for (std::size_t i = 0; i < np; ++i) {
    if (!nodes.next(v) || v.size() < 4) fail(nodes.where() + ": expected a point line");
    if (i == 0) first = long(v[0]);  // TetGen numbers from the input's first index (or -z)
    if (long(v[0]) != first + long(i)) fail(nodes.where() + ": points out of order");
    out.points.push_back({v[1], v[2], v[3]});
  }
  NumberLines eles(ele_file);
  if (!eles.next(v) || v.size() < 2 || (v[1] != 4 && v[1] != 10))
    fail(eles.where() + ": not a .ele header of tets");
  const std::size_t ne = std::size_t(v[0]);
  out.tets.reserve(ne);
  for (std::size_t t = 0; t < ne; ++t) {
    if (!eles.next(v) || v.size() < 5) fail(eles.where() + ": expected a tet line");
    std::array<std::uint32_t, 4> tet;
    for (int k = 0; k < 4; ++k) {
      const long idx = long(v[1 + k]) - first;
      if (idx < 0 || std::size_t(idx) >= np)
        fail(eles.where() + ": a tet refers to a missing point");
      tet[k] = std::uint32_t(idx);
    }
    out.tets.push_back(tet);
  }
  if (out.tets.empty()) fail("TetGen produced no tets");
  return out;
}

}  // namespace

void check_tetgen_switches(const std::string& s) {
  auto bad = [&s](const std::string& why) {
    throw std::invalid_argument(std::string(kWho) + ": switches \"" + s + "\": " + why);
  };
  if (s.size() < 2 || s[0] != '-') bad("must start with '-', e.g. \"-pYq1.4Q\"");
  for (char c : s)
    if (std::isspace(static_cast<unsigned char>(c))) bad("must be one word (no spaces)");
  if (s.find('p') == std::string::npos) bad("need 'p' (the input is a piecewise linear complex)");
  if (s.find_first_of("NE") != std::string::npos)
    bad("'N' and 'E' suppress the .node and .ele files the result is read from");
}

std::string tetgen_program(const std::string& given) {
  const std::string wanted = given.empty() ? "tetgen" : given;
  const std::string binary = find_program(wanted);
  if (binary.empty())
    fail("the TetGen program '" + wanted + "' " +
         (wanted.find('/') != std::string::npos ? "does not exist or is not executable"
                                                 : "was not found on PATH") +
         (given.empty() ? " (Debian's package tetgen; scripts/install-deps installs it)" : ""));
  return binary;
}

VolumeResult mesh_tetgen(const TriangleSoup& surface, const TetgenOptions& o) {
  compare::check_closed_outward(surface, kWho);
  check_tetgen_switches(o.switches);
  const std::string binary = tetgen_program(o.binary);
  const std::string stdbuf = find_program("stdbuf");

  const TempDir dir;
  const fs::path input = dir.path() / "in.smesh", log = dir.path() / "log.txt";
  write_smesh(input, surface);

  std::vector<std::string> args;
  if (!stdbuf.empty()) args = {stdbuf, "-oL"};
  args.insert(args.end(), {binary, o.switches, input.string()});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) fail("cannot run " + args.front() + ": " + std::strerror(spawned));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) fail(std::string("waitpid: ") + std::strerror(errno));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string command = binary + " " + o.switches + " in.smesh";
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    fail(command + " was killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")" +
         (sig == SIGABRT ? ", TetGen's way of failing" : "") + tail_of(read_text(log)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    fail(command + " exited with status " + std::to_string(WEXITSTATUS(status)) +
         tail_of(read_text(log)));

  compare::ForeignMesh out;
  try {
    out = read_output(dir.path() / "in.1.node", dir.path() / "in.1.ele");
  } catch (const std::runtime_error& e) {
    fail(std::string(e.what()).substr(std::strlen(kWho) + 2) + " (after " + command + ")" +
         tail_of(read_text(log)));
  }
  VolumeResult r = compare::to_volume_result(surface, out, kWho);
  r.stats["tetgen_time_s"] = seconds;
  return r;
}

}  // namespace tetfront
