// The AFT's face table against std::unordered_map: random insertions, replacements, look-ups
// and erasures, with keys drawn from a small vertex range so that probe runs collide and wrap.

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "face_table.hpp"

namespace tetfront {
namespace {

TEST(FaceTable, AgreesWithUnorderedMap) {
  for (std::uint32_t range : {6u, 40u, 2000u}) {
    std::mt19937_64 rng(1234 + range);
    aft::FaceTable table;
    std::unordered_map<FaceKey, std::uint32_t, FaceKeyHash> ref;
    std::uniform_int_distribution<std::uint32_t> vertex(0, range - 1);
    for (int step = 0; step < 200000; ++step) {
      const FaceKey k = face_key({vertex(rng), vertex(rng), vertex(rng)});
      const int op = static_cast<int>(rng() % 3);
      if (op == 0) {
        const std::uint32_t v = static_cast<std::uint32_t>(rng() % 1000000);
        table.set(k, v);
        ref[k] = v;
      } else if (op == 1) {
        table.erase(k);
        ref.erase(k);
      } else {
        const auto it = ref.find(k);
        ASSERT_EQ(table.get(k), it == ref.end() ? aft::FaceTable::kNone : it->second)
            << "range " << range << ", step " << step;
      }
      ASSERT_EQ(table.size(), ref.size());
    }
    for (const auto& [k, v] : ref) ASSERT_EQ(table.get(k), v);
  }
}

}  // namespace
}  // namespace tetfront
