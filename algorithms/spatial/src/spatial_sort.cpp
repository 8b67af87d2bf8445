#include "tetfront/spatial/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tetfront {
namespace {

constexpr int kBits = 21;

// Skilling, "Programming the Hilbert curve" (2004): axes to the transposed Hilbert index.
std::uint64_t hilbert_key(std::uint32_t x[3]) {
  const std::uint32_t m = 1u << (kBits - 1);
  for (std::uint32_t q = m; q > 1; q >>= 1) {
    const std::uint32_t p = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (x[i] & q) {
        x[0] ^= p;
      } else {
        const std::uint32_t t = (x[0] ^ x[i]) & p;
        x[0] ^= t;
        x[i] ^= t;
      }
    }
  }
  for (int i = 1; i < 3; ++i) x[i] ^= x[i - 1];
  std::uint32_t t = 0;
  for (std::uint32_t q = m; q > 1; q >>= 1)
    if (x[2] & q) t ^= q - 1;
  for (int i = 0; i < 3; ++i) x[i] ^= t;
  std::uint64_t key = 0;
  for (int b = kBits - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i) key = (key << 1) | ((x[i] >> b) & 1u);
  return key;
}

void sort_by_key(std::vector<std::uint32_t>::iterator first, std::vector<std::uint32_t>::iterator last,
                 const std::vector<std::uint64_t>& keys) {
  std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
}

std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<std::uint64_t> hilbert_keys(std::span<const Point3> points) {
  std::vector<std::uint64_t> keys(points.size());
  if (points.empty()) return keys;
  Point3 lo = points[0], hi = points[0];
  for (const Point3& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double scale = extent > 0 ? ((1u << kBits) - 1) / extent : 0;
  auto q = [&](double v, double l) {
    const double s = std::floor((v - l) * scale);
    return static_cast<std::uint32_t>(std::clamp(s, 0.0, double((1u << kBits) - 1)));
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint32_t x[3] = {q(points[i].x, lo.x), q(points[i].y, lo.y), q(points[i].z, lo.z)};
    keys[i] = hilbert_key(x);
  }
  return keys;
}

std::vector<std::uint32_t> hilbert_order(std::span<const Point3> points) {
  const auto keys = hilbert_keys(points);
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  sort_by_key(order.begin(), order.end(), keys);
  return order;
}

std::vector<std::uint32_t> brio_order(std::span<const Point3> points, std::uint64_t seed,
                                      std::size_t min_round) {
  const auto keys = hilbert_keys(points);
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::uint64_t state = seed;
  for (std::size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[splitmix(state) % i]);
  // Round boundaries from the end: n, n/2, n/4, ... until a round would be small.
  std::vector<std::size_t> cuts{order.size()};
  while (cuts.back() / 2 >= min_round) cuts.push_back(cuts.back() / 2);
  cuts.push_back(0);
  for (std::size_t r = cuts.size() - 1; r > 0; --r)
    sort_by_key(order.begin() + static_cast<std::ptrdiff_t>(cuts[r]),
                order.begin() + static_cast<std::ptrdiff_t>(cuts[r - 1]), keys);
  return order;
}

}  // namespace tetfront
