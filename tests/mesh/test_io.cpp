// File formats: exact round trips through every writer/reader pair, the good files of
// tests/data/io/good (hand-made, and written by gmsh and meshio), an IoError with file, line and
// a useful message for every broken file of tests/data/io/bad, and writes that fail cleanly.
// The data files are made by tests/mesh/make_io_test_data.py.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tetfront/kernel/measures.hpp"
#include "tetfront/mesh/io.hpp"
#include "tetfront/mesh/surface_check.hpp"

namespace tetfront {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(TETFRONT_TEST_DATA) / "io";

/// A fresh folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    std::string t = (fs::temp_directory_path() / "tetfront_io_XXXXXX").string();
    if (mkdtemp(t.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  std::vector<std::string> files() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(path_)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  fs::path path_;
};

bool same_bits(const Point3& a, const Point3& b) {
  return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

std::string show(const Point3& p) {
  char b[128];
  std::snprintf(b, sizeof b, "(%a, %a, %a)", p.x, p.y, p.z);
  return b;
}

// The box of make_io_test_data.py: CUBE_POINTS, CUBE_TRIANGLES, CUBE_LABELS, CUBE_TETS.
std::vector<Point3> cube_points() {
  const double xs[2] = {0.5, 1.0}, ys[2] = {-0.25, 3.0}, zs[2] = {0.0, 0.375};
  std::vector<Point3> p;
  for (int i = 0; i < 8; ++i) p.push_back({xs[i & 1], ys[(i >> 1) & 1], zs[i >> 2]});
  return p;
}
const std::vector<std::array<int, 3>> kCubeTriangles = {{0, 6, 2}, {0, 4, 6}, {1, 3, 7}, {1, 7, 5},
                                                        {0, 1, 5}, {0, 5, 4}, {2, 7, 3}, {2, 6, 7},
                                                        {0, 3, 1}, {0, 2, 3}, {4, 5, 7}, {4, 7, 6}};
const std::vector<int> kCubeLabels = {3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4};
const std::vector<std::array<int, 4>> kCubeTets = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                                                   {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
const std::vector<int> kCubeRegions = {1, 1, 1, 2, 2, 2};

/// Same triangles with the same corner coordinates, bit for bit; with `same_indices`, also the
/// same point array (formats with shared vertices keep it; STL rebuilds it).
void expect_same_soup(const TriangleSoup& got, const std::vector<Point3>& points,
                      const std::vector<Triangle>& tris, bool same_indices, bool labels) {
  ASSERT_EQ(got.triangles.size(), tris.size());
  if (same_indices) {
    ASSERT_EQ(got.points.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      EXPECT_TRUE(same_bits(got.points[i], points[i]))
          << "point " << i << ": " << show(got.points[i]) << " want " << show(points[i]);
  }
  for (std::size_t t = 0; t < tris.size(); ++t) {
    for (int j = 0; j < 3; ++j) {
      ASSERT_LT(got.triangles[t].v[j].index(), got.points.size());
      if (same_indices) {
        EXPECT_EQ(got.triangles[t].v[j], tris[t].v[j]) << "triangle " << t;
      }
      EXPECT_TRUE(same_bits(got.point(got.triangles[t].v[j]), points[tris[t].v[j].index()]))
          << "triangle " << t << " corner " << j;
    }
    EXPECT_EQ(got.triangles[t].label, labels ? tris[t].label : 0) << "triangle " << t;
  }
}

std::vector<Triangle> cube_triangles(bool labels) {
  std::vector<Triangle> v;
  for (std::size_t i = 0; i < kCubeTriangles.size(); ++i) {
    const auto& t = kCubeTriangles[i];
    v.push_back({{VertexId(t[0]), VertexId(t[1]), VertexId(t[2])}, labels ? kCubeLabels[i] : 0});
  }
  return v;
}

// ------------------------------------------------------------------------------- formats

TEST(IoFormat, ByExtensionIgnoringCase) {
  EXPECT_EQ(format_of("a.off"), Format::Off);
  EXPECT_EQ(format_of("dir.x/a.STL"), Format::Stl);
  EXPECT_EQ(format_of("a.Obj"), Format::Obj);
  EXPECT_EQ(format_of("a.ply"), Format::Ply);
  EXPECT_EQ(format_of("a.mesh"), Format::Medit);
  EXPECT_EQ(format_of("a.msh"), Format::Msh);
  EXPECT_EQ(format_of("a.frt"), Format::Ani3d);
  EXPECT_EQ(format_of("a.front"), Format::Ani3d);
  EXPECT_EQ(format_of("a.vtu"), Format::Vtu);
}

TEST(IoFormat, UnknownExtensionIsAnIoError) {
  try {
    format_of("model.xyz");
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.line, 0);
    EXPECT_NE(std::string(e.what()).find("model.xyz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown file extension '.xyz'"), std::string::npos);
  }
  EXPECT_THROW(format_of("no_extension"), IoError);
  EXPECT_THROW(read_surface("model.meshb"), IoError);
  EXPECT_THROW(write_surface(TempDir() / "model.xyz", TriangleSoup{}), IoError);
}

// ------------------------------------------------------------------------------- round trips

// Doubles that a careless writer or reader would change: no short decimal form, extremes,
// subnormals, neighbours of round numbers, a negative zero.
std::vector<Point3> awkward_points() {
  const double inf = std::numeric_limits<double>::infinity();
  return {{0.1, 1.0 / 3.0, 1e-300},
          {-2.5e+300, 4.9406564584124654e-324, 2.2250738585072009e-308},
          {std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0), -0.0},
          {DBL_MAX, -DBL_MAX, DBL_MIN},
          {std::nextafter(0.1, inf), std::nextafter(0.1, -inf), M_PI},
          {-1e-310, 123456789012345678.0, 2.0 / 3.0},
          {1e22, 9007199254740993.0, -7.0 / 9.0}};
}

TriangleSoup awkward_soup() {
  TriangleSoup s;
  s.points = awkward_points();
  const int labels[] = {0, -5, 7, std::numeric_limits<int>::max(), 1, 2, 0};
  for (int i = 0; i < 7; ++i)
    s.triangles.push_back(
        {{VertexId(i), VertexId((i + 1) % 7), VertexId((i + 3) % 7)}, labels[i]});
  return s;
}

TetMesh awkward_volume() {
  TetMesh m;
  m.points = awkward_points();
  for (int i = 0; i < 5; ++i) {
    m.tets.push_back({VertexId(i), VertexId(i + 1), VertexId(i + 2), VertexId((i + 4) % 7)});
    m.region.push_back(i % 3 == 0 ? 0 : i % 3 == 1 ? -5 : 7);
  }
  m.boundary = awkward_soup().triangles;
  return m;
}

struct SurfaceFormat {
  const char* ext;
  bool same_indices;
  bool labels;
};

class IoRoundTripSurface : public ::testing::TestWithParam<SurfaceFormat> {};

TEST_P(IoRoundTripSurface, CoordinatesBitForBitAndLabels) {
  const auto& f = GetParam();
  TempDir dir;
  const TriangleSoup s = awkward_soup();
  const fs::path file = dir / (std::string("s") + f.ext);
  write_surface(file, s);
  const TriangleSoup r = read_surface(file);
  expect_same_soup(r, s.points, s.triangles, f.same_indices, f.labels);
  EXPECT_EQ(dir.files(), std::vector<std::string>{file.filename().string()}) << "stray files";
}

TEST_P(IoRoundTripSurface, EmptySurface) {
  TempDir dir;
  const fs::path file = dir / (std::string("e") + GetParam().ext);
  write_surface(file, TriangleSoup{});
  const TriangleSoup r = read_surface(file);
  EXPECT_EQ(r.triangles.size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Formats, IoRoundTripSurface,
                         ::testing::Values(SurfaceFormat{".off", true, false},
                                           SurfaceFormat{".stl", false, false},
                                           SurfaceFormat{".obj", true, false},
                                           SurfaceFormat{".mesh", true, true},
                                           SurfaceFormat{".msh", true, true},
                                           SurfaceFormat{".frt", true, true},
                                           SurfaceFormat{".front", true, true}),
                         [](const auto& p) { return std::string(p.param.ext + 1); });

class IoRoundTripVolume : public ::testing::TestWithParam<const char*> {};

TEST_P(IoRoundTripVolume, CoordinatesRegionsAndBoundaryLabels) {
  TempDir dir;
  const TetMesh m = awkward_volume();
  const fs::path file = dir / (std::string("v") + GetParam());
  write_volume(file, m);
  const TetMesh r = read_volume(file);
  expect_same_soup(TriangleSoup{r.points, r.boundary}, m.points, m.boundary, true, true);
  EXPECT_EQ(r.tets, m.tets);
  EXPECT_EQ(r.region, m.region);
  // A volume file read as a surface gives its boundary.
  expect_same_soup(read_surface(file), m.points, m.boundary, true, true);
}

INSTANTIATE_TEST_SUITE_P(Formats, IoRoundTripVolume, ::testing::Values(".mesh", ".msh"),
                         [](const auto& p) { return std::string(p.param + 1); });

TEST(IoWrite, VtuHoldsTetsTrianglesAndCellData) {
  TempDir dir;
  TetMesh m;
  m.points = cube_points();
  for (const auto& t : kCubeTets) m.tets.push_back({VertexId(t[0]), VertexId(t[1]), VertexId(t[2]), VertexId(t[3])});
  m.region = kCubeRegions;
  m.boundary = cube_triangles(true);
  write_volume(dir / "c.vtu", m);
  std::ifstream in(dir / "c.vtu");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string x = ss.str();
  for (const char* want : {"NumberOfPoints=\"8\"", "NumberOfCells=\"18\"", "Name=\"region\"",
                           "Name=\"boundary_label\"", "Name=\"quality\"", "0.375"})
    EXPECT_NE(x.find(want), std::string::npos) << want;
  EXPECT_EQ(std::count(x.begin(), x.end(), '\n') > 60, true);
}

TEST(IoRead, DecimalsAreCorrectlyRounded) {
  TempDir dir;
  const char* tokens[] = {"0.1", "+1.5", "-0", "1e-400", "-1e-400", "4.9406564584124654e-324",
                          "2.4703282292062328e-324", "1.7976931348623157e308", "0.30000000000000004",
                          "123456789012345678901234567890", "1E+2", "2.2250738585072011e-308"};
  std::ofstream o(dir / "x.frt");
  o << "4 0\n";
  for (int i = 0; i < 12; ++i) o << tokens[i] << (i % 3 == 2 ? '\n' : ' ');
  o.close();
  const TriangleSoup s = read_surface(dir / "x.frt");
  ASSERT_EQ(s.points.size(), 4u);
  for (std::size_t i = 0; i < 12; ++i) {
    const double got = i % 3 == 0 ? s.points[i / 3].x : i % 3 == 1 ? s.points[i / 3].y : s.points[i / 3].z;
    const double want = std::strtod(tokens[i], nullptr);  // glibc: correctly rounded
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want)) << tokens[i];
  }
}

// ------------------------------------------------------------------------------- good files

struct GoodFile {
  const char* name;
  bool same_indices;  ///< the file's point array is CUBE_POINTS in order
  int labels;         ///< 1: CUBE_LABELS; 0: none (all 0); else: every label equals it
  bool volume;
};

class IoReadGood : public ::testing::TestWithParam<GoodFile> {};

TEST_P(IoReadGood, ReadsTheBox) {
  const auto& g = GetParam();
  const TriangleSoup s = read_surface(kData / "good" / g.name);
  std::vector<Triangle> want = cube_triangles(g.labels == 1);
  if (g.labels != 0 && g.labels != 1)
    for (auto& t : want) t.label = g.labels;
  expect_same_soup(s, cube_points(), want, g.same_indices, g.labels != 0);
  if (!g.volume) return;
  const TetMesh m = read_volume(kData / "good" / g.name);
  ASSERT_EQ(m.tets.size(), kCubeTets.size());
  for (std::size_t i = 0; i < kCubeTets.size(); ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(m.tets[i][j].index(), static_cast<std::size_t>(kCubeTets[i][j]));
  EXPECT_EQ(m.region, kCubeRegions);
  EXPECT_EQ(m.boundary.size(), kCubeTriangles.size());
}

INSTANTIATE_TEST_SUITE_P(
    Files, IoReadGood,
    ::testing::Values(GoodFile{"cube.off", true, 0, false}, GoodFile{"cube_colour.off", true, 0, false},
                      GoodFile{"cube_ascii.stl", false, 0, false}, GoodFile{"cube_binary.stl", false, 0, false},
                      GoodFile{"cube.obj", true, 0, false}, GoodFile{"cube_ascii.ply", true, 0, false},
                      GoodFile{"cube_le.ply", true, 0, false}, GoodFile{"cube_be.ply", true, 0, false},
                      GoodFile{"cube.mesh", true, 1, true}, GoodFile{"cube.msh", true, 1, true},
                      GoodFile{"cube.frt", true, 1, false}, GoodFile{"cube.front", true, 1, false},
                      GoodFile{"meshio_cube.off", true, 0, false}, GoodFile{"meshio_cube.obj", true, 0, false},
                      GoodFile{"meshio_cube_ascii.stl", false, 0, false},
                      GoodFile{"meshio_cube_binary.stl", false, 0, false},
                      GoodFile{"meshio_cube_ascii.ply", true, 0, false},
                      GoodFile{"meshio_cube_binary.ply", true, 0, false},
                      GoodFile{"meshio_cube.mesh", true, 1, false},
                      GoodFile{"meshio_cube.msh", true, 3, false}),  // no $Entities: entity tag
    [](const auto& p) {
      std::string n = p.param.name;
      std::replace(n.begin(), n.end(), '.', '_');
      return n;
    });

TEST(IoRead, BinaryAndAsciiStlGiveTheSameSoup) {
  for (const auto& [a, b] : {std::pair{"cube_ascii.stl", "cube_binary.stl"},
                             std::pair{"meshio_cube_ascii.stl", "meshio_cube_binary.stl"}}) {
    const TriangleSoup x = read_surface(kData / "good" / a), y = read_surface(kData / "good" / b);
    ASSERT_EQ(x.points.size(), y.points.size());
    ASSERT_EQ(x.points.size(), 8u);  // the corners of 12 facets merged into the box's 8
    for (std::size_t i = 0; i < x.points.size(); ++i) EXPECT_TRUE(same_bits(x.points[i], y.points[i]));
    ASSERT_EQ(x.triangles.size(), y.triangles.size());
    for (std::size_t i = 0; i < x.triangles.size(); ++i) EXPECT_EQ(x.triangles[i].v, y.triangles[i].v);
  }
}

// A box meshed by gmsh itself, saved as .msh 4.1 and as Medit: both must read as the same valid
// mesh of [0,1] x [0,2] x [0,3].
TEST(IoRead, GmshWrittenMeshes) {
  for (const char* name : {"gmsh_box.msh", "gmsh_box.mesh"}) {
    SCOPED_TRACE(name);
    const TetMesh m = read_volume(kData / "good" / name);
    EXPECT_GT(m.tets.size(), 5u);
    double volume = 0;
    for (const auto& t : m.tets) {
      const double v = signed_volume(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]));
      EXPECT_NE(v, 0.0);
      volume += std::abs(v);
    }
    EXPECT_NEAR(volume, 6.0, 1e-12);
    std::set<int> labels;
    for (const auto& t : m.boundary) labels.insert(t.label);
    if (std::string(name).ends_with(".msh")) {
      EXPECT_EQ(labels, (std::set<int>{5, 6}));  // the physical surfaces of the .geo
      EXPECT_EQ(std::set<int>(m.region.begin(), m.region.end()), std::set<int>{9});
    }
  }
  EXPECT_EQ(read_volume(kData / "good/gmsh_box.msh").points.size(),
            read_volume(kData / "good/gmsh_box.mesh").points.size());
}

// ------------------------------------------------------------------------------- bad files

// tests/data/io/bad_files.tsv: file, reader (surface or volume), expected line ("-": any), and
// a part of the message. Every file of bad/ must be listed, except fuzz-* (the fuzzer's finds,
// for which any IoError will do: see EveryBadFileIsAnIoError).
struct BadFile {
  std::string name, reader, line, message;
};

std::vector<BadFile> bad_files() {
  std::ifstream in(kData / "bad_files.tsv");
  std::vector<BadFile> v;
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(row);
    for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
    if (f.size() != 4) throw std::runtime_error("bad_files.tsv: bad row: " + row);
    v.push_back({f[0], f[1], f[2], f[3]});
  }
  return v;
}

