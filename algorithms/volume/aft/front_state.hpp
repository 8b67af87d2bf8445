// The advancing front's state: the live faces with their heap, octree and lookup by vertices.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <vector>

#include "tetfront/kernel/types.hpp"
#include "face_table.hpp"
#include "tetfront/mesh/face_key.hpp"
#include "tetfront/spatial/face_octree.hpp"

namespace tetfront::aft {

struct FaceRec {
  std::array<std::uint32_t, 3> v;
  int label;
  bool alive = true;
  bool original = false;  ///< an input face: when it leaves the front it is mesh boundary
  bool visited = false;
  double area = 0;
  Point3 centre{};
  double radius = 0;
  double h = 0;  ///< the size field at the face (set by the method)
  /// The face's quality thresholds are the round's times this (set by the method): below 1 on
  /// faces whose own shape caps the quality of every tet on them (needles of the input).
  double scale = 1;
  std::uint32_t generation = 0;  ///< bumped when the slot is reused (stale heap entries)
};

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
    by_vertices_.reserve(faces);
    vertex_faces_.reserve(points + points / 2);
    vertex_faces_.resize(points);
    std::vector<HeapItem> room;
    room.reserve(faces);
    heap_ = decltype(heap_)(std::greater<HeapItem>(), std::move(room));
  }

  std::uint32_t add(std::array<std::uint32_t, 3> v, int label, bool original) {
    std::uint32_t id = static_cast<std::uint32_t>(faces_.size());
    FaceRec f;
    f.v = v;
    f.label = label;
    f.original = original;
    const Point3 &a = points_[v[0]], &b = points_[v[1]], &c = points_[v[2]];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const double wx = c.x - a.x, wy = c.y - a.y, wz = c.z - a.z;
    const double nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    f.area = 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
    f.centre = {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    for (const Point3* p : {&a, &b, &c}) {
      const double dx = p->x - f.centre.x, dy = p->y - f.centre.y, dz = p->z - f.centre.z;
      f.radius = std::max(f.radius, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    // Dead slots are reused (most recently freed first), so the records of the live front stay
    // few and near each other in memory.
    if (!free_.empty()) {
      id = free_.back();
      free_.pop_back();
      f.generation = faces_[id].generation + 1;
      faces_[id] = f;
    } else {
      faces_.push_back(f);
    }
    by_vertices_.set(face_key(v), id);
    octree_.insert(id, f.centre, f.radius, v);
    for (std::uint32_t x : v) {
      if (x >= vertex_faces_.size()) vertex_faces_.resize(x + 1);
      vertex_faces_[x].push_back(id);
    }
    heap_.push({key(f), id, f.generation});
    max_alive_ = std::max(max_alive_, ++alive_);
    return id;
  }

  void remove(std::uint32_t id) {
    FaceRec& f = faces_[id];
    f.alive = false;
    by_vertices_.erase(face_key(f.v));
    octree_.remove(id);
    for (std::uint32_t x : f.v) {
      auto& list = vertex_faces_[x];
      list.erase(std::find(list.begin(), list.end(), id));
    }
    free_.push_back(id);
    --alive_;
  }

  /// The live face on the vertex set {a, b, c}, whatever its orientation, or kNone.
  std::uint32_t find(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return by_vertices_.get(face_key({a, b, c}));
  }

  /// The smallest live, unvisited face, or kNone.
  std::uint32_t pop_smallest() {
    while (!heap_.empty()) {
      const HeapItem top = heap_.top();
      heap_.pop();
      const FaceRec& f = faces_[top.id];
      if (f.alive && f.generation == top.generation && !f.visited) return top.id;
    }
    return kNone;
  }
  /// A new round: clear the visited marks and rebuild the heap from the live faces.
  void new_round() {
    heap_ = {};
    for (std::uint32_t id = 0; id < faces_.size(); ++id)
      if (faces_[id].alive) {
        faces_[id].visited = false;
        heap_.push({key(faces_[id]), id, faces_[id].generation});
      }
  }

  FaceRec& face(std::uint32_t id) { return faces_[id]; }
  const FaceRec& face(std::uint32_t id) const { return faces_[id]; }
  std::size_t alive() const { return alive_; }
  std::size_t max_alive() const { return max_alive_; }  ///< the largest the front has been
  std::size_t face_count() const { return faces_.size(); }
  const std::vector<std::uint32_t>& faces_at(std::uint32_t v) const { return vertex_faces_[v]; }
  bool on_front(std::uint32_t v) const { return v < vertex_faces_.size() && !vertex_faces_[v].empty(); }
  const FaceOctree& octree() const { return octree_; }

 private:
  /// The heap's order: by area, or (area_class > 1) by classes of areas within a factor
  /// area_class and, within a class, along a Morton curve of the centres. Nearly the paper's
  /// smallest-first order, but consecutive steps stay near each other: on large fronts the
  /// octree's memory is then mostly in cache (query time halved on cube_u_m107).
  double key(const FaceRec& f) const {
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
  std::vector<Point3>& points_;
  std::vector<FaceRec> faces_;
  FaceTable by_vertices_;
  std::vector<std::uint32_t> free_;  ///< dead face slots
  std::vector<std::vector<std::uint32_t>> vertex_faces_;
  std::priority_queue<HeapItem, std::vector<HeapItem>, std::greater<HeapItem>> heap_;
  FaceOctree octree_;
  Point3 lo_;
  double H_;
  double area_class_;
  std::size_t alive_ = 0, max_alive_ = 0;
};

}  // namespace tetfront::aft
