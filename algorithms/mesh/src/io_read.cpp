// Readers. Parsing is written by hand (not CGAL's read_polygon_soup) because every error has to
// name the file and the line; numbers go through std::from_chars, so coordinates are the exact
// doubles the file spells. The formats in their own headers: PLY (io_read_ply.hpp), Medit and
// Gmsh (io_read_volume.hpp).
#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>
#include <string>

#include "io_polygon.hpp"
#include "io_read_ply.hpp"
#include "io_read_volume.hpp"
#include <zlib.h>

#include "io_text.hpp"
#include "tetfront/mesh/io.hpp"

namespace tetfront {
namespace {

using io_detail::Cursor;
using io_detail::shown;

std::string describe(const std::filesystem::path& file, long line, const std::string& what) {
  std::string s = file.string();
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + what;
}

// ---------------------------------------------------------------------------------------------
// OFF: [ST][C][N][4][n]OFF header (optional), "nV nF [nE]", nV vertex lines, nF face lines.
// Line based: a vertex or face is one line, and values after the ones we use (normals, colours,
// texture coordinates) are ignored.

// Leaves in `tk` the tokens of the counts "nV nF [nE]", which may follow the keyword on its line.
void read_off_header(Cursor& c, std::vector<std::string_view>& tk) {
  if (!c.line_tokens(tk)) c.fail("no OFF header and no counts: the file holds only comments");
  const std::string_view h = tk[0];
  if (h.size() < 3 || h.substr(h.size() - 3) != "OFF") {
    if (std::isdigit(static_cast<unsigned char>(h[0])) != 0) return;  // the keyword is optional
    c.fail("expected the OFF header keyword, got " + shown(h));
  }
  std::string_view prefix = h.substr(0, h.size() - 3);
  if (prefix.starts_with("ST")) prefix.remove_prefix(2);
  if (prefix.starts_with("C")) prefix.remove_prefix(1);
  if (prefix.starts_with("N")) prefix.remove_prefix(1);
  if (prefix.starts_with("4")) c.fail("4D OFF files (" + shown(h) + ") are not supported");
  const bool has_dimension = prefix == "n";
  if (!has_dimension && !prefix.empty()) c.fail("unknown OFF header keyword " + shown(h));
  tk.erase(tk.begin());
  if (!tk.empty() && io_detail::iequals(tk[0], "BINARY"))
    c.fail("binary OFF is not supported; convert the file to ASCII OFF");
  if (tk.empty() && !c.line_tokens(tk)) c.fail("file ends after the OFF header");
  if (has_dimension) {
    if (c.integer(tk[0], "the nOFF dimension", 0, 1000000) != 3)
      c.fail("only 3D OFF files are supported (dimension " + std::string(tk[0]) + ")");
    tk.erase(tk.begin());
    if (tk.empty() && !c.line_tokens(tk)) c.fail("file ends after the OFF header");
  }
}

TriangleSoup read_off(const std::filesystem::path& file, std::string_view data) {
  Cursor c(file, data, '#');
  std::vector<std::string_view> tk;
  read_off_header(c, tk);
  if (tk.size() < 2)
    c.fail("expected the vertex and face counts 'nV nF [nE]', got " + std::to_string(tk.size()) +
           " value(s)");
  const std::size_t nv = c.count(tk[0], "vertex count nV");
  const std::size_t nf = c.count(tk[1], "face count nF");
  c.check_fits(nv + nf, "nV + nF");
  TriangleSoup s;
  c.reserve(s.points, nv, 6);     // "0 0 0\n"
  c.reserve(s.triangles, nf, 8);  // "3 0 1 2\n"
  io_detail::Polygons polygons;
  std::vector<std::uint32_t> poly;
  for (std::size_t i = 0; i < nv; ++i) {
    if (!c.line_tokens(tk))
      c.fail("file ends in the vertex list after " + std::to_string(i) + " of " +
             std::to_string(nv) + " vertices");
    if (tk.size() < 3) c.fail("expected 3 coordinates, got " + std::to_string(tk.size()));
    const Point3 p{c.real(tk[0], "x"), c.real(tk[1], "y"), c.real(tk[2], "z")};
    io_detail::check_finite(c, p, "vertex", static_cast<std::int64_t>(i));
    s.points.push_back(p);
  }
  for (std::size_t i = 0; i < nf; ++i) {
    if (!c.line_tokens(tk))
      c.fail("file ends in the face list after " + std::to_string(i) + " of " +
             std::to_string(nf) + " faces");
    const auto k = c.integer(tk[0], "the face's vertex count", 0, std::numeric_limits<int>::max());
    if (k < 3) c.fail("face " + std::to_string(i) + " has " + std::to_string(k) + " vertices; a face needs 3 or more");
    if (tk.size() < static_cast<std::size_t>(k) + 1)
      c.fail("expected " + std::to_string(k) + " vertex indices, got " + std::to_string(tk.size() - 1));
    if (k == 3) {
      Triangle t;
      for (int j = 0; j < 3; ++j) t.v[j] = io_detail::vertex_index(c, tk[1 + j], 0, nv);
      s.triangles.push_back(t);
    } else {
      poly.clear();
      for (std::int64_t j = 0; j < k; ++j)
        poly.push_back(io_detail::vertex_index(c, tk[1 + j], 0, nv).value);
      polygons.add(poly, c.line(), i);
    }
  }
  io_detail::triangulate_polygons(file, polygons, s);
  return s;
}

// ---------------------------------------------------------------------------------------------
// STL. Binary when the size is exactly 84 + 50 n for the n in the header (many binary files
// begin with "solid" too); ASCII otherwise. STL repeats the corners of every facet: corners with
// bit-identical coordinates become one vertex.

std::uint32_t le32(const char* p) { return io_detail::load_uint<std::uint32_t>(p, false); }

TriangleSoup read_stl_binary(const std::filesystem::path& file, std::string_view data,
                             std::size_t n) {
  TriangleSoup s;
  s.triangles.reserve(n);
  io_detail::VertexMerger merge(s.points, n / 2 + 3);
  for (std::size_t i = 0; i < n; ++i) {
    const char* rec = data.data() + 84 + 50 * i;
    Triangle t;
    for (int j = 0; j < 3; ++j) {
      float xyz[3];
      for (int k = 0; k < 3; ++k)
        xyz[k] = std::bit_cast<float>(le32(rec + 12 + 12 * j + 4 * k));
      const Point3 p{xyz[0], xyz[1], xyz[2]};  // float to double: exact
      if (!io_detail::finite(p))
        throw IoError(file, 0,
                      "triangle " + std::to_string(i) + " (byte " + std::to_string(84 + 50 * i) +
                          "): corner " + std::to_string(j) +
                          " has a non-finite coordinate (NaN or infinity)");
      t.v[j] = merge.add(p);
    }
    s.triangles.push_back(t);
  }
  return s;
}

TriangleSoup read_stl_ascii(const std::filesystem::path& file, std::string_view data) {
  Cursor c(file, data);
  TriangleSoup s;
  io_detail::VertexMerger merge(s.points, std::min<std::size_t>(data.size() / 100, 1 << 20));
  const auto tok = [&] {
    const auto t = c.next();
    if (!t)
      c.fail("file ends inside facet " + std::to_string(s.triangles.size()) + " (truncated file?)");
    return *t;
  };
  const auto keyword = [&](std::string_view want) {
    const auto t = tok();
    if (!io_detail::iequals(t, want))
      c.fail("expected '" + std::string(want) + "' in facet " + std::to_string(s.triangles.size()) +
             ", got " + shown(t));
  };
  const auto first = c.next();  // read_stl saw "solid" at the start
  if (!first || !io_detail::iequals(*first, "solid")) c.fail("expected 'solid' at the start");
  c.skip_line();  // the solid's name, which may hold blanks
  while (true) {
    const auto t = c.next();
    if (!t) c.fail("file ends without 'endsolid' (truncated file?)");
    if (io_detail::iequals(*t, "endsolid")) {
      c.skip_line();
      const auto u = c.next();
      if (!u) break;
      if (!io_detail::iequals(*u, "solid"))
        c.fail("expected 'solid' or the end of the file after 'endsolid', got " + shown(*u));
      c.skip_line();
      continue;
    }
    if (!io_detail::iequals(*t, "facet")) c.fail("expected 'facet' or 'endsolid', got " + shown(*t));
    keyword("normal");
    for (int k = 0; k < 3; ++k) c.real(tok(), "the facet normal");  // values unused: recomputed
    keyword("outer");
    keyword("loop");
    Triangle tri;
    for (int j = 0; j < 3; ++j) {
      keyword("vertex");
      Point3 p{};
      p.x = c.real(tok(), "x");
      p.y = c.real(tok(), "y");
      p.z = c.real(tok(), "z");
      if (!io_detail::finite(p))
        c.fail("corner " + std::to_string(j) + " of facet " + std::to_string(s.triangles.size()) +
               " has a non-finite coordinate (NaN or infinity)");
      tri.v[j] = merge.add(p);
    }
    const auto e = tok();
    if (io_detail::iequals(e, "vertex"))
      c.fail("facet " + std::to_string(s.triangles.size()) +
             " has more than 3 vertices; only triangles are supported");
    if (!io_detail::iequals(e, "endloop"))
      c.fail("expected 'endloop' in facet " + std::to_string(s.triangles.size()) + ", got " + shown(e));
    keyword("endfacet");
    if (s.triangles.size() >= Cursor::kMaxItems) c.fail("too many facets");
    s.triangles.push_back(tri);
  }
  return s;
}

TriangleSoup read_stl(const std::filesystem::path& file, std::string_view data) {
  if (data.size() >= 84) {
    const std::uint64_t n = le32(data.data() + 80);
    if (84 + 50 * n == data.size()) return read_stl_binary(file, data, n);
  }
  const auto start = data.find_first_not_of(" \t\r\n");
  const bool solid = start != std::string_view::npos && data.size() - start >= 5 &&
                     io_detail::iequals(data.substr(start, 5), "solid");
  // A NUL byte never occurs in ASCII STL: a binary file that starts with "solid" but has the
  // wrong size is a damaged binary file, and saying so helps more than an ASCII parse error.
  const bool binary_bytes = data.size() >= 84 && data.find('\0') != std::string_view::npos;
  if (solid && !binary_bytes) return read_stl_ascii(file, data);
  if (data.size() < 84)
    throw IoError(file, 0, "not an STL file: it does not start with 'solid' (ASCII) and is too "
                           "short for a binary STL (84 bytes at least)");
  const std::uint64_t n = le32(data.data() + 80);
  throw IoError(file, 0,
                std::string(solid ? "a binary STL file (it holds NUL bytes, so it is not ASCII "
                                    "STL despite starting with 'solid') whose"
                                  : "not an STL file: it does not start with 'solid' (ASCII), "
                                    "and as binary STL its") +
                    " header announces " + std::to_string(n) + " triangles = " +
                    std::to_string(84 + 50 * n) + " bytes, but the file has " +
                    std::to_string(data.size()) + " (truncated file?)");
}

// ---------------------------------------------------------------------------------------------
// OBJ: "v x y z", "f a b c" with a, b, c of the forms v, v/vt, v/vt/vn, v//vn; 1-based, negative
// indices count back from the last vertex read. Only geometry is read.

bool obj_ignored(std::string_view k) {
  static constexpr std::string_view kIgnored[] = {
      "vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "l", "p", "lod", "maplib",
      "usemap", "bevel", "c_interp", "d_interp", "shadow_obj", "trace_obj"};
  return std::find(std::begin(kIgnored), std::end(kIgnored), k) != std::end(kIgnored);
}

TriangleSoup read_obj(const std::filesystem::path& file, std::string_view data) {
  Cursor c(file, data, '#');
  std::vector<std::string_view> tk;
  TriangleSoup s;
  s.points.reserve(data.size() / 64);  // a guess: an OBJ vertex line is some 30 bytes
  std::int64_t max_index = 0;  // positive indices may point forward: checked at the end
  long max_index_line = 0;
  io_detail::Polygons polygons;  // triangulated at the end, when every vertex is known
  std::vector<std::uint32_t> poly;
  std::size_t faces = 0;
  while (c.line_tokens(tk)) {
    const std::string_view k = tk[0];
    if (k == "v") {
      if (tk.size() < 4) c.fail("expected 3 coordinates after 'v', got " + std::to_string(tk.size() - 1));
      if (s.points.size() >= Cursor::kMaxItems) c.fail("too many vertices");
      const Point3 p{c.real(tk[1], "x"), c.real(tk[2], "y"), c.real(tk[3], "z")};
      io_detail::check_finite(c, p, "vertex", static_cast<std::int64_t>(s.points.size() + 1));
      s.points.push_back(p);
    } else if (k == "f") {
      if (tk.size() < 4)
        c.fail("face has " + std::to_string(tk.size() - 1) + " vertices; a face needs 3 or more");
      poly.clear();
      for (std::size_t j = 0; j + 1 < tk.size(); ++j) {
        const std::string_view ref = tk[1 + j];
        // v, v/vt, v/vt/vn or v//vn: only v is used, but the form is checked.
        const auto slash = ref.find('/');
        const std::string_view v = ref.substr(0, slash);
        if (slash != std::string_view::npos) {
          const std::string_view rest = ref.substr(slash + 1);
          const auto slash2 = rest.find('/');
          const std::string_view vt = rest.substr(0, slash2);
          const std::string_view vn = slash2 == std::string_view::npos ? std::string_view{}
                                                                       : rest.substr(slash2 + 1);
          std::int64_t dummy = 0;
          const bool ok = (vt.empty() || io_detail::parse_int(vt, dummy) == io_detail::Parsed::Ok) &&
                          (vn.empty() || io_detail::parse_int(vn, dummy) == io_detail::Parsed::Ok) &&
                          !(vt.empty() && slash2 == std::string_view::npos) &&
                          !(slash2 != std::string_view::npos && vn.empty());
          if (!ok) c.fail("expected a face vertex of the form v, v/vt, v/vt/vn or v//vn, got " + shown(ref));
        }
        std::int64_t i = c.integer(v, "a face's vertex index", -std::int64_t(Cursor::kMaxItems),
                                   std::int64_t(Cursor::kMaxItems));
        const auto n = static_cast<std::int64_t>(s.points.size());
        if (i == 0) c.fail("vertex index 0 is invalid: OBJ indices start at 1 (or -1 for the last vertex)");
        if (i < 0) {
          if (-i > n)
            c.fail("relative vertex index " + std::to_string(i) + " is out of range: only " +
                   std::to_string(n) + " vertices are defined before this line");
          i = n + i + 1;
        }
        if (i > max_index) {
          max_index = i;
          max_index_line = c.line();
        }
        poly.push_back(static_cast<std::uint32_t>(i - 1));
      }
      if (poly.size() == 3) {
        s.triangles.push_back({{VertexId(poly[0]), VertexId(poly[1]), VertexId(poly[2])}, 0});
      } else {
        polygons.add(poly, c.line(), faces);
      }
      ++faces;
    } else if (!obj_ignored(k)) {
      c.fail("unsupported OBJ statement " + shown(k) +
             " (only v and f are read; free-form geometry is not supported)");
    }
  }
  if (max_index > static_cast<std::int64_t>(s.points.size()))
    throw IoError(file, max_index_line,
                  "vertex index " + std::to_string(max_index) + " is out of range: the file has " +
                      std::to_string(s.points.size()) + " vertices (valid 1.." +
                      std::to_string(s.points.size()) + ")");
  io_detail::triangulate_polygons(file, polygons, s);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Ani3D front: "nV nF", nV lines "x y z", nF lines "v1 v2 v3 [label]", 1-based.

TriangleSoup read_ani3d(const std::filesystem::path& file, std::string_view data) {
  Cursor c(file, data);
  std::vector<std::string_view> tk;
  if (!c.line_tokens(tk)) c.fail("the file holds only blanks; expected 'nV nF'");
  if (tk.size() != 2) c.fail("expected 'nV nF' on the first line, got " + std::to_string(tk.size()) + " value(s)");
  const std::size_t nv = c.count(tk[0], "vertex count nV");
  const std::size_t nf = c.count(tk[1], "face count nF");
  c.check_fits(nv + nf, "nV + nF");
  TriangleSoup s;
  c.reserve(s.points, nv, 6);     // "0 0 0\n"
  c.reserve(s.triangles, nf, 6);  // "1 2 3\n"
  for (std::size_t i = 0; i < nv; ++i) {
    if (!c.line_tokens(tk))
      c.fail("file ends in the vertex list after " + std::to_string(i) + " of " +
             std::to_string(nv) + " vertices");
    if (tk.size() != 3) c.fail("expected 3 coordinates, got " + std::to_string(tk.size()));
    const Point3 p{c.real(tk[0], "x"), c.real(tk[1], "y"), c.real(tk[2], "z")};
    io_detail::check_finite(c, p, "vertex", static_cast<std::int64_t>(i + 1));
    s.points.push_back(p);
  }
  for (std::size_t i = 0; i < nf; ++i) {
    if (!c.line_tokens(tk))
      c.fail("file ends in the face list after " + std::to_string(i) + " of " +
             std::to_string(nf) + " faces");
    if (tk.size() != 3 && tk.size() != 4)
      c.fail("expected 3 vertex indices and an optional label, got " + std::to_string(tk.size()) +
             " values");
    Triangle t;
    for (int j = 0; j < 3; ++j) t.v[j] = io_detail::vertex_index(c, tk[j], 1, nv);
    if (tk.size() == 4) t.label = io_detail::label_from(c, tk[3], "face label");
    s.triangles.push_back(t);
  }
  return s;
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string e = file.extension().string();
  // A gzipped file is the format of the name without ".gz": cube.off.gz is OFF.
  if (io_detail::is_gzip_name(file)) e = file.stem().extension().string();
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e;
}

}  // namespace

std::string io_detail::load_gzip(const std::filesystem::path& file) {
  gzFile gz = gzopen(file.c_str(), "rb");
  if (!gz) throw IoError(file, 0, std::string("cannot open: ") + std::strerror(errno));
  std::string data;
  char buf[1 << 16];
  for (;;) {
    const int n = gzread(gz, buf, sizeof buf);
    if (n < 0) {
      int code = 0;
      const std::string what = gzerror(gz, &code);
      gzclose(gz);
      throw IoError(file, 0, "not a valid gzip file: " + what);
    }
    if (n == 0) break;
    data.append(buf, static_cast<std::size_t>(n));
  }
  // gzread ends quietly on a truncated stream: tell it from a complete one.
  int code = 0;
  gzerror(gz, &code);
  gzclose(gz);
  if (code != Z_OK && code != Z_STREAM_END) throw IoError(file, 0, "the gzip stream is damaged");
  return data;
}

IoError::IoError(const std::filesystem::path& f, long l, const std::string& what)
    : std::runtime_error(describe(f, l, what)), file(f), line(l) {}

Format format_of(const std::filesystem::path& file) {
  const std::string e = lower_extension(file);
  if (e == ".off") return Format::Off;
  if (e == ".stl") return Format::Stl;
  if (e == ".obj") return Format::Obj;
  if (e == ".ply") return Format::Ply;
  if (e == ".mesh") return Format::Medit;
  if (e == ".msh") return Format::Msh;
  if (e == ".frt" || e == ".front") return Format::Ani3d;
  if (e == ".vtu") return Format::Vtu;
  throw IoError(file, 0,
                (e.empty() ? std::string("no file extension") : "unknown file extension " + shown(e)) +
                    ": expected .off, .stl, .obj, .ply, .mesh, .msh, .frt, .front or .vtu");
}

TriangleSoup read_surface(const std::filesystem::path& file) {
  const Format f = format_of(file);
  if (f == Format::Vtu)
    throw IoError(file, 0, "reading .vtu is not supported (tetfront writes VTU for viewing only)");
  const std::string data = io_detail::load(file);
  switch (f) {
    case Format::Off: return read_off(file, data);
    case Format::Stl: return read_stl(file, data);
    case Format::Obj: return read_obj(file, data);
    case Format::Ply: return io_detail::read_ply(file, data);
    case Format::Ani3d: return read_ani3d(file, data);
    case Format::Medit:
    case Format::Msh: {
      io_detail::MeshData m = f == Format::Medit ? io_detail::read_medit(file, data)
                                                 : io_detail::read_msh(file, data);
      return TriangleSoup{std::move(m.points), std::move(m.triangles)};
    }
    case Format::Vtu: break;
  }
  throw IoError(file, 0, "unsupported format");
}

TetMesh read_volume(const std::filesystem::path& file) {
  const Format f = format_of(file);
  if (f != Format::Medit && f != Format::Msh)
    throw IoError(file, 0,
                  "this format holds no tetrahedra: read_volume reads Medit .mesh or Gmsh .msh");
  const std::string data = io_detail::load(file);
  io_detail::MeshData m = f == Format::Medit ? io_detail::read_medit(file, data)
                                             : io_detail::read_msh(file, data);
  if (!m.has_tets)
    throw IoError(file, 0,
                  "the file has no tetrahedra (a surface mesh? read it with read_surface)");
  TetMesh t;
  t.points = std::move(m.points);
  t.tets = std::move(m.tets);
  t.region = std::move(m.regions);
  t.boundary = std::move(m.triangles);
  return t;
}

}  // namespace tetfront
