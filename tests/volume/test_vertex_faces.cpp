// The AFT's per-vertex face lists against vectors: random pushes and erasures on a few vertices,
// so that lists grow past the slot's inline capacity, spill and come back, in order.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "vertex_faces.hpp"

namespace tetfront {
namespace {

TEST(VertexFaces, AgreesWithVectors) {
  std::mt19937_64 rng(77);
  constexpr std::uint32_t kVertices = 5;
  aft::VertexFaces lists;
  std::vector<std::vector<std::uint32_t>> ref(kVertices);
  std::uint32_t next = 0, spilled = 0, returned = 0;
  for (int step = 0; step < 100000; ++step) {
    const std::uint32_t v = static_cast<std::uint32_t>(rng() % kVertices);
    auto& r = ref[v];
    // Lists drift around the inline capacity (15 faces), past it and back.
    const bool push = r.empty() || (rng() % 100) < (r.size() < 16 ? 60u : 40u);
    const std::size_t before = r.size();
    if (push) {
      lists.push(v, next);
      r.push_back(next++);
    } else {
      const std::uint32_t f = r[rng() % r.size()];
      lists.erase(v, f);
      r.erase(std::find(r.begin(), r.end(), f));
    }
    spilled += before == aft::VertexFaces::kInline && r.size() > before;
    returned += before == aft::VertexFaces::kInline + 1 && r.size() < before;
    const auto got = lists.at(v);
    ASSERT_TRUE(std::equal(got.begin(), got.end(), r.begin(), r.end())) << "step " << step;
    ASSERT_EQ(lists.empty(v), r.empty());
  }
  EXPECT_GT(spilled, 100u);
  EXPECT_GT(returned, 100u);
  // A vertex past the end has no faces.
  EXPECT_TRUE(lists.empty(kVertices + 10));
}

}  // namespace
}  // namespace tetfront
