#include "tetfront/spatial/face_octree.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tetfront {

FaceOctree::FaceOctree(const Point3& lo, double H, int max_level, int coarser)
    : lo_(lo), H_(H), origin_{lo.x + H / 2, lo.y + H / 2, lo.z + H / 2}, max_level_(max_level),
      coarser_(std::max(0, coarser)),
      radius_bound_(std::ldexp(1.0, -coarser_)) {
  nodes_.emplace_back();
}

int FaceOctree::level_of(double radius) const {
  if (!(radius > 0)) return max_level_;
  // The smallest n with radius <= 2^-n H, i.e. n = floor(log2(H / radius)), checked exactly.
  int n = std::max(0, static_cast<int>(std::floor(std::log2(H_ / radius))));
  while (n > 0 && radius > std::ldexp(H_, -n)) --n;
  while (n < max_level_ && radius <= std::ldexp(H_, -(n + 1))) ++n;
  return std::min(n, max_level_);
}

namespace {
float round_up(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) < v ? std::nextafter(f, INFINITY) : f;
}
// The lanes' relative margin, 2^-20: far above the float roundings it covers (see prefilter()).
constexpr double kLaneGrowth = 1 + 0x1p-20;

int child_index(const Point3& c, const Point3& lo, double half) {
  // Clamp to the root cell: a centre on or past the boundary goes to the nearest child.
  return (c.x >= lo.x + half ? 1 : 0) | (c.y >= lo.y + half ? 2 : 0) | (c.z >= lo.z + half ? 4 : 0);
}
}  // namespace

FaceOctree::Lanes FaceOctree::empty_lanes() {
  Lanes l;
  l.x = l.y = l.z = F4{} + NAN;
  l.r = F4{};
  return l;
}

// Why the single-precision test never drops a face whose ball meets the query's, d = |c - x| <=
// r + R in exact arithmetic. Coordinates are taken relative to origin_ (in double precision: an
// error of 2^-53 of the result, which the margins below cover many times over). Let M bound
// |coordinate| of c and x and r, R (centres and radii inserted are tracked in max_abs_).
// Rounding c and x to float moves each difference by at most
// 2^-24 2M, so the float differences' norm is at most d + 2^-23 sqrt(3) M, and the float sum of
// squares exceeds that norm squared by a factor below 1 + 2^-21. The radii are rounded up from
// R (1 + 2^-20) and (r + delta)(1 + 2^-20) with delta = 2^-20 M > 2^-23 sqrt(3) M, and their
// float sum and square lose less than a factor 1 - 2^-22, so the float limit squared is at
// least (r + R + delta)^2 (1 + 2^-21): the face passes. With M in [1e-12, 1e15] no square
// overflows or leaves the normal range (delta^2 >= 1e-36); outside it the test is skipped.
// The other way, for the bound on a face returned: the float test passing means
// fl(|c_f - x_f|^2) <= fl(lim^2) with lim <= (r + R + 2^-20 M)(1 + 2^-19); the float distance is
// within a factor 1 - 2^-21 of |c_f - x_f| >= d - 2^-22 M, so d <= (r + R)(1 + 2^-18) + 2^-18 M.
FaceOctree::Coarse FaceOctree::prefilter(const Point3& x, double r) const {
  const Point3 d{x.x - origin_.x, x.y - origin_.y, x.z - origin_.z};
  const double m = std::max({max_abs_, std::fabs(d.x), std::fabs(d.y), std::fabs(d.z), std::fabs(r)});
  Coarse q;
  if (!(m >= 1e-12 && m <= 1e15)) return q;  // also NaN
  q.on = true;
  q.x = static_cast<float>(d.x);
  q.y = static_cast<float>(d.y);
  q.z = static_cast<float>(d.z);
  q.r = round_up((r + std::ldexp(m, -20)) * kLaneGrowth);
  return q;
}