void read_with(const std::string& reader, const fs::path& file) {
  if (reader == "volume") read_volume(file);
  else read_surface(file);
}

TEST(IoReadBad, EachFileGivesItsIoError) {
  const auto table = bad_files();
  ASSERT_GT(table.size(), 50u);
  for (const BadFile& b : table) {
    SCOPED_TRACE(b.name);
    const fs::path file = kData / "bad" / b.name;
    ASSERT_TRUE(fs::exists(file));
    try {
      read_with(b.reader, file);
      ADD_FAILURE() << b.name << ": no IoError";
    } catch (const IoError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file, file);
      EXPECT_NE(what.find(b.name), std::string::npos) << what;
      EXPECT_NE(what.find(b.message), std::string::npos) << what << "\n  want: " << b.message;
      if (b.line != "-") {
        EXPECT_EQ(e.line, std::stol(b.line)) << what;
        if (e.line > 0) {
          EXPECT_NE(what.find(b.name + ":" + b.line + ": "), std::string::npos) << what;
        }
      }
    }
  }
}

// Also catches a file added to bad/ without a row, and the fuzzer's finds: for those, every
// reader of the format must give an IoError (and nothing else: no crash, no other exception).
TEST(IoReadBad, EveryBadFileIsAnIoError) {
  std::map<std::string, std::string> listed;
  for (const auto& b : bad_files()) listed[b.name] = b.reader;
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(kData / "bad")) {
    const fs::path file = entry.path();
    const std::string name = file.filename().string();
    SCOPED_TRACE(name);
    ++n;
    std::vector<std::string> readers;
    if (listed.count(name) != 0) {
      readers = {listed[name]};
    } else {
      EXPECT_TRUE(name.starts_with("fuzz-")) << "not in bad_files.tsv";
      readers = {"surface"};
      if (format_of(file) == Format::Medit || format_of(file) == Format::Msh) readers.push_back("volume");
    }
    for (const std::string& reader : readers) {
      try {
        read_with(reader, file);
        ADD_FAILURE() << "no IoError from read_" << reader;
      } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_GE(n, listed.size());
}

void expect_io_error(const std::function<void()>& f, const fs::path& file, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no IoError for " << file;
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what() << "\n  want: " << part;
  }
}

