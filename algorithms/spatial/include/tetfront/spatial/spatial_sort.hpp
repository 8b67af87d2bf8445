// Spatial orders for incremental insertion: a Hilbert curve sort and the biased randomized
// insertion order (BRIO) of Amenta, Choi and Rote.
//
// hilbert_order quantises the points to 21 bits per axis in their bounding box and sorts them by
// their index on the 3D Hilbert curve (Skilling's transpose form), ties broken by input index, so
// the order is deterministic. brio_order shuffles the points (a fixed-seed Fisher-Yates, the same
// on every platform), cuts the shuffled sequence into rounds whose sizes double (the last round
// holds half of the points, the one before a quarter, ...), and Hilbert-sorts each round: random
// enough for the expected-case bounds of randomized insertion, local enough for short walks.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tetfront/kernel/types.hpp"

namespace tetfront {

/// The position of each point on the Hilbert curve through their bounding box (63-bit keys).
std::vector<std::uint64_t> hilbert_keys(std::span<const Point3> points);

/// Indices of the points sorted along the Hilbert curve.
std::vector<std::uint32_t> hilbert_order(std::span<const Point3> points);

/// Indices of the points in biased randomized insertion order; rounds of fewer than
/// `min_round` points are merged into one.
std::vector<std::uint32_t> brio_order(std::span<const Point3> points, std::uint64_t seed = 0,
                                      std::size_t min_round = 64);

}  // namespace tetfront
