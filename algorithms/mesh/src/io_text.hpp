// Private to the readers: loading a file, parsing numbers exactly, and a cursor over text that
// knows its line number, so every parse error can say where it happened.
#pragma once

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include "tetfront/mesh/io.hpp"

namespace tetfront::io_detail {

/// A token as shown in an error message: at most 40 characters, bytes outside printable ASCII
/// as \xNN, so a binary file read as text still gives a readable one-line message.
inline std::string shown(std::string_view t) {
  constexpr std::size_t kMax = 40;
  std::string s = "'";
  for (std::size_t i = 0; i < t.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    }
  }
  if (t.size() > kMax) s += "...";
  return s + "'";
}

inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

/// The whole file. The readers want random access (binary STL and PLY) and the size up front,
/// to refuse a count the file cannot possibly hold before reserving memory for it.
/// The name ends in ".gz" (any case): the file is read through zlib.
inline bool is_gzip_name(const std::filesystem::path& file) {
  std::string e = file.extension().string();
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e == ".gz";
}

/// The decompressed content of a gzip file (io_read.cpp).
std::string load_gzip(const std::filesystem::path& file);

inline std::string load(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(file, ec);
  if (!fs::exists(st)) throw IoError(file, 0, "file not found");
  if (fs::is_directory(st)) throw IoError(file, 0, "is a directory, not a mesh file");
  if (!fs::is_regular_file(st)) throw IoError(file, 0, "not a regular file");
  if (is_gzip_name(file)) return load_gzip(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(file, 0, std::string("cannot open: ") + std::strerror(errno));
  const auto size = fs::file_size(file, ec);
  if (ec) throw IoError(file, 0, "cannot read the file size: " + ec.message());
  std::string data;
  data.resize(static_cast<std::size_t>(size));
  in.read(data.data(), static_cast<std::streamsize>(data.size()));
  if (in.gcount() != static_cast<std::streamsize>(data.size()))
    throw IoError(file, 0, "cannot read the file (it changed size while being read?)");
  if (data.empty()) throw IoError(file, 0, "file is empty");
  return data;
}

enum class Parsed { Ok, Invalid, OutOfRange };

/// A double from a whole token, correctly rounded (std::from_chars), accepting a leading '+'.
/// A magnitude below the smallest subnormal rounds to a signed zero, as strtod does;
/// one above the largest double is OutOfRange. "nan" and "inf" parse: callers check finiteness
/// where they know which vertex to name.
inline Parsed parse_double(std::string_view t, double& out) {
  const char* b = t.data();
  const char* e = b + t.size();
  if (b != e && *b == '+' && e - b > 1 && b[1] != '-' && b[1] != '+') ++b;
  const auto r = std::from_chars(b, e, out, std::chars_format::general);
  if (r.ptr != e) return Parsed::Invalid;  // also covers r.ec == invalid_argument
  if (r.ec == std::errc::result_out_of_range) {
    // The whole token matched the syntax, so it is [-]digits[.digits][e[+-]digits]. Out of
    // range means beyond DBL_MAX or below half the smallest subnormal: the decimal exponent of
    // the first significant digit tells which.
    const bool negative = *b == '-';
    const std::string_view s(b + negative, static_cast<std::size_t>(e - b - negative));
    const std::size_t e_at = std::min(s.find_first_of("eE"), s.size());
    const std::string_view mantissa = s.substr(0, e_at);
    const std::size_t point = std::min(mantissa.find('.'), mantissa.size());
    const std::size_t first = mantissa.find_first_of("123456789");
    long exp10 = 0;
    if (e_at < s.size()) {
      std::string_view ex = s.substr(e_at + 1);
      const bool ex_negative = !ex.empty() && ex[0] == '-';
      if (!ex.empty() && (ex[0] == '-' || ex[0] == '+')) ex.remove_prefix(1);
      if (std::from_chars(ex.data(), ex.data() + ex.size(), exp10).ec != std::errc())
        exp10 = 1000000;  // more digits than a long: absurdly far out either way
      if (ex_negative) exp10 = -exp10;
    }
    const long lead = first < point ? static_cast<long>(point - first) - 1
                                    : -static_cast<long>(first - point);
    if (exp10 + lead < 0) {
      out = negative ? -0.0 : 0.0;
      return Parsed::Ok;
    }
    return Parsed::OutOfRange;
  }
  return r.ec == std::errc() ? Parsed::Ok : Parsed::Invalid;
}

inline Parsed parse_int(std::string_view t, std::int64_t& out) {
  const char* b = t.data();
  const char* e = b + t.size();
  if (b != e && *b == '+' && e - b > 1 && b[1] != '-') ++b;
  const auto r = std::from_chars(b, e, out);
  if (r.ptr != e || r.ec == std::errc::invalid_argument) return Parsed::Invalid;
  if (r.ec == std::errc::result_out_of_range) return Parsed::OutOfRange;
  return Parsed::Ok;
}

/// Text with a position and a line number. Tokens are separated by blanks; `comment` (if not
/// '\0') starts a comment that runs to the end of the line. Two views of the same text: a token
/// stream that crosses lines (Medit, Gmsh, STL, PLY bodies), and whole lines as token lists
/// (OFF, OBJ, Ani3D, PLY headers), where the number of values on a line is itself checked.
class Cursor {
 public:
  Cursor(const std::filesystem::path& file, std::string_view text, char comment = '\0',
         long first_line = 1)
      : file_(file), text_(text), comment_(comment), line_(first_line), pos_line_(first_line) {}

  const std::filesystem::path& file() const { return file_; }
  /// The line of the last token read (for a parse error), or where the cursor is before any.
  long line() const { return line_; }
  std::size_t offset() const { return pos_; }
  /// Bytes left after the cursor: the budget a count read from the file must fit in.
  std::size_t remaining() const { return text_.size() - pos_; }
  bool at_end() {
    skip_blank(true);
    return pos_ == text_.size();
  }

  [[noreturn]] void fail(const std::string& msg) const { throw IoError(file_, line_, msg); }

  /// The next token, crossing line ends; nullopt at the end of the text.
  std::optional<std::string_view> next() {
    skip_blank(true);
    if (pos_ == text_.size()) return std::nullopt;
    line_ = pos_line_;
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !ends_token(text_[pos_])) ++pos_;
    return text_.substr(b, pos_ - b);
  }
  /// The next token; at the end of the text, an error saying what was being read.
  std::string_view token(std::string_view what) {
    auto t = next();
    if (!t) fail("file ends while reading " + std::string(what) + " (truncated file?)");
    return *t;
  }

  /// The tokens of the rest of the current line if it has any, else of the next line that has;
  /// consumes the line with its end. False at the end of the text.
  bool line_tokens(std::vector<std::string_view>& out) {
    out.clear();
    skip_blank(true);
    if (pos_ == text_.size()) return false;
    line_ = pos_line_;
    while (true) {
      skip_blank(false);
      if (pos_ == text_.size()) break;
      if (text_[pos_] == '\n') {
        ++pos_;
        ++pos_line_;
        break;
      }
      const std::size_t b = pos_;
      while (pos_ < text_.size() && !ends_token(text_[pos_])) ++pos_;
      out.push_back(text_.substr(b, pos_ - b));
    }
    return true;
  }

  /// The rest of the current line, without its end and surrounding blanks (a quoted name).
  std::string_view rest_of_line() {
    skip_blank(false);
    const std::size_t b = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::size_t e = pos_;
    while (e > b && is_blank(text_[e - 1])) --e;
    if (pos_ < text_.size()) {
      ++pos_;
      ++pos_line_;
    }
    return text_.substr(b, e - b);
  }

  /// Discards the rest of the current line, including its end.
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++pos_line_;
    }
  }

  double real(std::string_view t, std::string_view what) const {
    double d = 0;
    switch (parse_double(t, d)) {
      case Parsed::Ok: return d;
      case Parsed::OutOfRange:
        fail("number " + shown(t) + " for " + std::string(what) + " is beyond the range of double");
      case Parsed::Invalid: break;
    }
    fail("expected a number for " + std::string(what) + ", got " + shown(t));
  }
  double real(std::string_view what) { return real(token(what), what); }

  /// An integer token in [lo, hi].
  std::int64_t integer(std::string_view t, std::string_view what, std::int64_t lo,
                       std::int64_t hi) const {
    std::int64_t v = 0;
    const Parsed p = parse_int(t, v);
    if (p == Parsed::Invalid) fail("expected an integer for " + std::string(what) + ", got " + shown(t));
    if (p == Parsed::OutOfRange || v < lo || v > hi)
      fail(std::string(what) + " " + shown(t) + " is out of range [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    return v;
  }
  std::int64_t integer(std::string_view what, std::int64_t lo, std::int64_t hi) {
    const auto t = token(what);
    return integer(t, what, lo, hi);
  }

  /// A count of items read from the file. One the rest of the file could not hold even at one
  /// byte per item is refused here, at its line; a count that is merely too large for what
  /// follows is left to the parse, whose "file ends after k of n" names the section cut short.
  std::size_t count(std::string_view t, std::string_view what) const {
    std::int64_t n = 0;
    if (parse_int(t, n) == Parsed::Ok && n < 0)
      fail(std::string(what) + " is negative (" + std::to_string(n) + ")");
    n = integer(t, what, 0, std::numeric_limits<std::int64_t>::max());
    check_fits(static_cast<std::uint64_t>(n), what);
    return static_cast<std::size_t>(n);
  }
  std::size_t count(std::string_view what) {
    const auto t = token(what);
    return count(t, what);
  }
  void check_fits(std::uint64_t n, std::string_view what) const {
    // The last item of a file may lack its trailing separator: allow one byte more.
    if (n > kMaxItems || n > remaining() + 1)
      fail(std::string(what) + " = " + std::to_string(n) + " cannot fit in the remaining " +
           std::to_string(remaining()) + " bytes of the file (corrupt count or truncated file)");
  }
  /// Reserves room for n items of at least `min_bytes` each in the rest of the file: never more
  /// than the file could hold, whatever a count in it claims.
  /// Grows geometrically: sections or blocks may come in any number.
  template <class T>
  void reserve(std::vector<T>& v, std::size_t n, std::size_t min_bytes) const {
    const std::size_t want = v.size() + std::min(n, remaining() / min_bytes + 1);
    if (want > v.capacity()) v.reserve(std::max(want, 2 * v.capacity()));
  }

  /// Ids are 32-bit (ids.hpp), with the largest value reserved for "invalid".
  static constexpr std::uint64_t kMaxItems = std::numeric_limits<std::uint32_t>::max() - 1;

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  bool is_comment(char c) const { return comment_ != '\0' && c == comment_; }
  // Not "c == comment_" alone: with no comment character that stops at every NUL byte, and a
  // token that ends where it starts never advances (the fuzzer's first find: a hang).
  bool ends_token(char c) const { return is_blank(c) || c == '\n' || is_comment(c); }
  void skip_blank(bool newlines) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (is_blank(c)) {
        ++pos_;
      } else if (c == '\n' && newlines) {
        ++pos_;
        ++pos_line_;
      } else if (is_comment(c)) {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  const std::filesystem::path& file_;
  std::string_view text_;
  char comment_;
  std::size_t pos_ = 0;
  long line_;      // line of the last token
  long pos_line_;  // line at pos_
};

inline bool finite(const Point3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
/// Throws unless all three coordinates are finite, naming the point "<noun> <number>" (the
/// message is built only then: this runs once per vertex).
inline void check_finite(const Cursor& c, const Point3& p, std::string_view noun, std::int64_t number) {
  if (!finite(p))
    c.fail(std::string(noun) + " " + std::to_string(number) +
           " has a non-finite coordinate (NaN or infinity)");
}

/// A vertex index token of a `base`-based format (0 for OFF and PLY, 1 for the others), checked
/// against the n vertices of the file.
inline VertexId vertex_index(const Cursor& c, std::string_view t, std::int64_t base, std::size_t n) {
  std::int64_t v = 0;
  const Parsed p = parse_int(t, v);
  if (p == Parsed::Invalid) c.fail("expected a vertex index, got " + shown(t));
  const std::int64_t hi = base + static_cast<std::int64_t>(n) - 1;
  if (p == Parsed::OutOfRange || v < base || v > hi)
    c.fail("vertex index " + (p == Parsed::Ok ? std::to_string(v) : shown(t)) +
           " is out of range: " +
           (n == 0 ? std::string("the file has no vertices")
                   : "the file has " + std::to_string(n) + " vertices (valid " +
                         std::to_string(base) + ".." + std::to_string(hi) + ")"));
  return VertexId(static_cast<std::uint32_t>(v - base));
}

/// An unsigned integer stored in `sizeof(U)` bytes of either byte order (binary STL and PLY),
/// assembled byte by byte so it works on any host and at any alignment.
template <class U>
U load_uint(const char* p, bool big_endian) {
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) {
    const auto byte = static_cast<unsigned char>(p[big_endian ? i : sizeof(U) - 1 - i]);
    v = static_cast<U>((v << 8) | byte);
  }
  return v;
}

/// Merges vertices of formats without shared vertices (STL): bit-identical coordinates are one
/// vertex; anything else, even 0.0 and -0.0, stays apart, so no geometry is changed.
class VertexMerger {
 public:
  VertexMerger(std::vector<Point3>& points, std::size_t expected)
      : points_(points) {
    index_.reserve(expected);
  }
  VertexId add(const Point3& p) {
    const Key k{std::bit_cast<std::uint64_t>(p.x), std::bit_cast<std::uint64_t>(p.y),
                std::bit_cast<std::uint64_t>(p.z)};
    const auto [it, inserted] = index_.try_emplace(k, static_cast<std::uint32_t>(points_.size()));
    if (inserted) points_.push_back(p);
    return VertexId(it->second);
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
      h = (h ^ (h >> 31) ^ k[1]) * 0xBF58476D1CE4E5B9ull;
      h = (h ^ (h >> 29) ^ k[2]) * 0x94D049BB133111EBull;
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };
  std::vector<Point3>& points_;
  std::unordered_map<Key, std::uint32_t, KeyHash> index_;
};

/// What the Medit and Gmsh readers produce: a surface or volume mesh, or both.
struct MeshData {
  std::vector<Point3> points;
  std::vector<Triangle> triangles;
  std::vector<std::array<VertexId, 4>> tets;
  std::vector<int> regions;
  bool has_tets = false;  ///< the file declares a tetrahedra section/block (possibly empty)
};

/// A label from the file: refs and tags beyond int are refused, not wrapped.
inline int label_from(const Cursor& c, std::string_view t, std::string_view what) {
  return static_cast<int>(c.integer(t, what, std::numeric_limits<int>::min(),
                                    std::numeric_limits<int>::max()));
}

}  // namespace tetfront::io_detail