TEST(IoReadBad, MissingUnreadableAndMisnamedFiles) {
  TempDir dir;
  expect_io_error([&] { read_surface(dir / "none.off"); }, dir / "none.off", "file not found");
  fs::create_directory(dir / "folder.stl");
  expect_io_error([&] { read_surface(dir / "folder.stl"); }, dir / "folder.stl", "is a directory");
  std::ofstream(dir / "box.off") << "OFF\n0 0 0\n";
  expect_io_error([&] { read_volume(dir / "box.off"); }, dir / "box.off", "holds no tetrahedra");
  std::ofstream(dir / "box.vtu") << "<VTKFile/>\n";
  expect_io_error([&] { read_surface(dir / "box.vtu"); }, dir / "box.vtu", "not supported");
  if (geteuid() != 0) {  // root reads anything
    std::ofstream(dir / "locked.off") << "OFF\n0 0 0\n";
    fs::permissions(dir / "locked.off", fs::perms::none);
    expect_io_error([&] { read_surface(dir / "locked.off"); }, dir / "locked.off", "cannot open");
  }
}

// ------------------------------------------------------------------------------- failed writes

TEST(IoWriteFails, NoFileWhenTheFolderDoesNotExist) {
  TempDir dir;
  const fs::path file = dir / "missing" / "box.off";
  expect_io_error([&] { write_surface(file, awkward_soup()); }, file, "cannot create a temporary file");
  EXPECT_FALSE(fs::exists(dir / "missing"));
  EXPECT_TRUE(dir.files().empty());
}

