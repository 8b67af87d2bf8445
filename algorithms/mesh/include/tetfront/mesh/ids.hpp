// Strongly typed, 0-based element ids: a VertexId cannot be passed where a TetId is wanted.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>

namespace tetfront {

template <class Tag>
struct Id {
  std::uint32_t value = std::numeric_limits<std::uint32_t>::max();

  constexpr Id() = default;
  constexpr explicit Id(std::uint32_t v) : value(v) {}
  constexpr explicit Id(std::size_t v) : value(static_cast<std::uint32_t>(v)) {}
  constexpr explicit Id(int v) : value(static_cast<std::uint32_t>(v)) {}
  constexpr bool valid() const { return value != std::numeric_limits<std::uint32_t>::max(); }
  constexpr std::size_t index() const { return value; }
  friend constexpr auto operator<=>(Id, Id) = default;
  friend std::ostream& operator<<(std::ostream& os, Id id) { return os << id.value; }
};

struct VertexTag;
struct TetTag;
struct FaceTag;
using VertexId = Id<VertexTag>;
using TetId = Id<TetTag>;
using FaceId = Id<FaceTag>;

}  // namespace tetfront

template <class Tag>
struct std::hash<tetfront::Id<Tag>> {
  std::size_t operator()(tetfront::Id<Tag> id) const noexcept { return id.value; }
};
