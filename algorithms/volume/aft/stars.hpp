// The AFT's stars: a small piece of a stuck front closed by cones from one point, one of the
// piece's vertices or a new point placed for the best worst quality. This is the choice of that
// point; the exact checks of its cones against the front, and the tets, are the Aft class's.
// Internal to algorithms/volume/aft/.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "front_state.hpp"
#include "tetfront/kernel/types.hpp"

namespace tetfront::aft {

/// The live front's connected pieces (faces sharing a vertex), each in face order; `points` is
/// the number of points (vertex ids are below it).
std::vector<std::vector<std::uint32_t>> front_components(const FrontState& front, std::size_t points);

struct StarApex {
  std::uint32_t apex;  ///< a vertex of the piece, or points.size() for the new point
  Point3 p;            ///< its position
  bool is_new;
};

/// The apex for closing the piece `comp` (face ids of `front`) as a star: the vertex whose cones
/// over the faces not on it have the best worst quality (each relative to its face's scale), or
/// a new point found by a pattern search from the centroid of the piece's vertices when its worst
/// cone times new_point_weight is better. None when the worst cone is below `floor`, or when the
/// new point comes nearer than rho / 2 to a vertex of the piece (the finiteness rule at half the
/// distance: a star closes its piece with one point, and pieces like the Schoenhardt prism have
/// their only good points nearer than rho).
std::optional<StarApex> star_apex(const FrontState& front, const std::vector<Point3>& points,
                                  const std::vector<std::uint32_t>& comp, double floor, double rho,
                                  double new_point_weight);

}  // namespace tetfront::aft
