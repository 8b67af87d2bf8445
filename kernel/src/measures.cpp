#include "tetfront/kernel/measures.hpp"

#include <cmath>

#include "tetfront/kernel/predicates.hpp"

namespace tetfront {
namespace {

struct V3 {
  double x, y, z;
};
V3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 sub(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 scale(const V3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
V3 add(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(const V3& a) { return std::sqrt(dot(a, a)); }

}  // namespace

double quality_exact_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const Sign s = orient3d(a, b, c, d);
  if (s == Sign::Zero) return 0;
  const double q = std::fabs(quality(a, b, c, d));
  return s == Sign::Positive ? q : -q;
}

std::array<double, 6> dihedral_angles(const Point3& a, const Point3& b, const Point3& c,
                                      const Point3& d) {
  const Point3* p[4] = {&a, &b, &c, &d};
  static constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                       {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  std::array<double, 6> out{};
  for (int k = 0; k < 6; ++k) {
    const auto& e = kEdges[k];
    const V3 axis = sub(*p[e[1]], *p[e[0]]);
    const double ee = dot(axis, axis);
    if (ee == 0) continue;
    // The other two vertices projected on the plane orthogonal to the edge.
    V3 u = sub(*p[e[2]], *p[e[0]]), w = sub(*p[e[3]], *p[e[0]]);
    u = sub(u, scale(axis, dot(u, axis) / ee));
    w = sub(w, scale(axis, dot(w, axis) / ee));
    out[k] = std::atan2(norm(cross(u, w)), dot(u, w));
  }
  return out;
}

double radius_ratio(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const V3 u = sub(b, a), v = sub(c, a), w = sub(d, a);
  const double dt = dot(u, cross(v, w));  // 6 V
  // Circumcentre relative to a: (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 det).
  const V3 num = add(add(scale(cross(v, w), dot(u, u)), scale(cross(w, u), dot(v, v))),
                     scale(cross(u, v), dot(w, w)));
  const double area = 0.5 * (norm(cross(u, v)) + norm(cross(v, w)) + norm(cross(w, u)) +
                             norm(cross(sub(c, b), sub(d, b))));
  const double n = norm(num);
  if (dt == 0 || area == 0 || n == 0) return 0;
  // r_in = 3V / area = dt / (2 area); r_circ = |num| / (2 |dt|).
  return 3.0 * dt * std::fabs(dt) / (area * n);
}

}  // namespace tetfront
