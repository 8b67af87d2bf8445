// The face octree of the paper's Section 2.2. A face with centre c and radius R (largest distance
// from c to its vertices) is kept in the node at the smallest level n with R <= 2^-n H whose cell
// contains c. A query for a ball (x, r) returns every face whose own ball meets it,
// |c - x| <= r + R (and perhaps some a rounding error beyond: the test is in single precision),
// visiting only the nodes whose cell, grown by its level's radius bound, meets the query ball:
// O(log N + K).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront {

class FaceOctree {
 public:
  /// The cube [lo, lo + H]^3 must contain every face centre; levels stop at max_level. With
  /// coarser = c > 0 a face is kept c levels above its own (still R <= 2^-n H there): fewer,
  /// fuller nodes, which on large fronts costs fewer cache misses per query than it adds tests
  /// (measured in the AFT: 30-40% less query time with c = 1 at 32k and 132k faces; with the
  /// children pruned by the radius bound 2^-c of their size, c = 2 is 6-7% faster per tet
  /// than c = 1 on cube_u_m53 and m107, c = 3 slower again).
  FaceOctree(const Point3& lo, double H, int max_level = 24, int coarser = 0);

  /// `vertices` is carried along and handed back by collect (so that a caller need not look
  /// the face up again: on large fronts that look-up is a cache miss per face).
  void insert(std::uint32_t face, const Point3& centre, double radius,
              const std::array<std::uint32_t, 3>& vertices = {});
  void remove(std::uint32_t face);
  bool contains(std::uint32_t face) const {
    return face < where_.size() && where_[face].node != kNone;
  }
  std::size_t size() const { return size_; }

  /// A face found by collect(): its ball in single precision, relative to origin() (centre
  /// rounded to nearest, radius rounded up from R (1 + 2^-20)), and the vertices next to the id.
  /// 32 bytes: a query copies two thirds of the memory a double ball would take.
  struct Item {
    float x, y, z, radius;
    std::uint32_t face;
    std::array<std::uint32_t, 3> v;
    /// The centre relative to origin(), in double precision.
    Point3 centre() const { return {x, y, z}; }
  };

  /// The faces a collect() found: items[0, size). The vector only grows, so that a query does
  /// not first initialise the memory it then writes.
  struct Hits {
    std::vector<Item> items;
    std::size_t size = 0;
    const Item* begin() const { return items.data(); }
    const Item* end() const { return items.data() + size; }
    void clear() { size = 0; }
  };
  /// Appends to `out` every face other than `except` whose ball meets the ball (x, r),
  /// |centre - x| <= r + radius, and possibly faces a little beyond: with M the largest of r
  /// and the absolute coordinates, relative to origin(), of x and of every centre and radius
  /// ever inserted, a face returned has |centre - x| <= (r + radius)(1 + 2^-18) + 2^-18 M, as
  /// long as M is in [1e-12, 1e15]; outside that range every face of a node visited is returned.
  /// A caller that needs the exact set tests the faces itself; the AFT needs no more than a
  /// superset (its candidates are filtered by distance, its conflicts decided exactly). Node by
  /// node depth first, children in index order, a node's faces in slot order. The scans take
  /// no branch on a face's outcome (on cube_u_m26 a visitor's branch per face mispredicted
  /// some 150 times per tet).
  void collect(const Point3& x, double r, std::uint32_t except, Hits& out) const {
    collect_node(0, lo_, H_, x, r, prefilter(x, r), except, out);
  }
  /// Calls visit(face) for every face collect() returns, in its order.
  template <class Visit>
  void query(const Point3& x, double r, Visit&& visit) const {
    Hits hits;
    collect(x, r, kNone, hits);
    for (const Item& e : hits) visit(e.face);
  }

  /// The root cell's centre: Item centres are relative to it.
  const Point3& origin() const { return origin_; }
  /// A bound on the distance from an Item's centre() to the face's centre relative to origin()
  /// (the rounding to single precision), or infinity when the coordinates are out of the range
  /// where single precision keeps its relative accuracy.
  double slack() const {
    return max_abs_ == 0 ? 0 : max_abs_ >= 1e-30 && max_abs_ <= 1e30 ? std::ldexp(max_abs_, -22) : INFINITY;
  }

  /// The level of a face of radius R (exposed for tests).
  int level_of(double radius) const;

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  /// Four faces' balls in single precision, one cache line: the prefilter of a node's scan.
  /// Centres are rounded to nearest, radii up; an empty lane has NaN centres and fails.
  using F4 = float __attribute__((vector_size(16)));
  using I4 = int __attribute__((vector_size(16)));
  struct alignas(64) Lanes {
    F4 x, y, z, r;
  };
  /// A face's id and vertices, as a node keeps them beside its lanes.
  struct Ids {
    std::uint32_t face;
    std::array<std::uint32_t, 3> v;
  };
  struct Node {
    std::array<std::uint32_t, 8> child;
    /// Faces in each child's subtree, kept here so that empty or distant children are skipped
    /// without touching their memory.
    std::array<std::uint32_t, 8> below{};
    std::vector<Ids> faces;
    std::vector<Lanes> lanes;  ///< faces[i]'s ball in lanes[i / 4], lane i % 4
    std::uint32_t parent = kNone, index = 0;  ///< this node is nodes_[parent].child[index]
    Node() { child.fill(kNone); }
  };
  struct Entry {
    std::uint32_t node = kNone, slot = 0;
  };

  /// A query's ball in single precision, relative to origin_, with the margin that makes the
  /// lanes' test conservative: every face whose ball meets the query's passes (see prefilter()).
  struct Coarse {
    bool on = false;  ///< false: coordinates too large or too small, every face passes
    float x = 0, y = 0, z = 0, r = 0;
  };
  Coarse prefilter(const Point3& x, double r) const;

  void collect_node(std::uint32_t n, const Point3& lo, double size, const Point3& x, double r,
                    const Coarse& q, std::uint32_t except, Hits& out) const;

  static Lanes empty_lanes();

  Point3 lo_;
  double H_;
  Point3 origin_;  ///< lo_ + H_ / 2: the lanes' coordinates are relative to it
  int max_level_;
  int coarser_;
  double radius_bound_;  ///< 2^-coarser: a face's radius over its node's cell size, at most
  std::vector<Node> nodes_;
  std::vector<Entry> where_;
  std::size_t size_ = 0;
  double max_abs_ = 0;  ///< the largest |coordinate| (relative to origin_) or radius inserted
};

}  // namespace tetfront
