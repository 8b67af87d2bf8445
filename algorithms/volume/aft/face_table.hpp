// The live front faces by vertex set: an open-addressing hash table (linear probing, deletion by
// backward shift, no tombstones). On large fronts std::unordered_map's node per entry cost a
// cache miss per look-up; here a look-up reads one or two adjacent slots.
#pragma once

#include <cstdint>
#include <vector>

#include "tetfront/mesh/face_key.hpp"

namespace tetfront::aft {

class FaceTable {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  FaceTable() { slots_.assign(16, Slot{}); }

  /// Room for n entries without growing.
  void reserve(std::size_t n) {
    while (2 * n > slots_.size()) grow();
  }

  /// Inserts or replaces the value for key.
  void set(const FaceKey& key, std::uint32_t value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = home(key);
    while (slots_[i].value != kNone) {
      if (slots_[i].key == key) {
        slots_[i].value = value;
        return;
      }
      i = (i + 1) & mask();
    }
    slots_[i] = {key, value};
    ++size_;
  }

  /// The value for key, or kNone.
  std::uint32_t get(const FaceKey& key) const {
    for (std::size_t i = home(key);; i = (i + 1) & mask()) {
      if (slots_[i].value == kNone) return kNone;
      if (slots_[i].key == key) return slots_[i].value;
    }
  }

  /// Removes key if present.
  void erase(const FaceKey& key) {
    std::size_t i = home(key);
    for (;; i = (i + 1) & mask()) {
      if (slots_[i].value == kNone) return;
      if (slots_[i].key == key) break;
    }
    // Backward shift: move later entries of the probe run into the hole when their home
    // position allows it, so that no look-up ever stops early at the hole.
    std::size_t hole = i;
    for (std::size_t j = (i + 1) & mask(); slots_[j].value != kNone; j = (j + 1) & mask()) {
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
  }

  std::size_t size() const { return size_; }

 private:
  struct Slot {
    FaceKey key{};
    std::uint32_t value = kNone;
  };
  std::size_t mask() const { return slots_.size() - 1; }
  /// Fibonacci hashing: the high bits of the product, which depend on every bit of the hash.
  std::size_t home(const FaceKey& k) const {
    return static_cast<std::size_t>((std::uint64_t(FaceKeyHash{}(k)) * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void grow() {
    --shift_;
    std::vector<Slot> old(slots_.size() * 2, Slot{});
    old.swap(slots_);
    size_ = 0;
    for (const Slot& s : old)
      if (s.value != kNone) set(s.key, s.value);
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  int shift_ = 60;  ///< 64 - log2(slots)
};

}  // namespace tetfront::aft
