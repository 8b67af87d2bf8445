// Counters of which layer of a predicate decided its sign (filter, adaptive, expansion, GMP,
// perturbation).
//
// The counters are thread-local and never synchronised: each thread counts its own calls, and
// predicate_stats() reads the calling thread's counters. Reset before, read after a measured run.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace tetfront {

enum class PredicateKind : int { Orient2d = 0, Orient3d, Incircle, Insphere, InsphereSos, Count };
// Adaptive: the determinant evaluated exactly from the rounded coordinate differences, decided
// by a tight error bound (or exactly when no difference was rounded); orient3d and insphere.
// Uncertain: the failsafe policy's calls the filter could not decide (their sign is taken as
// any of -, 0, +; see intersection.hpp); the exact predicates never count it.
enum class Layer : int { Filter = 0, Adaptive, Expansion, Gmp, Perturbation, Uncertain, Count };

constexpr std::string_view name(PredicateKind k) {
  constexpr std::array<std::string_view, 5> names{"orient2d", "orient3d", "incircle", "insphere",
                                                  "insphere_sos"};
  return names[static_cast<int>(k)];
}
constexpr std::string_view name(Layer l) {
  constexpr std::array<std::string_view, 6> names{"filter",       "adaptive", "expansion", "gmp",
                                                  "perturbation", "uncertain"};
  return names[static_cast<int>(l)];
}

struct PredicateStats {
  static constexpr int kKinds = static_cast<int>(PredicateKind::Count);
  static constexpr int kLayers = static_cast<int>(Layer::Count);
  std::uint64_t decided[kKinds][kLayers] = {};

  std::uint64_t& at(PredicateKind k, Layer l) {
    return decided[static_cast<int>(k)][static_cast<int>(l)];
  }
  std::uint64_t at(PredicateKind k, Layer l) const {
    return decided[static_cast<int>(k)][static_cast<int>(l)];
  }
  std::uint64_t calls(PredicateKind k) const {
    std::uint64_t n = 0;
    for (int l = 0; l < kLayers; ++l) n += decided[static_cast<int>(k)][l];
    return n;
  }
  /// Share of calls of kind k that needed more than the floating-point filter.
  double fallback_rate(PredicateKind k) const {
    const auto n = calls(k);
    return n == 0 ? 0.0 : 1.0 - static_cast<double>(at(k, Layer::Filter)) / static_cast<double>(n);
  }
};

namespace detail {
inline thread_local PredicateStats tls_predicate_stats;
inline void count(PredicateKind k, Layer l) { ++tls_predicate_stats.at(k, l); }
}  // namespace detail

/// The calling thread's counters.
inline const PredicateStats& predicate_stats() { return detail::tls_predicate_stats; }
inline void reset_predicate_stats() { detail::tls_predicate_stats = PredicateStats{}; }

}  // namespace tetfront
