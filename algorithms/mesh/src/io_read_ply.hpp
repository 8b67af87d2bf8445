// Private to io_read.cpp: the PLY reader (ASCII, binary little and big endian). Written here
// rather than taken from CGAL so that errors carry the line (ASCII) or byte offset (binary), and
// so that a corrupt element count is refused before memory is reserved for it.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io_polygon.hpp"
#include "io_text.hpp"

namespace tetfront::io_detail {

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

inline std::optional<PlyType> ply_type(std::string_view t) {
  if (t == "char" || t == "int8") return PlyType::I8;
  if (t == "uchar" || t == "uint8") return PlyType::U8;
  if (t == "short" || t == "int16") return PlyType::I16;
  if (t == "ushort" || t == "uint16") return PlyType::U16;
  if (t == "int" || t == "int32") return PlyType::I32;
  if (t == "uint" || t == "uint32") return PlyType::U32;
  if (t == "float" || t == "float32") return PlyType::F32;
  if (t == "double" || t == "float64") return PlyType::F64;
  return std::nullopt;
}
inline std::size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::I8: case PlyType::U8: return 1;
    case PlyType::I16: case PlyType::U16: return 2;
    case PlyType::I32: case PlyType::U32: case PlyType::F32: return 4;
    case PlyType::F64: return 8;
  }
  return 8;
}
inline bool ply_integral(PlyType t) { return t != PlyType::F32 && t != PlyType::F64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::F64;  ///< of the value, or of the items of a list
  bool list = false;
  PlyType count_type = PlyType::U8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
  long line = 0;
};

/// Values of an ASCII body: one token each, in a stream that may cross lines.
class PlyAscii {
 public:
  explicit PlyAscii(Cursor& c) : c_(c) {}
  const std::filesystem::path& file() const { return c_.file(); }
  std::size_t remaining() const { return c_.remaining(); }
  static std::size_t min_bytes(PlyType) { return 2; }  // a digit and a separator
  static bool binary() { return false; }
  [[noreturn]] void fail(const std::string& msg) const { c_.fail(msg); }
  long line() const { return c_.line(); }
  void set_context(const PlyElement& e, std::uint64_t i) {
    e_ = &e;
    i_ = i;
  }
  // The messages are built only on failure: these run once per value.
  double real(PlyType t) {
    const auto tok = next();
    if (ply_integral(t)) return static_cast<double>(integer_token(tok));
    double d = 0;
    if (parse_double(tok, d) == Parsed::Ok) return d;
    return c_.real(tok, "a property of element '" + e_->name + "'");
  }
  std::int64_t integer(PlyType) { return integer_token(next()); }
  void skip(PlyType t, std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) real(t);
  }

 private:
  std::int64_t integer_token(std::string_view tok) const {
    std::int64_t v = 0;
    if (parse_int(tok, v) == Parsed::Ok) return v;
    return c_.integer(tok, "an integer property of element '" + e_->name + "'", INT64_MIN, INT64_MAX);
  }
  std::string_view next() {
    const auto t = c_.next();
    if (!t)
      c_.fail("file ends in element '" + e_->name + "' after " + std::to_string(i_) + " of " +
              std::to_string(e_->count) + " (truncated file?)");
    return *t;
  }
  Cursor& c_;
  const PlyElement* e_ = nullptr;
  std::uint64_t i_ = 0;
};

