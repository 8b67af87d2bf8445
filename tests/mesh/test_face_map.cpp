// The flat face map against std::unordered_map: random insertions, replacements, look-ups and
// erasures, with keys drawn from a small vertex range so that probe runs collide and wrap, at
// the AFT's load (50%) and the certificate's (80%).

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "tetfront/mesh/face_map.hpp"

namespace tetfront {
namespace {

TEST(FaceMap, AgreesWithUnorderedMap) {
  for (unsigned load : {50u, 80u})
    for (std::uint32_t range : {6u, 40u, 2000u}) {
      std::mt19937_64 rng(1234 + range + load);
      FaceMap<std::uint32_t> table(0, load);
      std::unordered_map<FaceKey, std::uint32_t, FaceKeyHash> ref;
      std::uniform_int_distribution<std::uint32_t> vertex(0, range - 1);
      for (int step = 0; step < 200000; ++step) {
        const FaceKey k = face_key({vertex(rng), vertex(rng), vertex(rng)});
        const int op = static_cast<int>(rng() % 4);
        if (op == 0) {
          const std::uint32_t v = static_cast<std::uint32_t>(rng() % 1000000);
          table[k] = v;
          ref[k] = v;
        } else if (op == 1) {
          ASSERT_EQ(table.erase(k), ref.erase(k) == 1) << "range " << range << ", step " << step;
        } else if (op == 2) {  // operator[] on a missing key makes a value-initialised record
          ASSERT_EQ(table[k], ref[k]) << "range " << range << ", step " << step;
        } else {
          const auto it = ref.find(k);
          const std::uint32_t* got = table.find(k);
          ASSERT_EQ(got != nullptr, it != ref.end()) << "range " << range << ", step " << step;
          if (got) ASSERT_EQ(*got, it->second);
        }
        ASSERT_EQ(table.size(), ref.size());
      }
      std::size_t visited = 0;
      table.for_each([&](const FaceKey& k, std::uint32_t v) {
        ++visited;
        const auto it = ref.find(k);
        ASSERT_TRUE(it != ref.end());
        EXPECT_EQ(v, it->second);
      });
      EXPECT_EQ(visited, ref.size());
    }
}

}  // namespace
}  // namespace tetfront
