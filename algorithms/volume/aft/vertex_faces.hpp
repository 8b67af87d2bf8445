// The front faces at each vertex, in the order they joined: a cache line per vertex.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace tetfront::aft {

/// Up to kInline faces per vertex sit in the vertex's own 64-byte slot; a vertex with more has
/// its whole list in a side table until it is empty again. The lists were vectors: a header and
/// a buffer elsewhere (two cache misses per look-up on large fronts) and a reallocation as they
/// grew, whose frees cost glibc's fastbin consolidations.
class VertexFaces {
 public:
  static constexpr std::uint32_t kInline = 15;

  void reserve(std::size_t vertices) { slots_.reserve(vertices); }
  void resize(std::size_t vertices) { slots_.resize(vertices); }
  std::size_t size() const { return slots_.size(); }

  void push(std::uint32_t v, std::uint32_t face) {
    if (v >= slots_.size()) slots_.resize(v + 1);
    Slot& s = slots_[v];
    if (s.n < kInline) {
      s.f[s.n++] = face;
      return;
    }
    std::vector<std::uint32_t>& list = spilled_[v];
    if (s.n == kInline) list.assign(s.f, s.f + kInline);  // the slot moves to the side table
    list.push_back(face);
    s.n = static_cast<std::uint32_t>(list.size());
  }

  /// Takes `face` out of v's list, keeping the order of the others. It must be there.
  void erase(std::uint32_t v, std::uint32_t face) {
    Slot& s = slots_[v];
    if (s.n <= kInline) {
      std::uint32_t* const end = s.f + s.n;
      std::uint32_t* const at = std::find(s.f, end, face);
      std::copy(at + 1, end, at);
      --s.n;
      return;
    }
    const auto it = spilled_.find(v);
    std::vector<std::uint32_t>& list = it->second;
    list.erase(std::find(list.begin(), list.end(), face));
    s.n = static_cast<std::uint32_t>(list.size());
    if (s.n <= kInline) {  // back into the slot
      std::copy(list.begin(), list.end(), s.f);
      spilled_.erase(it);
    }
  }

  std::span<const std::uint32_t> at(std::uint32_t v) const {
    const Slot& s = slots_[v];
    if (s.n <= kInline) return {s.f, s.n};
    const std::vector<std::uint32_t>& list = spilled_.at(v);
    return {list.data(), list.size()};
  }
  bool empty(std::uint32_t v) const { return v >= slots_.size() || slots_[v].n == 0; }
  /// The number of faces at v (0 for a vertex never pushed).
  std::uint32_t count(std::uint32_t v) const { return v < slots_.size() ? slots_[v].n : 0; }

 private:
  struct alignas(64) Slot {
    std::uint32_t n = 0;  ///< faces at the vertex; above kInline they are in spilled_
    std::uint32_t f[kInline];
  };
  std::vector<Slot> slots_;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> spilled_;
};

}  // namespace tetfront::aft
