// The face octree of the paper's Section 2.2. A face with centre c and radius R (largest distance
// from c to its vertices) is kept in the node at the smallest level n with R <= 2^-n H whose cell
// contains c. A query for a ball (x, r) returns every face whose own ball meets it,
// |c - x| <= r + R, visiting only the nodes whose cell, grown by its level's radius bound, meets
// the query ball: O(log N + K).
#pragma once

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

  /// `vertices` is carried along and handed back by query_items (so that a caller need not look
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

  /// Calls visit(face) for every face with |centre - x| <= r + radius.
  template <class Visit>
  void query(const Point3& x, double r, Visit&& visit) const {
    query_items(x, r, [&](const Item& e) { visit(e.face); });
  }
  /// Calls visit(item) for every face with |centre - x| <= r + radius.
  template <class Visit>
  void query_items(const Point3& x, double r, Visit&& visit) const {
    query_node(0, lo_, H_, x, r, visit);  // the root's own faces are tested one by one
  }

  /// The level of a face of radius R (exposed for tests).
  int level_of(double radius) const;

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  struct Node {
    std::array<std::uint32_t, 8> child;
    /// Faces in each child's subtree, kept here so that empty or distant children are skipped
    /// without touching their memory.
    std::array<std::uint32_t, 8> below{};
    std::vector<Item> faces;
    Node() { child.fill(kNone); }
  };
  struct Entry {
    std::uint32_t node = kNone, slot = 0;
    std::uint32_t level = 0;
  };

  /// Distance from v to the interval [lo, lo + size] (plain comparisons: std::fmax is a call).
  static double gap(double lo, double size, double v) {
    return v < lo ? lo - v : (v > lo + size ? v - (lo + size) : 0.0);
  }

  template <class Visit>
  void query_node(std::uint32_t n, const Point3& lo, double size, const Point3& x, double r,
                  Visit& visit) const {
    const Node& node = nodes_[n];
    for (const Item& e : node.faces) {
      const double ex = e.centre.x - x.x, ey = e.centre.y - x.y, ez = e.centre.z - x.z;
      const double lim = r + e.radius;
      if (ex * ex + ey * ey + ez * ez <= lim * lim) visit(e);
    }
    // Faces below a child have centres in its cell and radius <= its size times 2^-coarser
    // (a face sits `coarser` levels above its own). The children to visit are found first and
    // their memory prefetched, so that the cache misses of a large tree overlap instead of
    // following one another.
    const double half = size / 2;
    const double reach = r + half * radius_bound_;
    int visit_list[8], count = 0;
    for (int i = 0; i < 8; ++i) {
      if (node.below[i] == 0) continue;
      const double cx = lo.x + (i & 1 ? half : 0), cy = lo.y + (i & 2 ? half : 0),
                   cz = lo.z + (i & 4 ? half : 0);
      const double dx = gap(cx, half, x.x), dy = gap(cy, half, x.y), dz = gap(cz, half, x.z);
      if (dx * dx + dy * dy + dz * dz > reach * reach) continue;
      visit_list[count++] = i;
      __builtin_prefetch(&nodes_[node.child[i]]);
    }
    for (int k = 0; k < count; ++k) {
      const Node& c = nodes_[node.child[visit_list[k]]];
      if (!c.faces.empty()) __builtin_prefetch(c.faces.data());
    }
    for (int k = 0; k < count; ++k) {
      const int i = visit_list[k];
      const Point3 clo{lo.x + (i & 1 ? half : 0), lo.y + (i & 2 ? half : 0),
                       lo.z + (i & 4 ? half : 0)};
      query_node(node.child[i], clo, half, x, r, visit);
    }
  }

  /// Walks from the root to the cell of `centre` at `level`, adding delta to the face counts on
  /// the way and creating missing nodes when asked; returns that cell's node.
  std::uint32_t walk(const Point3& centre, int level, int delta, bool create);

  Point3 lo_;
  double H_;
  int max_level_;
  int coarser_;
  double radius_bound_;  ///< 2^-coarser: a face's radius over its node's cell size, at most
  std::vector<Node> nodes_;
  std::vector<Entry> where_;
  std::size_t size_ = 0;
};

}  // namespace tetfront
