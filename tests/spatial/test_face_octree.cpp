// The face octree returns exactly the faces whose balls meet the query ball (brute force),
// through insertions and removals.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "support/random.hpp"
#include "tetfront/spatial/face_octree.hpp"

namespace tetfront {
namespace {

TEST(FaceOctree, LevelsFollowTheRadius) {
  const FaceOctree t({0, 0, 0}, 8.0);
  EXPECT_EQ(t.level_of(8.0), 0);
  EXPECT_EQ(t.level_of(4.0), 1);  // R <= 2^-1 H exactly
  EXPECT_EQ(t.level_of(4.000001), 0);
  EXPECT_EQ(t.level_of(1.0), 3);
  EXPECT_EQ(t.level_of(0.9), 3);
}

// With `coarser` levels the query prunes a child by its cell grown by r + 2^-coarser of its size;
// radii of exactly 2^-k sit on that bound, and queries exactly touching a face's ball are kept.
class FaceOctreeQueries : public ::testing::TestWithParam<int> {};

TEST_P(FaceOctreeQueries, MatchBruteForce) {
  auto rng = test::seeded_rng(41);
  std::uniform_real_distribution<double> u(0, 1), r(0.001, 0.1);
  FaceOctree t({0, 0, 0}, 1.0, 24, GetParam());
  struct Face {
    Point3 c;
    double r;
    bool alive;
  };
  std::vector<Face> faces;
  std::size_t mismatches = 0, found = 0;
  for (int step = 0; step < 20000; ++step) {
    const int op = step < 3000 ? 0 : static_cast<int>(u(rng) * 3);
    if (op == 0) {  // insert; radii over two orders of magnitude put faces on several levels
      const double rad = u(rng) < 0.2 ? std::ldexp(1.0, -static_cast<int>(3 + u(rng) * 8))
                                      : std::pow(r(rng), 1.5);
      faces.push_back({{u(rng), u(rng), u(rng)}, rad, true});
      t.insert(static_cast<std::uint32_t>(faces.size() - 1), faces.back().c, rad);
    } else if (op == 1) {  // remove a random live face
      const std::size_t i = static_cast<std::size_t>(u(rng) * double(faces.size()));
      if (i < faces.size() && faces[i].alive) {
        faces[i].alive = false;
        t.remove(static_cast<std::uint32_t>(i));
      }
    } else {  // query
      Point3 x{u(rng), u(rng), u(rng)};
      double q = r(rng);
      if (u(rng) < 0.1 && !faces.empty()) {  // a ball that just reaches a face's ball along x
        const std::size_t i = static_cast<std::size_t>(u(rng) * double(faces.size()));
        const Face& f = faces[i % faces.size()];
        x = {f.c.x + 0.25, f.c.y, f.c.z};
        q = 0.25 - f.r;
        if (!(q > 0)) q = 0.01;
      }
      std::vector<std::uint32_t> got, want;
      t.query(x, q, [&](std::uint32_t f) { got.push_back(f); });
      for (std::size_t i = 0; i < faces.size(); ++i) {
        if (!faces[i].alive) continue;
        const double dx = faces[i].c.x - x.x, dy = faces[i].c.y - x.y, dz = faces[i].c.z - x.z;
        const double lim = q + faces[i].r;
        if (dx * dx + dy * dy + dz * dz <= lim * lim) want.push_back(static_cast<std::uint32_t>(i));
      }
      std::sort(got.begin(), got.end());
      mismatches += got != want;
      found += want.size();
    }
  }
  std::size_t alive = 0;
  for (const Face& f : faces) alive += f.alive;
  EXPECT_EQ(t.size(), alive);
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(found, 1000u);
}

INSTANTIATE_TEST_SUITE_P(Coarser, FaceOctreeQueries, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace tetfront
