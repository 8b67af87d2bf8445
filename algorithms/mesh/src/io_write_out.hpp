// Private to io_write.cpp: the buffered output of the writers, and the mesh they write.
#pragma once

#include <array>
#include <cerrno>
#include <charconv>
#include <concepts>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "tetfront/mesh/io.hpp"

namespace tetfront::io_detail {

/// What every writer gets: a surface (tets empty, volume false) or a volume mesh.
struct MeshView {
  std::span<const Point3> points;
  std::span<const Triangle> triangles;
  std::span<const std::array<VertexId, 4>> tets;
  std::span<const int> regions;  ///< empty: every tet in region 0
  bool volume = false;
  int region(std::size_t tet) const { return regions.empty() ? 0 : regions[tet]; }
};

/// Text output in 1 MiB chunks. Doubles with 17 significant digits ("%.17g", without the
/// locale's decimal comma); a failed write is an IoError naming the target file.
class Out {
 public:
  Out(const std::filesystem::path& file, std::FILE* f) : file_(file), f_(f) {
    buf_.reserve(kChunk + 256);
  }
  Out& operator<<(std::string_view s) {
    buf_.append(s);
    return maybe_flush();
  }
  Out& operator<<(const char* s) { return *this << std::string_view(s); }
  Out& operator<<(char c) {
    buf_.push_back(c);
    return maybe_flush();
  }
  Out& operator<<(double d) {
    char b[32];
    const auto r = std::to_chars(b, b + sizeof b, d, std::chars_format::general, 17);
    buf_.append(b, r.ptr);
    return maybe_flush();
  }
  template <std::integral T>
  Out& operator<<(T v) {
    char b[24];
    const auto r = std::to_chars(b, b + sizeof b, v);
    buf_.append(b, r.ptr);
    return maybe_flush();
  }
  void flush() {
    if (buf_.empty()) return;
    if (std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
      throw IoError(file_, 0, std::string("cannot write the file: ") + std::strerror(errno));
    buf_.clear();
  }

 private:
  static constexpr std::size_t kChunk = 1 << 20;
  Out& maybe_flush() {
    if (buf_.size() >= kChunk) flush();
    return *this;
  }
  const std::filesystem::path& file_;
  std::FILE* f_;
  std::string buf_;
};

}  // namespace tetfront::io_detail