TEST(IoWriteFails, NoTemporaryLeftWhenTheTargetIsAFolder) {
  TempDir dir;
  fs::create_directory(dir / "box.msh");
  expect_io_error([&] { write_volume(dir / "box.msh", awkward_volume()); }, dir / "box.msh", "cannot replace");
  EXPECT_EQ(dir.files(), std::vector<std::string>{"box.msh"});
  EXPECT_TRUE(fs::is_directory(dir / "box.msh"));
}


// A write that fails half way (here: the file size limit, as on a full disk) leaves the old
// file as it was and no temporary.
TEST(IoWriteFails, AFailedWriteKeepsTheOldFile) {
  TempDir dir;
  const fs::path file = dir / "big.mesh";
  std::ofstream(file) << "old";
  TetMesh big;
  for (int i = 0; i < 200000; ++i) big.points.push_back({0.1 * i, 1.0 / 3, -2.0 / 7});
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // fail with EFBIG instead of dying
  rlimit small = old;
  small.rlim_cur = 1 << 20;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_volume(file, big);
  } catch (const IoError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("big.mesh"), std::string::npos) << e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(threw);
  EXPECT_EQ(dir.files(), std::vector<std::string>{"big.mesh"});
  std::ifstream in(file);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
}

TEST(IoWriteFails, RefusesWhatNoReaderWouldTake) {
  TempDir dir;
  TriangleSoup s = awkward_soup();
  s.triangles[2].v[1] = VertexId(99);
  expect_io_error([&] { write_surface(dir / "a.off", s); }, dir / "a.off", "triangle 2");
  s = awkward_soup();
  s.points[3].y = std::nan("");
  expect_io_error([&] { write_surface(dir / "a.obj", s); }, dir / "a.obj", "vertex 3 has a non-finite");
  TetMesh m = awkward_volume();
  m.region.pop_back();
  expect_io_error([&] { write_volume(dir / "a.mesh", m); }, dir / "a.mesh", "region labels");
  expect_io_error([&] { write_volume(dir / "a.off", awkward_volume()); }, dir / "a.off", "cannot hold tetrahedra");
  expect_io_error([&] { write_surface(dir / "a.ply", awkward_soup()); }, dir / "a.ply", "PLY is not supported");
  EXPECT_TRUE(dir.files().empty());
}

}  // namespace
}  // namespace tetfront

