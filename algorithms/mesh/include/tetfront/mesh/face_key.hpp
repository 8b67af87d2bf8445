// A triangle's vertex set as a hash key, with the orientation of an ordered triple against it:
// the one way faces are matched across tets, fronts and surfaces.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace tetfront {

struct FaceKey {
  std::array<std::uint32_t, 3> v;  ///< sorted
  // Field by field: the defaulted form compares the arrays by a call to memcmp, 4% of sliver
  // removal's time in its face tables.
  friend bool operator==(const FaceKey& a, const FaceKey& b) {
    return a.v[0] == b.v[0] && a.v[1] == b.v[1] && a.v[2] == b.v[2];
  }
};

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const noexcept {
    std::uint64_t h = k.v[0];
    h = h * 0x9E3779B97F4A7C15ull ^ k.v[1];
    h = h * 0x9E3779B97F4A7C15ull ^ k.v[2];
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

/// The key of f; `orientation` is +1 when f is an even permutation of the sorted triple, -1 when
/// odd (so two faces on the same vertices are opposite iff their orientations differ).
inline FaceKey face_key(std::array<std::uint32_t, 3> f, int& orientation) {
  orientation = 1;
  if (f[0] > f[1]) std::swap(f[0], f[1]), orientation = -orientation;
  if (f[1] > f[2]) std::swap(f[1], f[2]), orientation = -orientation;
  if (f[0] > f[1]) std::swap(f[0], f[1]), orientation = -orientation;
  return {f};
}

inline FaceKey face_key(const std::array<std::uint32_t, 3>& f) {
  int ignored;
  return face_key(f, ignored);
}

/// An edge's vertex pair as one key, whatever the order of a and b.
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t{a} << 32) | b;
}

}  // namespace tetfront
