#include "tetfront/spatial/face_octree.hpp"

#include <algorithm>
#include <cmath>

namespace tetfront {

FaceOctree::FaceOctree(const Point3& lo, double H, int max_level, int coarser)
    : lo_(lo), H_(H), max_level_(max_level), coarser_(std::max(0, coarser)),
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
int child_index(const Point3& c, const Point3& lo, double half) {
  // Clamp to the root cell: a centre on or past the boundary goes to the nearest child.
  return (c.x >= lo.x + half ? 1 : 0) | (c.y >= lo.y + half ? 2 : 0) | (c.z >= lo.z + half ? 4 : 0);
}
}  // namespace

std::uint32_t FaceOctree::walk(const Point3& centre, int level, int delta, bool create) {
  std::uint32_t n = 0;
  Point3 lo = lo_;
  double size = H_;
  for (int l = 0; l < level; ++l) {
    const double half = size / 2;
    const int i = child_index(centre, lo, half);
    if (create && nodes_[n].child[i] == kNone) {
      nodes_[n].child[i] = static_cast<std::uint32_t>(nodes_.size());
      nodes_.emplace_back();  // may move the nodes: hold indices only
    }
    nodes_[n].below[i] = static_cast<std::uint32_t>(static_cast<int>(nodes_[n].below[i]) + delta);
    n = nodes_[n].child[i];
    lo = {lo.x + (i & 1 ? half : 0), lo.y + (i & 2 ? half : 0), lo.z + (i & 4 ? half : 0)};
    size = half;
  }
  return n;
}

void FaceOctree::insert(std::uint32_t face, const Point3& centre, double radius,
                        const std::array<std::uint32_t, 3>& vertices) {
  if (face >= where_.size()) where_.resize(face + 1);
  const int level = std::max(0, level_of(radius) - coarser_);
  const std::uint32_t n = walk(centre, level, +1, true);
  Entry& e = where_[face];
  e.node = n;
  e.slot = static_cast<std::uint32_t>(nodes_[n].faces.size());
  e.level = static_cast<std::uint32_t>(level);
  nodes_[n].faces.push_back({centre, radius, face, vertices});
  ++size_;
}

void FaceOctree::remove(std::uint32_t face) {
  Entry& e = where_[face];
  auto& list = nodes_[e.node].faces;
  const Point3 centre = list[e.slot].centre;
  list[e.slot] = list.back();
  where_[list[e.slot].face].slot = e.slot;
  list.pop_back();
  walk(centre, static_cast<int>(e.level), -1, false);
  e.node = kNone;
  --size_;
}

}  // namespace tetfront