#if defined(__SSE2__)
namespace {
// For each mask of four lanes, the positions of its set bits in order (then zeros) and their
// number: collect_node()'s compaction of a group's passing slots.
struct Compact {
  alignas(16) std::uint32_t slot[4];
  std::uint32_t count;
};
constexpr std::array<Compact, 16> make_compact() {
  std::array<Compact, 16> t{};
  for (unsigned m = 0; m < 16; ++m) {
    std::uint32_t c = 0;
    for (std::uint32_t j = 0; j < 4; ++j)
      if (m & (1u << j)) t[m].slot[c++] = j;
    t[m].count = c;
  }
  return t;
}
constexpr std::array<Compact, 16> kCompact = make_compact();
}  // namespace
#endif

void FaceOctree::collect_node(std::uint32_t n, const Point3& lo, double size, const Point3& x,
                              double r, const Coarse& q, std::uint32_t except, Hits& out) const {
  const Node& node = nodes_[n];
  const std::size_t nf = node.faces.size();
  if (nf != 0) {
    if (out.items.size() < out.size + nf) out.items.resize(std::max(out.size + nf, 2 * out.items.size()));
    Item* dst = out.items.data();
    const Ids* ids = node.faces.data();
    const Lanes* lanes = node.lanes.data();
    std::size_t k = out.size;
    auto keep = [&](std::size_t i) {
      const Lanes& l = lanes[i / 4];
      const std::size_t j = i % 4;
      dst[k] = {l.x[j], l.y[j], l.z[j], l.r[j], ids[i].face, ids[i].v};
      k += static_cast<std::size_t>(ids[i].face != except);
    };
    if (!q.on) {
      for (std::size_t i = 0; i < nf; ++i) keep(i);
    } else {
      // The slots that pass the single-precision test, compacted a chunk of lanes at a time,
      // then copied out in slot order. Empty lanes (past nf) have NaN centres and fail.
      const F4 qx = F4{} + q.x, qy = F4{} + q.y, qz = F4{} + q.z, qr = F4{} + q.r;
      constexpr std::size_t kChunk = 16;
      std::uint32_t pass[4 * kChunk];
      const std::size_t groups = node.lanes.size();
      for (std::size_t b0 = 0; b0 < groups; b0 += kChunk) {
        const std::size_t b1 = std::min(groups, b0 + kChunk);
        std::size_t c = 0;
        for (std::size_t b = b0; b < b1; ++b) {
          const Lanes& l = lanes[b];
          const F4 dx = l.x - qx, dy = l.y - qy, dz = l.z - qz, lim = qr + l.r;
          const I4 in = dx * dx + dy * dy + dz * dz <= lim * lim;
          const std::uint32_t base = static_cast<std::uint32_t>(4 * b);
#if defined(__SSE2__)
          // The lanes' mask picks the group's passing slots, in order, from a table: one
          // store of four indices, of which the first popcount(mask) count.
          const unsigned m = static_cast<unsigned>(_mm_movemask_ps(reinterpret_cast<__m128>(in)));
          const __m128i idx = _mm_add_epi32(
              _mm_load_si128(reinterpret_cast<const __m128i*>(kCompact[m].slot)),
              _mm_set1_epi32(static_cast<int>(base)));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(pass + c), idx);
          c += kCompact[m].count;
#else
          for (int j = 0; j < 4; ++j) {
            pass[c] = base + static_cast<std::uint32_t>(j);
            c += static_cast<std::size_t>(in[j] & 1);
          }
#endif
        }
        for (std::size_t t = 0; t < c; ++t) keep(pass[t]);
      }
    }
    out.size = k;
  }
  // Faces below a child have centres in its cell and radius <= its size times 2^-coarser (a
  // face sits `coarser` levels above its own): a child is visited when its cell, grown by
  // that, meets the query ball. The children to visit are a bit mask found without branches,
  // and their memory is prefetched before the first descent, so that the cache misses of a
  // large tree overlap instead of following one another.
  const double half = size / 2;
  const double reach = r + half * radius_bound_;
  const double rr = reach * reach;
  auto gap2 = [&](double c, double v) {
    const double g = std::max(std::max(c - v, v - (c + half)), 0.0);
    return g * g;
  };
  const double sx[2] = {gap2(lo.x, x.x), gap2(lo.x + half, x.x)};
  const double sy[2] = {gap2(lo.y, x.y), gap2(lo.y + half, x.y)};
  const double sz[2] = {gap2(lo.z, x.z), gap2(lo.z + half, x.z)};
  unsigned mask = 0;
  for (int i = 0; i < 8; ++i) {
    const bool in = (node.below[i] != 0) & (sx[i & 1] + sy[(i >> 1) & 1] + sz[i >> 2] <= rr);
    mask |= static_cast<unsigned>(in) << i;
  }
  for (unsigned m = mask; m != 0; m &= m - 1) {
    const Node& c = nodes_[node.child[__builtin_ctz(m)]];
    __builtin_prefetch(&c);
    if (!c.lanes.empty()) __builtin_prefetch(c.lanes.data());
  }
  for (unsigned m = mask; m != 0; m &= m - 1) {
    const int i = __builtin_ctz(m);
    const Point3 clo{lo.x + (i & 1 ? half : 0), lo.y + (i & 2 ? half : 0), lo.z + (i & 4 ? half : 0)};
    collect_node(node.child[i], clo, half, x, r, q, except, out);
  }
}

