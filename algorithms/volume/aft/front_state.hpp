// The advancing front's state: the live faces with their heap, octree and lookup by vertices.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tetfront/kernel/types.hpp"
#include "vertex_faces.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/spatial/face_octree.hpp"

namespace tetfront::aft {

/// The squared distance of two points.
inline double dist2(const Point3& a, const Point3& b) {
  const double x = a.x - b.x, y = a.y - b.y, z = a.z - b.z;
  return x * x + y * y + z * z;
}

/// Half the length of the cross product of a face's edges.
inline double face_area(const std::vector<Point3>& points, const std::array<std::uint32_t, 3>& v) {
  const Point3 &a = points[v[0]], &b = points[v[1]], &c = points[v[2]];
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double wx = c.x - a.x, wy = c.y - a.y, wz = c.z - a.z;
  const double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
  return 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
}

/// The mean of a face's vertices.
inline Point3 face_centre(const std::vector<Point3>& points, const std::array<std::uint32_t, 3>& v) {
  const Point3 &a = points[v[0]], &b = points[v[1]], &c = points[v[2]];
  return {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
}

struct alignas(32) FaceRec {
  // 32 bytes, two to a cache line (at 40 two records in five straddled lines): what the scans
  // of the faces around a vertex and the heap read. The face's area, centre and radius are
  // computed from its vertices where needed (face_geometry), not kept; its label is in
  // FrontState's own array, and whether it is alive or visited in its state bytes.
  std::array<std::uint32_t, 3> v;
  std::uint32_t generation = 0;  ///< bumped when the slot is reused (stale heap entries)
  double h = 0;  ///< the size field at the face (set by the method)
  /// The face's quality thresholds are the round's times this (set by the method): below 1 on
  /// faces whose own shape caps the quality of every tet on them (needles of the input).
  double scale = 1;
};
static_assert(sizeof(FaceRec) == 32);

/// A face's area, centre (the vertices' mean) and radius (the largest distance from it to a
/// vertex), always by the same arithmetic, so the same bits wherever they are computed.
struct FaceGeometry {
  double area = 0;
  Point3 centre{};
  double radius = 0;
};
inline FaceGeometry face_geometry(const std::vector<Point3>& points,
                                  const std::array<std::uint32_t, 3>& v) {
  FaceGeometry g;
  g.area = face_area(points, v);
  g.centre = face_centre(points, v);
  for (std::uint32_t x : v) {
    const Point3& p = points[x];
    const double dx = p.x - g.centre.x, dy = p.y - g.centre.y, dz = p.z - g.centre.z;
    g.radius = std::max(g.radius, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return g;
}

/// (a, b, c) is a cyclic rotation of f, i.e. the same oriented face.
inline bool same_orientation(const std::array<std::uint32_t, 3>& f, std::uint32_t a,
                             std::uint32_t b, std::uint32_t c) {
  return (f[0] == a && f[1] == b && f[2] == c) || (f[0] == b && f[1] == c && f[2] == a) ||
         (f[0] == c && f[1] == a && f[2] == b);
}

class FrontState {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  /// area_class > 1: the heap orders faces by classes of areas within that factor and, within
  /// a class, along a Morton curve (see key()); otherwise strictly by area.
  FrontState(std::vector<Point3>& points, const Point3& lo, double H, double area_class)
      : points_(points), octree_(lo, H, 24, 2), lo_(lo), H_(H), area_class_(area_class) {}

  /// Room for the input: its points and faces (the front then grows with few reallocations).
  void reserve(std::size_t points, std::size_t faces) {
    faces_.reserve(faces);
    labels_.reserve(faces);
    state_.reserve(faces);
    vertex_faces_.reserve(points + points / 2);
    vertex_faces_.resize(points);
    heap_.reserve(faces);
  }

  std::uint32_t add(std::array<std::uint32_t, 3> v, int label) {
    std::uint32_t id = static_cast<std::uint32_t>(faces_.size());
    FaceRec f;
    f.v = v;
    const FaceGeometry geo = face_geometry(points_, v);
    // Dead slots are reused (most recently freed first), so the records of the live front stay
    // few and near each other in memory.
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
      f.generation = faces_[id].generation + 1;
      faces_[id] = f;
      labels_[id] = label;
      state_[id] = kAlive;
    } else {
      faces_.push_back(f);
      labels_.push_back(label);
      state_.push_back(kAlive);
    }
    octree_.insert(id, geo.centre, geo.radius, v);
    for (std::uint32_t x : v) {
      vertex_faces_.push(x, id);
    }
    heap_.push({key(geo), id, f.generation});
    max_alive_ = std::max(max_alive_, ++alive_);
    return id;
  }

  void remove(std::uint32_t id) {
    FaceRec& f = faces_[id];
    state_[id] = 0;
    octree_.remove(id);
    for (std::uint32_t x : f.v) vertex_faces_.erase(x, id);
    free_.push_back(id);
    --alive_;
  }

  /// The live face on the vertex set {a, b, c}, whatever its orientation, or kNone. It is
  /// looked for among the faces at whichever of the three vertices has the fewest (a front
  /// holds at most one face per vertex set). Those lists and records are mostly in cache
  /// already where the AFT asks, where a hash table of all the front's faces was a cache miss
  /// per look-up (on cube_u_m53 a quarter of the method's L2 misses in callgrind's model).
  std::uint32_t find(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    if (a == b || b == c || a == c) return kNone;
    std::uint32_t x = a, y = b, z = c;
    std::uint32_t n = vertex_faces_.count(a);
    if (const std::uint32_t nb = vertex_faces_.count(b); nb < n) x = b, y = c, z = a, n = nb;
    if (const std::uint32_t nc = vertex_faces_.count(c); nc < n) x = c, y = a, z = b, n = nc;
    if (n == 0) return kNone;
    for (std::uint32_t g : vertex_faces_.at(x)) {
      const auto& v = faces_[g].v;
      if ((v[0] == y || v[1] == y || v[2] == y) && (v[0] == z || v[1] == z || v[2] == z)) return g;
    }
    return kNone;
  }

  /// The smallest live, unvisited face, or kNone.
  std::uint32_t pop_smallest() {
    while (!heap_.empty()) {
      const HeapItem top = heap_.top();
      heap_.pop();
      if (state_[top.id] == kAlive && faces_[top.id].generation == top.generation) return top.id;
    }
    return kNone;
  }
  /// A new round: clear the visited marks and rebuild the heap from the live faces.
  void new_round() {
    heap_.clear();
    for_each_live([&](std::uint32_t id) {
      state_[id] = kAlive;
      heap_.push({key(face_geometry(points_, faces_[id].v)), id, faces_[id].generation});
    });
  }

  int label(std::uint32_t id) const { return labels_[id]; }
  /// Marks a live face as tried without success in this round (new_round() clears the marks).
  void set_visited(std::uint32_t id) { state_[id] = kAlive | kVisited; }
  FaceRec& face(std::uint32_t id) { return faces_[id]; }
  const FaceRec& face(std::uint32_t id) const { return faces_[id]; }
  std::size_t alive() const { return alive_; }
  std::size_t max_alive() const { return max_alive_; }  ///< the largest the front has been
  /// Calls visit(id) for every live face, in id order. It reads a byte per slot, not the
  /// records: the slots are the largest the front has been, the live faces at a repair a few.
  template <class Visit>
  void for_each_live(Visit&& visit) const {
    for (std::uint32_t id = 0; id < state_.size(); ++id)
      if (state_[id] & kAlive) visit(id);
  }
  /// A hash of the live front by its faces' coordinates, independent of vertex and face ids
  /// (a repair gives new points new ids) and of the order of the faces (summed).
  std::uint64_t fingerprint() const {
    auto mix = [](std::uint64_t x) {  // splitmix64's finaliser
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
      return x ^ (x >> 31);
    };
    auto less = [](const Point3& p, const Point3& q) {
      return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : p.z < q.z;
    };
    std::uint64_t sum = 0;
    for_each_live([&](std::uint32_t g) {
      const auto& v = faces_[g].v;
      int first = 0;  // the rotation that starts at the smallest point keeps the orientation
      for (int i = 1; i < 3; ++i)
        if (less(points_[v[i]], points_[v[first]])) first = i;
      std::uint64_t h = 0x9e3779b97f4a7c15ull;
      for (int k = 0; k < 3; ++k) {
        const Point3& p = points_[v[(first + k) % 3]];
        for (double c : {p.x, p.y, p.z}) h = mix(h ^ std::bit_cast<std::uint64_t>(c));
      }
      sum += h;
    });
    return sum;
  }

  std::span<const std::uint32_t> faces_at(std::uint32_t v) const { return vertex_faces_.at(v); }
  bool on_front(std::uint32_t v) const { return !vertex_faces_.empty(v); }
  const FaceOctree& octree() const { return octree_; }

 private:
  /// The heap's order: by area, or (area_class > 1) by classes of areas within a factor
  /// area_class and, within a class, along a Morton curve of the centres. Nearly the paper's
  /// smallest-first order, but consecutive steps stay near each other: on large fronts the
  /// octree's memory is then mostly in cache (query time halved on cube_u_m107).
  double key(const FaceGeometry& f) const {
    if (!(area_class_ > 1)) return f.area;
    const double c = std::floor(std::log(f.area) / std::log(area_class_));
    const double u[3] = {(f.centre.x - lo_.x) / H_, (f.centre.y - lo_.y) / H_, (f.centre.z - lo_.z) / H_};
    std::uint64_t m = 0;
    std::uint32_t q[3];
    for (int d = 0; d < 3; ++d) q[d] = static_cast<std::uint32_t>(std::clamp(u[d], 0.0, 1.0) * 1023.0);
    for (int b = 9; b >= 0; --b)
      for (int d = 0; d < 3; ++d) m = (m << 1) | ((q[d] >> b) & 1u);
    return c * 1073741824.0 + double(m);  // 2^30 Morton codes per class
  }
  struct HeapItem {
    double key;
    std::uint32_t id, generation;
    bool operator>(const HeapItem& o) const { return key != o.key ? key > o.key : id > o.id; }
  };
  /// A min-heap with four children per entry, the four in one cache line: a sift-down reads one
  /// line per level and has half the levels of a binary heap (on cube_u_m107 the heap holds
  /// some 10^5 entries, and its lower levels are cache misses). Entries are ordered by (key, id),
  /// and only a stale entry can tie with another, so the live faces come out in the same order
  /// from any correct heap.
  class QuadHeap {
   public:
    void reserve(std::size_t n) { lines_.reserve((n + kPad) / 4 + 1); }
    void clear() {
      lines_.clear();
      size_ = 0;
    }
    bool empty() const { return size_ == 0; }
    const HeapItem& top() const { return at(0); }
    void push(const HeapItem& x) {
      std::size_t i = size_++;
      if ((i + kPad) / 4 >= lines_.size()) lines_.emplace_back();
      while (i > 0) {
        const std::size_t parent = (i - 1) / 4;
        if (!(at(parent) > x)) break;
        at(i) = at(parent);
        i = parent;
      }
      at(i) = x;
    }
    void pop() {
      const HeapItem x = at(--size_);
      if (size_ == 0) return;
      std::size_t i = 0;
      for (;;) {
        const std::size_t first = 4 * i + 1;
        if (first >= size_) break;
        const std::size_t last = std::min(first + 4, size_);
        // The smallest child by a select, not a branch: which child wins is as good as random.
        std::size_t best = first;
        for (std::size_t c = first + 1; c < last; ++c) best = greater(at(best), at(c)) ? c : best;
        if (!(x > at(best))) break;
        at(i) = at(best);
        i = best;
      }
      at(i) = x;
    }

   private:
    /// x > y (HeapItem's order) with both comparisons evaluated, so that it compiles to flags
    /// and a conditional move.
    static bool greater(const HeapItem& x, const HeapItem& y) {
      return (x.key > y.key) | ((x.key == y.key) & (x.id > y.id));
    }
    // Entry i sits at position i + 3, so that the children 4i + 1 .. 4i + 4 of entry i fill
    // the line of positions 4(i + 1) .. 4(i + 1) + 3.
    static constexpr std::size_t kPad = 3;
    struct alignas(64) Line {
      HeapItem e[4];
    };
    HeapItem& at(std::size_t i) { return lines_[(i + kPad) / 4].e[(i + kPad) % 4]; }
    const HeapItem& at(std::size_t i) const { return lines_[(i + kPad) / 4].e[(i + kPad) % 4]; }
    std::vector<Line> lines_;
    std::size_t size_ = 0;
  };
  std::vector<Point3>& points_;
  std::vector<FaceRec> faces_;
  static constexpr std::uint8_t kAlive = 1, kVisited = 2;
  std::vector<int> labels_;
  std::vector<std::uint8_t> state_;  ///< kAlive, kVisited: a byte per slot, for the scans
  std::vector<std::uint32_t> free_;  ///< dead face slots
  VertexFaces vertex_faces_;
  QuadHeap heap_;
  FaceOctree octree_;
  Point3 lo_;
  double H_;
  double area_class_;
  std::size_t alive_ = 0, max_alive_ = 0;
};

}  // namespace tetfront::aft
