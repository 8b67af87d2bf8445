// The face octree returns every face whose ball meets the query ball and none beyond the bound
// its single precision allows (brute force), through insertions and removals; the balls it
// hands back hold the faces' own.

#include <algorithm>
#include <cmath>
#include <ostream>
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
  std::size_t mismatches = 0, collect_mismatches = 0, found = 0, bad_items = 0, duplicates = 0;
  long extra = 0;
  FaceOctree::Hits kept_hits;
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
      // collect() with a face excepted: query()'s faces in the same order less that one
      // (found or not), in a buffer reused and cleared as the AFT does.
      const std::uint32_t except = got.empty() || u(rng) < 0.3
                                       ? static_cast<std::uint32_t>(u(rng) * double(faces.size()))
                                       : got[static_cast<std::size_t>(u(rng) * double(got.size())) % got.size()];
      FaceOctree::Hits hits;
      if (step % 2 == 0) {  // reused, grown and cleared as the AFT does
        hits = kept_hits;
        hits.clear();
      }
      t.collect(x, q, except, hits);
      std::vector<std::uint32_t> collected, expected;
      for (const FaceOctree::Item& e : hits) collected.push_back(e.face);
      for (std::uint32_t f : got)
        if (f != except) expected.push_back(f);
      collect_mismatches += collected != expected;
      kept_hits = hits;
      for (std::size_t i = 0; i < faces.size(); ++i) {
        if (!faces[i].alive) continue;
        const double dx = faces[i].c.x - x.x, dy = faces[i].c.y - x.y, dz = faces[i].c.z - x.z;
        const double lim = q + faces[i].r;
        if (dx * dx + dy * dy + dz * dz <= lim * lim) want.push_back(static_cast<std::uint32_t>(i));
      }
      // Every face found: in the bound of a single-precision test, its ball within slack() of
      // the face's; and no face found twice.
      const Point3 o = t.origin();
      double m = std::max({std::fabs(x.x - o.x), std::fabs(x.y - o.y), std::fabs(x.z - o.z), q});
      for (const Face& f : faces)
        m = std::max({m, std::fabs(f.c.x - o.x), std::fabs(f.c.y - o.y), std::fabs(f.c.z - o.z), f.r});
      for (const FaceOctree::Item& e : hits) {
        const Face& f = faces[e.face];
        const double dx = f.c.x - x.x, dy = f.c.y - x.y, dz = f.c.z - x.z;
        const double bound = (q + f.r) * (1 + 0x1p-18) + std::ldexp(m, -18);
        const Point3 c = e.centre();
        const double ex = c.x - (f.c.x - o.x), ey = c.y - (f.c.y - o.y), ez = c.z - (f.c.z - o.z);
        const bool ok = f.alive && std::sqrt(dx * dx + dy * dy + dz * dz) <= bound &&
                        std::sqrt(ex * ex + ey * ey + ez * ez) <= t.slack() && e.radius >= f.r;
        bad_items += !ok;
      }
      std::sort(got.begin(), got.end());
      duplicates += std::adjacent_find(got.begin(), got.end()) != got.end();
      extra += got.size() - want.size();
      mismatches += !std::includes(got.begin(), got.end(), want.begin(), want.end());
      found += want.size();
    }
  }
  std::size_t alive = 0;
  for (const Face& f : faces) alive += f.alive;
  EXPECT_EQ(t.size(), alive);
  EXPECT_EQ(mismatches, 0u);  // a face whose ball meets the query's not found
  EXPECT_EQ(collect_mismatches, 0u);
  EXPECT_EQ(bad_items, 0u);
  EXPECT_EQ(duplicates, 0u);
  EXPECT_GT(found, 1000u);
  // The balls that just reach a face's: single precision adds a few faces, not many.
  EXPECT_LT(extra, static_cast<long>(found / 100));
}

INSTANTIATE_TEST_SUITE_P(Coarser, FaceOctreeQueries, ::testing::Values(0, 1, 2));

// The single-precision test of a node's scan may pass extra faces but never drop one: balls that
// touch exactly (distance r + R in exact arithmetic, dyadic coordinates) are found, far from the
// origin, at small scales, and at scales where the test is off (every face of a node visited is
// returned); where it is on, faces beyond its bound (see collect()) are not returned.
struct Placement {
  double offset, scale;
};
void PrintTo(const Placement& p, std::ostream* os) { *os << "offset " << p.offset << ", scale " << p.scale; }
class FaceOctreeTouching : public ::testing::TestWithParam<Placement> {};

TEST_P(FaceOctreeTouching, ExactContactIsKept) {
  const auto [offset, scale] = GetParam();
  auto rng = test::seeded_rng(43);
  std::uniform_int_distribution<int> cell(0, 1023), rad(1, 64);
  const Point3 lo{offset, offset, offset};
  FaceOctree t(lo, 1024 * scale, 24, 2);
  std::vector<Point3> centre;
  std::vector<double> radius;
  // Centres on a grid of spacing `scale` (dyadic steps from a dyadic offset: exact sums).
  for (std::uint32_t f = 0; f < 3000; ++f) {
    centre.push_back({offset + cell(rng) * scale, offset + cell(rng) * scale, offset + cell(rng) * scale});
    radius.push_back(rad(rng) * scale / 16);
    t.insert(f, centre.back(), radius.back());
  }
  std::size_t touching = 0, collected = 0, beyond = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::uint32_t f = static_cast<std::uint32_t>(k % centre.size());
    const double q = rad(rng) * scale / 16;
    const int axis = k % 3;
    Point3 x = centre[f];
    (axis == 0 ? x.x : axis == 1 ? x.y : x.z) += (k % 2 ? 1 : -1) * (q + radius[f]);
    bool found = false;
    t.query(x, q, [&](std::uint32_t g) { found = found || g == f; });
    FaceOctree::Hits hits;
    t.collect(x, q, f == 0 ? 1 : 0, hits);
    collected += std::any_of(hits.begin(), hits.end(), [&](const FaceOctree::Item& e) { return e.face == f; });
    touching += found;
    // Beyond the bound: the query radius short by (r + R) 2^-17 + 2^-17 M, with M at most
    // 520 scale (centres within 512 scale of the root cell's centre, queries within 8 scale).
    bool found_short = false;
    const double m = 520 * scale;
    t.query(x, q - (q + radius[f]) * 0x1p-17 - m * 0x1p-17,
            [&](std::uint32_t g) { found_short = found_short || g == f; });
    beyond += found_short;
  }
  EXPECT_EQ(touching, 2000u);
  EXPECT_EQ(collected, 2000u);
  // M = 520 scale below 1e-12: the test is off and the nodes' faces all come back.
  if (520 * scale >= 1e-12) {
    EXPECT_EQ(beyond, 0u);
  } else {
    EXPECT_GT(beyond, 1000u);
  }
}

INSTANTIATE_TEST_SUITE_P(Placements, FaceOctreeTouching,
                         ::testing::Values(Placement{0, 0x1p-10}, Placement{0x1p20, 0x1p-10},
                                           Placement{-0x1p30, 1.0}, Placement{0, 0x1p-40},
                                           Placement{0x1p52, 0x1p10}, Placement{0x1p16, 0x1p-30},
                                           Placement{0, 0x1p-60}));

}  // namespace
}  // namespace tetfront