void FaceOctree::insert(std::uint32_t face, const Point3& centre, double radius,
                        const std::array<std::uint32_t, 3>& vertices) {
  if (face >= where_.size()) where_.resize(face + 1);
  const int level = std::max(0, level_of(radius) - coarser_);
  // Down from the root to the cell of the centre at that level, counting the face on the way
  // and making the nodes missing.
  std::uint32_t n = 0;
  Point3 lo = lo_;
  double size = H_;
  for (int l = 0; l < level; ++l) {
    const double half = size / 2;
    const int i = child_index(centre, lo, half);
    if (nodes_[n].child[i] == kNone) {
      const std::uint32_t c = static_cast<std::uint32_t>(nodes_.size());
      nodes_.emplace_back();  // may move the nodes: hold indices only
      nodes_[c].parent = n;
      nodes_[c].index = static_cast<std::uint32_t>(i);
      nodes_[n].child[i] = c;
    }
    ++nodes_[n].below[i];
    n = nodes_[n].child[i];
    lo = {lo.x + (i & 1 ? half : 0), lo.y + (i & 2 ? half : 0), lo.z + (i & 4 ? half : 0)};
    size = half;
  }
  Entry& e = where_[face];
  e.node = n;
  Node& node = nodes_[n];
  e.slot = static_cast<std::uint32_t>(node.faces.size());
  node.faces.push_back({face, vertices});
  if (e.slot % 4 == 0) node.lanes.push_back(empty_lanes());
  const Point3 d{centre.x - origin_.x, centre.y - origin_.y, centre.z - origin_.z};
  Lanes& l = node.lanes[e.slot / 4];
  const std::size_t k = e.slot % 4;
  l.x[k] = static_cast<float>(d.x);
  l.y[k] = static_cast<float>(d.y);
  l.z[k] = static_cast<float>(d.z);
  l.r[k] = round_up(radius * kLaneGrowth);
  max_abs_ = std::max({max_abs_, std::fabs(d.x), std::fabs(d.y), std::fabs(d.z), std::fabs(radius)});
  ++size_;
}

void FaceOctree::remove(std::uint32_t face) {
  Entry& e = where_[face];
  Node& node = nodes_[e.node];
  auto& list = node.faces;
  // The last face moves into the slot, its lane with it; the last lane is emptied.
  const std::size_t last = list.size() - 1;
  Lanes& to = node.lanes[e.slot / 4];
  Lanes& from = node.lanes[last / 4];
  const std::size_t i = e.slot % 4, j = last % 4;
  to.x[i] = from.x[j];
  to.y[i] = from.y[j];
  to.z[i] = from.z[j];
  to.r[i] = from.r[j];
  list[e.slot] = list[last];
  where_[list[e.slot].face].slot = e.slot;
  list.pop_back();
  if (last % 4 == 0) {
    node.lanes.pop_back();
  } else {
    from.x[j] = from.y[j] = from.z[j] = NAN;
    from.r[j] = 0;
  }
  // Up to the root, uncounting the face.
  for (std::uint32_t n = e.node; n != 0; n = nodes_[n].parent) --nodes_[nodes_[n].parent].below[nodes_[n].index];
  e.node = kNone;
  --size_;
}

}  // namespace tetfront
