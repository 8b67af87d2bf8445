// The face octree of the paper's Section 2.2. A face with centre c and radius R (largest distance
// from c to its vertices) is kept in the node at the smallest level n with R <= 2^-n H whose cell
// contains c. A query for a ball (x, r) returns every face whose own ball meets it,
// |c - x| <= r + R, visiting only the nodes whose cell, grown by its level's radius bound, meets
// the query ball: O(log N + K).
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

  /// A face as its node keeps it: the ball and the vertices next to the id.
  struct Item {
    Point3 centre;
    double radius;
    std::uint32_t face;
    std::array<std::uint32_t, 3> v;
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
  /// Appends to `out` every face other than `except` with |centre - x| <= r + radius: node by
  /// node depth first, children in index order, a node's faces in slot order. The scans take
  /// no branch on a face's outcome: a face found is written and the count advanced by the
  /// test's result (on cube_u_m26 a visitor's branch per face mispredicted some 150 times per
  /// tet).
  void collect(const Point3& x, double r, std::uint32_t except, Hits& out) const {
    collect_node(0, lo_, H_, x, r, prefilter(x, r), except, out);
  }
  /// Calls visit(face) for every face with |centre - x| <= r + radius, in collect()'s order.
  template <class Visit>
  void query(const Point3& x, double r, Visit&& visit) const {
    Hits hits;
    collect(x, r, kNone, hits);
    for (const Item& e : hits) visit(e.face);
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
  struct Node {
    std::array<std::uint32_t, 8> child;
    /// Faces in each child's subtree, kept here so that empty or distant children are skipped
    /// without touching their memory.
    std::array<std::uint32_t, 8> below{};
    std::vector<Item> faces;
    std::vector<Lanes> lanes;  ///< faces[i]'s ball in lanes[i / 4], lane i % 4
    Node() { child.fill(kNone); }
  };
  struct Entry {
    std::uint32_t node = kNone, slot = 0;
    std::uint32_t level = 0;
  };

  /// A query's ball in single precision for the lanes' test, with the margin that makes it
  /// conservative: every face the exact test passes passes this one (see prefilter()).
  struct Coarse {
    bool on = false;  ///< false: coordinates too large or too small, exact tests only
    float x = 0, y = 0, z = 0, r = 0;
  };
  Coarse prefilter(const Point3& x, double r) const;

  /// The exact test, |centre - x| <= r + radius in double precision.
  static bool meets(const Item& e, const Point3& x, double r) {
    const double ex = e.centre.x - x.x, ey = e.centre.y - x.y, ez = e.centre.z - x.z;
    const double lim = r + e.radius;
    return ex * ex + ey * ey + ez * ez <= lim * lim;
  }

  void collect_node(std::uint32_t n, const Point3& lo, double size, const Point3& x, double r,
                    const Coarse& q, std::uint32_t except, Hits& out) const;

  /// Walks from the root to the cell of `centre` at `level`, adding delta to the face counts on
  /// the way and creating missing nodes when asked; returns that cell's node.
  std::uint32_t walk(const Point3& centre, int level, int delta, bool create);
  static Lanes empty_lanes();
  /// Writes faces[slot]'s ball into its lane, or empties the lane.
  static void set_lane(Node& node, std::size_t slot);
  static void clear_lane(Node& node, std::size_t slot);

  Point3 lo_;
  double H_;
  int max_level_;
  int coarser_;
  double radius_bound_;  ///< 2^-coarser: a face's radius over its node's cell size, at most
  std::vector<Node> nodes_;
  std::vector<Entry> where_;
  std::size_t size_ = 0;
  double max_abs_ = 0;  ///< the largest |coordinate| of any centre inserted (the lanes' margin)
};

}  // namespace tetfront
