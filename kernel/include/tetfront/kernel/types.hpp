// Basic geometric value types of the kernel: points on doubles and the Sign of a predicate.
#pragma once

#include <cstdint>
#include <ostream>

namespace tetfront {

/// The sign of a predicate's determinant. Predicates never return a magnitude.
enum class Sign : std::int8_t { Negative = -1, Zero = 0, Positive = 1 };

constexpr Sign operator-(Sign s) { return static_cast<Sign>(-static_cast<int>(s)); }
constexpr Sign operator*(Sign a, Sign b) {
  return static_cast<Sign>(static_cast<int>(a) * static_cast<int>(b));
}
constexpr int to_int(Sign s) { return static_cast<int>(s); }

inline std::ostream& operator<<(std::ostream& os, Sign s) {
  return os << (s == Sign::Positive ? "+" : s == Sign::Negative ? "-" : "0");
}

struct Point2 {
  double x, y;
  friend constexpr bool operator==(const Point2&, const Point2&) = default;
};

struct Point3 {
  double x, y, z;
  friend constexpr bool operator==(const Point3&, const Point3&) = default;
};

/// Lexicographic order on (x, y, z); used as the canonical symbolic-perturbation order.
constexpr bool lex_less(const Point3& a, const Point3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace tetfront
