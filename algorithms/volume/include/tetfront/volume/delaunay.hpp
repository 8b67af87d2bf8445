// The Delaunay tetrahedralization of a point set (the first step of the paper's Section 3).
//
// Delaunay3 is incremental Bowyer-Watson insertion on the kernel's exact predicates: the point is
// located by a visibility walk (exact orient3d, the first face tried chosen at random so that the
// walk cannot cycle), the cells whose circumsphere contains it are found by a search from that
// cell (exact insphere with symbolic perturbation, so cospherical points get one consistent
// answer and the result is the unique Delaunay triangulation of the perturbed points), and the
// cavity is re-tetrahedralized as the cone from the new point.
//
// The convex hull is closed by cells on an infinite vertex (kInfinite), so every cell has four
// neighbours. Every cell is positively oriented, an infinite one once kInfinite is read as a
// point outside the hull beyond its finite face. A point conflicts with an infinite cell when it
// lies strictly outside that face, or in its plane and in conflict with the finite cell behind it.
//
// Points are inserted in BRIO order (spatial_sort.hpp) by the constructor; points equal to an
// earlier one are merged (input_vertex() says into which). Fewer than four affinely independent
// points: std::invalid_argument.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "tetfront/kernel/types.hpp"
#include "tetfront/mesh/ids.hpp"

namespace tetfront {

class Delaunay3 {
 public:
  static constexpr std::uint32_t kInfinite = 0xffffffffu;
  static constexpr std::uint32_t kNone = 0xffffffffu;

  struct Cell {
    std::array<std::uint32_t, 4> v;    ///< vertices; face i is the one opposite v[i]
    std::array<std::uint32_t, 4> adj;  ///< (neighbour cell << 2) | its face index; kNone if dead
  };

  struct Stats {
    std::uint64_t inserted = 0, duplicates = 0, walk_steps = 0, conflict_cells = 0;
  };

  Delaunay3() = default;
  /// The triangulation of `points`, inserted in BRIO order (or in the given order).
  explicit Delaunay3(std::span<const Point3> points, bool spatial_order = true);

  /// Inserts one point; returns its vertex (an existing one when equal to it). Needs the
  /// triangulation to be started (four affinely independent points). `hint`: a cell to walk from.
  std::uint32_t insert(const Point3& p, std::uint32_t hint = kNone);

  /// Decides whether a cell may be replaced by a new point (be in its cavity).
  using CellFilter = std::function<bool(std::uint32_t cell)>;
  /// Inserts p unless `allowed` refuses a cell of its cavity (asked as the cavity grows, from
  /// the located cell on, so that a refusal ends the search) or p equals a vertex; kNone then,
  /// and the triangulation is unchanged.
  std::uint32_t insert_if(const Point3& p, const CellFilter& allowed, std::uint32_t hint = kNone);
  /// The cells the last insertion made.
  const std::vector<std::uint32_t>& new_cells() const { return made_; }

  const std::vector<Point3>& points() const { return points_; }
  const std::vector<Cell>& cells() const { return cells_; }
  bool alive(std::uint32_t c) const { return cells_[c].adj[0] != kNone; }
  bool finite(std::uint32_t c) const;
  /// For each input point of the constructor, the vertex it became.
  const std::vector<std::uint32_t>& input_vertex() const { return input_vertex_; }
  const Stats& stats() const { return stats_; }

  /// The live finite cells, positively oriented, in cell order.
  std::vector<std::array<VertexId, 4>> finite_tets() const;
  std::size_t n_finite_cells() const;

  /// A cell whose closure contains p (finite), or an infinite cell whose face p sees strictly.
  std::uint32_t locate(const Point3& p, std::uint32_t hint = kNone) const;

 private:
  void start(std::span<const Point3> pts, std::span<const std::uint32_t> order);
  /// Inserts points_[idx]; returns idx, or the vertex equal to it (idx then stays unused).
  std::uint32_t insert_vertex(std::uint32_t idx, std::uint32_t hint, const CellFilter* allowed = nullptr);
  bool conflict(std::uint32_t c, const Point3& p) const;
  std::uint32_t new_cell();

  std::vector<Point3> points_;
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> free_;
  std::vector<std::uint32_t> input_vertex_;
  std::uint32_t last_ = kNone;  ///< the last cell made, where the next walk starts
  mutable std::uint64_t rng_ = 0x853c49e6748fea9bull;
  mutable Stats stats_;

  // Scratch of insert(), kept to avoid reallocation.
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> stack_, cavity_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary_;  // (cell, face)
  std::vector<Cell> fresh_;
  std::vector<std::uint32_t> made_;
  struct EdgeSlot {
    std::uint64_t key;
    std::uint32_t link, gen;
  };
  std::vector<EdgeSlot> edges_;
  std::uint32_t edge_gen_ = 0;
};

/// CGAL's Delaunay_triangulation_3 on the same points, as the reference (positively oriented
/// finite cells, vertices numbered as the input; equal points merged into the first).
std::vector<std::array<VertexId, 4>> delaunay_cgal(std::span<const Point3> points);

}  // namespace tetfront