/// Values of a binary body, in the byte order the header names.
class PlyBinary {
 public:
  PlyBinary(const std::filesystem::path& file, std::string_view data, std::size_t pos, bool big)
      : file_(file), data_(data), pos_(pos), big_(big) {}
  const std::filesystem::path& file() const { return file_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  static std::size_t min_bytes(PlyType t) { return ply_size(t); }
  static bool binary() { return true; }
  static long line() { return 0; }
  [[noreturn]] void fail(const std::string& msg) const {
    throw IoError(file_, 0, msg + " (at byte " + std::to_string(pos_) + ")");
  }
  void set_context(const PlyElement& e, std::uint64_t i) {
    e_ = &e;
    i_ = i;
  }
  double real(PlyType t) {
    need(ply_size(t));
    const char* p = data_.data() + pos_;
    pos_ += ply_size(t);
    switch (t) {
      case PlyType::I8: return static_cast<std::int8_t>(p[0]);
      case PlyType::U8: return static_cast<unsigned char>(p[0]);
      case PlyType::I16: return static_cast<std::int16_t>(load_uint<std::uint16_t>(p, big_));
      case PlyType::U16: return load_uint<std::uint16_t>(p, big_);
      case PlyType::I32: return static_cast<std::int32_t>(load_uint<std::uint32_t>(p, big_));
      case PlyType::U32: return load_uint<std::uint32_t>(p, big_);
      case PlyType::F32: return std::bit_cast<float>(load_uint<std::uint32_t>(p, big_));
      case PlyType::F64: return std::bit_cast<double>(load_uint<std::uint64_t>(p, big_));
    }
    return 0;
  }
  std::int64_t integer(PlyType t) { return static_cast<std::int64_t>(real(t)); }  // exact: <= 32 bits
  void skip(PlyType t, std::uint64_t n) {
    if (n > remaining() / ply_size(t)) need(remaining() + 1);
    pos_ += static_cast<std::size_t>(n) * ply_size(t);
  }

 private:
  void need(std::size_t n) const {
    if (remaining() < n)
      fail("file ends in element '" + e_->name + "' after " + std::to_string(i_) + " of " +
           std::to_string(e_->count) + " (truncated file?)");
  }
  const std::filesystem::path& file_;
  std::string_view data_;
  std::size_t pos_;
  bool big_;
  const PlyElement* e_ = nullptr;
  std::uint64_t i_ = 0;
};

/// Reads the body element by element: x, y, z of "vertex", the index list of "face"; every
/// other element and property is read past.
template <class Source>
TriangleSoup read_ply_body(Source& src, const std::vector<PlyElement>& elements,
                           std::uint64_t n_vertices) {
  TriangleSoup s;
  Polygons polygons;  // triangulated at the end, when every vertex is known
  std::vector<std::uint32_t> poly;
  for (const PlyElement& e : elements) {
    if (e.props.empty()) continue;  // instances of nothing take no bytes
    std::size_t min_bytes = 0;
    for (const auto& p : e.props) min_bytes += src.min_bytes(p.list ? p.count_type : p.type);
    // Binary instances have an exact least size; ASCII ones are refused here only if they could
    // not fit at a byte each, so that a cut-off file says where it ends.
    const std::size_t hard_min = src.binary() ? min_bytes : 1;
    if (e.count > Cursor::kMaxItems || e.count > (src.remaining() + 1) / hard_min)
      throw IoError(src.file(), e.line,
                    "element '" + e.name + "' count " + std::to_string(e.count) +
                        " cannot fit in the remaining " + std::to_string(src.remaining()) +
                        " bytes of the file (corrupt count or truncated file)");
    const bool vertex = e.name == "vertex", face = e.name == "face";
    const std::size_t room = std::min<std::size_t>(e.count, src.remaining() / min_bytes + 1);
    if (vertex) s.points.reserve(room);
    if (face) s.triangles.reserve(room);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      src.set_context(e, i);
      double xyz[3] = {0, 0, 0};
      Triangle t;
      bool is_polygon = false;
      for (const auto& p : e.props) {
        if (!p.list) {
          const double v = src.real(p.type);
          if (vertex && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z')
            xyz[p.name[0] - 'x'] = v;
          continue;
        }
        const std::int64_t n = src.integer(p.count_type);
        if (n < 0) src.fail("negative list length " + std::to_string(n) + " in element '" + e.name + "'");
        if (!(face && (p.name == "vertex_indices" || p.name == "vertex_index"))) {
          src.skip(p.type, static_cast<std::uint64_t>(n));
          continue;
        }
        if (n < 3)
          src.fail("face " + std::to_string(i) + " has " + std::to_string(n) + " vertices; a face needs 3 or more");
        poly.clear();
        for (std::int64_t j = 0; j < n; ++j) {
          const std::int64_t v = src.integer(p.type);
          if (v < 0 || static_cast<std::uint64_t>(v) >= n_vertices)
            src.fail("vertex index " + std::to_string(v) + " of face " + std::to_string(i) +
                     " is out of range: the file has " + std::to_string(n_vertices) +
                     " vertices (valid 0.." + std::to_string(static_cast<std::int64_t>(n_vertices) - 1) + ")");
          poly.push_back(static_cast<std::uint32_t>(v));
        }
        if (n == 3) {
          for (int j = 0; j < 3; ++j) t.v[j] = VertexId(poly[j]);
        } else {
          polygons.add(poly, src.line(), static_cast<std::size_t>(i));
          is_polygon = true;
        }
      }
      if (vertex) {
        const Point3 q{xyz[0], xyz[1], xyz[2]};
        if (!finite(q))
          src.fail("vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or infinity)");
        s.points.push_back(q);
      }
      if (face && !is_polygon) s.triangles.push_back(t);
    }
  }
  triangulate_polygons(src.file(), polygons, s);
  return s;
}

inline TriangleSoup read_ply(const std::filesystem::path& file, std::string_view data) {
  Cursor c(file, data);
  std::vector<std::string_view> tk;
  if (!c.line_tokens(tk) || tk.size() != 1 || tk[0] != "ply")
    c.fail("not a PLY file: the first line must be 'ply'");
  enum class Encoding { None, Ascii, Little, Big } enc = Encoding::None;
  std::vector<PlyElement> elements;
  while (true) {
    if (!c.line_tokens(tk)) c.fail("file ends in the PLY header (no 'end_header')");
    const std::string_view k = tk[0];
    if (k == "end_header") break;
    if (k == "comment" || k == "obj_info") continue;
    if (k == "format") {
      if (tk.size() != 3) c.fail("expected 'format <encoding> 1.0'");
      if (tk[1] == "ascii") enc = Encoding::Ascii;
      else if (tk[1] == "binary_little_endian") enc = Encoding::Little;
      else if (tk[1] == "binary_big_endian") enc = Encoding::Big;
      else c.fail("unknown PLY encoding " + shown(tk[1]));
      if (tk[2] != "1.0") c.fail("unsupported PLY version " + shown(tk[2]) + " (expected 1.0)");
    } else if (k == "element") {
      if (tk.size() != 3) c.fail("expected 'element <name> <count>'");
      PlyElement e;
      e.name = std::string(tk[1]);
      e.count = static_cast<std::uint64_t>(c.integer(tk[2], "element count", 0, INT64_MAX));
      e.line = c.line();
      elements.push_back(std::move(e));
    } else if (k == "property") {
      if (elements.empty()) c.fail("'property' before any 'element'");
      PlyProperty p;
      if (tk.size() == 5 && tk[1] == "list") {
        const auto ct = ply_type(tk[2]), it = ply_type(tk[3]);
        if (!ct || !it) c.fail("unknown PLY type " + shown(!ct ? tk[2] : tk[3]));
        if (!ply_integral(*ct)) c.fail("a list length must have an integer type, not " + shown(tk[2]));
        p.list = true;
        p.count_type = *ct;
        p.type = *it;
        p.name = std::string(tk[4]);
        if ((p.name == "vertex_indices" || p.name == "vertex_index") && !ply_integral(*it))
          c.fail("vertex indices must have an integer type, not " + shown(tk[3]));
      } else if (tk.size() == 3 && tk[1] != "list") {
        const auto t = ply_type(tk[1]);
        if (!t) c.fail("unknown PLY type " + shown(tk[1]));
        p.type = *t;
        p.name = std::string(tk[2]);
      } else {
        c.fail("expected 'property <type> <name>' or 'property list <type> <type> <name>'");
      }
      elements.back().props.push_back(std::move(p));
    } else {
      c.fail("unknown PLY header line starting with " + shown(k));
    }
  }
  if (enc == Encoding::None) c.fail("the PLY header has no 'format' line");
  const long header_end = c.line();
  std::uint64_t n_vertices = 0;
  bool has_vertex = false, has_face = false;
  for (const auto& e : elements) {
    if (e.name == "vertex") {
      has_vertex = true;
      n_vertices = e.count;
      for (const char* axis : {"x", "y", "z"}) {
        const auto it = std::find_if(e.props.begin(), e.props.end(),
                                     [&](const PlyProperty& p) { return p.name == axis; });
        if (it == e.props.end() || it->list)
          throw IoError(file, e.line, std::string("the vertex element has no scalar property '") + axis + "'");
      }
    }
    if (e.name == "face") {
      has_face = true;
      const auto it = std::find_if(e.props.begin(), e.props.end(), [](const PlyProperty& p) {
        return p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
      });
      if (it == e.props.end())
        throw IoError(file, e.line, "the face element has no list property 'vertex_indices'");
    }
  }
  if (!has_vertex) throw IoError(file, header_end, "the PLY file has no vertex element");
  if (!has_face)
    throw IoError(file, header_end, "the PLY file has no face element (a point cloud, not a surface)");
  if (enc == Encoding::Ascii) {
    PlyAscii src(c);
    return read_ply_body(src, elements, n_vertices);
  }
  PlyBinary src(file, data, c.offset(), enc == Encoding::Big);
  return read_ply_body(src, elements, n_vertices);
}

}  // namespace tetfront::io_detail
