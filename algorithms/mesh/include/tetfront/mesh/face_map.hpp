// Records by a triangle's vertex set in one flat array: open addressing with linear probing,
// Fibonacci hashing and deletion by backward shift (no tombstones). A look-up reads one or two
// adjacent slots where std::unordered_map reads a bucket and a node: on large meshes that node
// is a cache miss per look-up (on cube_u_m53 the certificate's map was 41% of `tetfront mesh`'s
// L2 misses in callgrind's cache model), and no node is allocated per face.
//
// The AFT's front faces (looked up on every step, at most half full) and the certificate's
// face records (one pass, at most 80% full to save memory) both live in one of these.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tetfront/mesh/face_key.hpp"

namespace tetfront {

template <class V>
class FaceMap {
 public:
  /// Room for `expected` entries without growing; the table doubles before it would be fuller
  /// than max_load_percent (50: short probe runs; 80: a fifth less memory than at 64).
  explicit FaceMap(std::size_t expected = 0, unsigned max_load_percent = 50)
      : load_(max_load_percent < 10 ? 10 : max_load_percent > 90 ? 90 : max_load_percent) {
    std::size_t capacity = 16;
    while (capacity * load_ < expected * 100) capacity *= 2;
    resize(capacity);
  }

  /// Room for n entries without growing (one new array: reserving step by step would hold the
  /// last two arrays at once, half as much memory again at the peak).
  void reserve(std::size_t n) {
    std::size_t capacity = slots_.size();
    while (capacity * load_ < n * 100) capacity *= 2;
    if (capacity > slots_.size()) resize(capacity);
  }
  std::size_t size() const { return size_; }

  /// The record of k, value-initialised when new.
  V& operator[](const FaceKey& k) {
    if ((size_ + 1) * 100 > slots_.size() * load_) grow();
    for (std::size_t i = home(k);; i = next(i)) {
      Slot& s = slots_[i];
      if (is_empty(s)) {
        s.key = k;
        s.value = V{};
        ++size_;
        return s.value;
      }
      if (s.key == k) return s.value;
    }
  }
  /// The record of k, or null.
  const V* find(const FaceKey& k) const {
    for (std::size_t i = home(k);; i = next(i)) {
      const Slot& s = slots_[i];
      if (is_empty(s)) return nullptr;
      if (s.key == k) return &s.value;
    }
  }
  V* find(const FaceKey& k) { return const_cast<V*>(static_cast<const FaceMap&>(*this).find(k)); }

  /// Removes k if present; true when it was.
  bool erase(const FaceKey& k) {
    std::size_t i = home(k);
    for (;; i = next(i)) {
      if (is_empty(slots_[i])) return false;
      if (slots_[i].key == k) break;
    }
    // Backward shift: later entries of the probe run move into the hole when their home
    // position allows it, so that no look-up ever stops early at the hole.
    std::size_t hole = i;
    for (std::size_t j = next(i); !is_empty(slots_[j]); j = next(j)) {
      const std::size_t h = home(slots_[j].key);
      // j's entry may move to the hole unless its home lies cyclically in (hole, j].
      const bool stays = hole <= j ? (hole < h && h <= j) : (hole < h || h <= j);
      if (!stays) {
        slots_[hole] = slots_[j];
        hole = j;
      }
    }
    slots_[hole] = Slot{};
    --size_;
    return true;
  }

  /// visit(key, record) for every entry, in slot order.
  template <class Visit>
  void for_each(Visit&& visit) const {
    for (const Slot& s : slots_)
      if (!is_empty(s)) visit(s.key, s.value);
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;  // a sorted key's smallest vertex: never
  struct Slot {
    FaceKey key{{kEmpty, kEmpty, kEmpty}};
    V value{};
  };
  static bool is_empty(const Slot& s) { return s.key.v[0] == kEmpty; }
  std::size_t next(std::size_t i) const { return (i + 1) & (slots_.size() - 1); }
  /// Fibonacci hashing: the high bits of the product, which depend on every bit of the hash.
  std::size_t home(const FaceKey& k) const {
    return static_cast<std::size_t>((std::uint64_t(FaceKeyHash{}(k)) * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void grow() { resize(2 * slots_.size()); }
  /// Moves the entries into a table of `capacity` slots, a power of two.
  void resize(std::size_t capacity) {
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c /= 2) --shift_;
    std::vector<Slot> old(capacity);
    old.swap(slots_);
    size_ = 0;
    for (const Slot& s : old)
      if (!is_empty(s)) (*this)[s.key] = s.value;
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  unsigned load_;
  int shift_ = 64;  ///< 64 - log2(slots)
};

}  // namespace tetfront