namespace tetfront {
namespace {

TEST(IoRead, GzippedFilesReadLikeTheirInnerFormat) {
  const fs::path src = fs::path(TETFRONT_TEST_DATA) / "io" / "good" / "cube.off";
  TempDir dir;
  const fs::path gz = dir / "cube.off.gz";
  ASSERT_EQ(std::system(("gzip -c '" + src.string() + "' > '" + gz.string() + "'").c_str()), 0);
  EXPECT_EQ(format_of(gz), Format::Off);
  const TriangleSoup a = read_surface(src), b = read_surface(gz);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  // A damaged stream is an error naming the file; writing .gz is refused.
  const fs::path bad = dir / "cut.off.gz";
  std::ifstream in(gz, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(bad, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_io_error([&] { read_surface(bad); }, bad, "gzip");
  expect_io_error([&] { write_surface(dir / "x.off.gz", a); }, dir / "x.off.gz", "compressed");
}


// Polygon faces are cut into triangles that keep their orientation: an L-shaped prism whose two
// caps are non-convex hexagons and whose sides are quads, in OFF, OBJ and PLY. The result is a
// valid closed surface (the surface checks) with the prism's volume.
TEST(IoRead, PolygonFacesAreTriangulated) {
  const char* pts[] = {"0 0 0", "2 0 0", "2 1 0", "1 1 0", "1 2 0", "0 2 0",
                       "0 0 1", "2 0 1", "2 1 1", "1 1 1", "1 2 1", "0 2 1"};
  // Bottom (outward -z, so clockwise seen from above), top, six sides; 0-based.
  const std::vector<std::vector<int>> faces{{0, 5, 4, 3, 2, 1}, {6, 7, 8, 9, 10, 11}};
  std::vector<std::vector<int>> all = faces;
  for (int i = 0; i < 6; ++i) all.push_back({i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i});
  TempDir dir;
  {
    std::ofstream off(dir / "l.off");
    off << "OFF\n12 8 0\n";
    for (const char* p : pts) off << p << "\n";
    for (const auto& f : all) {
      off << f.size();
      for (int v : f) off << " " << v;
      off << "\n";
    }
    std::ofstream obj(dir / "l.obj");
    for (const char* p : pts) obj << "v " << p << "\n";
    for (const auto& f : all) {
      obj << "f";
      for (int v : f) obj << " " << v + 1;
      obj << "\n";
    }
    std::ofstream ply(dir / "l.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex 12\nproperty double x\nproperty double y\n"
           "property double z\nelement face 8\nproperty list uchar int vertex_indices\nend_header\n";
    for (const char* p : pts) ply << p << "\n";
    for (const auto& f : all) {
      ply << f.size();
      for (int v : f) ply << " " << v;
      ply << "\n";
    }
  }
  for (const char* name : {"l.off", "l.obj", "l.ply"}) {
    const TriangleSoup s = read_surface(dir / name);
    EXPECT_EQ(s.triangles.size(), 2u * 4 + 6u * 2) << name;  // hexagons: 4 each, quads: 2
    const SurfaceReport r = check_surface(s);
    EXPECT_TRUE(r.valid()) << name << ": " << (r.problems.empty() ? "" : r.problems[0].message);
    double volume = 0;
    for (const Triangle& t : s.triangles) {
      const Point3 &a = s.point(t.v[0]), &b = s.point(t.v[1]), &c = s.point(t.v[2]);
      volume += (a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
                 a.z * (b.x * c.y - b.y * c.x)) / 6;
    }
    EXPECT_DOUBLE_EQ(volume, 3.0) << name;
  }
  // A polygon with a repeated vertex has no triangulation: an error naming the face's line.
  std::ofstream(dir / "bad.off") << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 1 2 0 3\n";
  expect_io_error([&] { read_surface(dir / "bad.off"); }, dir / "bad.off", "face 0 (a polygon of 5 vertices)");
}

}  // namespace
}  // namespace tetfront
