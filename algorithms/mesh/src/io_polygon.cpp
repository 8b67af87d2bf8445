#include "io_polygon.hpp"

#include <cmath>
#include <string>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/io.hpp"

namespace tetfront::io_detail {

void triangulate_polygons(const std::filesystem::path& file, const Polygons& p, TriangleSoup& s) {
  std::vector<std::uint32_t> ring;
  for (const Polygons::Face& f : p.faces) {
    ring.assign(p.verts.begin() + static_cast<std::ptrdiff_t>(f.first),
                p.verts.begin() + static_cast<std::ptrdiff_t>(f.first + f.size));
    auto fail = [&](const std::string& why) {
      throw IoError(file, f.line,
                    "face " + std::to_string(f.index) + " (a polygon of " + std::to_string(f.size) +
                        " vertices) cannot be cut into triangles: " + why);
    };
    // Newell's normal: the polygon's area vector, whatever its shape.
    double nx = 0, ny = 0, nz = 0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point3& a = s.points[ring[i]];
      const Point3& b = s.points[ring[(i + 1) % ring.size()]];
      nx += (a.y - b.y) * (a.z + b.z);
      ny += (a.z - b.z) * (a.x + b.x);
      nz += (a.x - b.x) * (a.y + b.y);
    }
    const double ax = std::fabs(nx), ay = std::fabs(ny), az = std::fabs(nz);
    if (!(ax + ay + az > 0)) fail("it has no area");
    const int axis = ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
    const double along = axis == 0 ? nx : axis == 1 ? ny : nz;
    // Projections that keep the orientation: (y, z), (z, x), (x, y) for a positive component.
    auto proj = [&](std::uint32_t v) {
      const Point3& q = s.points[v];
      return axis == 0 ? Point2{q.y, q.z} : axis == 1 ? Point2{q.z, q.x} : Point2{q.x, q.y};
    };
    const Sign sense = along > 0 ? Sign::Positive : Sign::Negative;
    auto turn = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      const Sign t = orient2d(proj(a), proj(b), proj(c));
      return t == Sign::Zero ? 0 : t == sense ? 1 : -1;
    };
    auto min_angle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      const Point2 q[3] = {proj(a), proj(b), proj(c)};
      double m = INFINITY;
      for (int i = 0; i < 3; ++i) {
        const double ux = q[(i + 1) % 3].x - q[i].x, uy = q[(i + 1) % 3].y - q[i].y;
        const double wx = q[(i + 2) % 3].x - q[i].x, wy = q[(i + 2) % 3].y - q[i].y;
        m = std::min(m, std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy));
      }
      return m;
    };
    while (ring.size() > 3) {
      std::size_t best = ring.size();
      double best_angle = -1;
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const std::uint32_t a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i],
                            c = ring[(i + 1) % ring.size()];
        if (turn(a, b, c) <= 0) continue;
        bool empty = true;
        for (std::uint32_t x : ring) {
          if (x == a || x == b || x == c) continue;
          if (turn(a, b, x) >= 0 && turn(b, c, x) >= 0 && turn(c, a, x) >= 0) {
            empty = false;
            break;
          }
        }
        if (!empty) continue;
        const double angle = min_angle(a, b, c);
        if (angle > best_angle) best_angle = angle, best = i;
        if (ring.size() > 64) break;  // large polygons: the first ear (quadratic, not cubic)
      }
      if (best == ring.size()) fail("no ear (is it simple and planar enough to project?)");
      const std::size_t i = best;
      s.triangles.push_back({{VertexId(ring[(i + ring.size() - 1) % ring.size()]), VertexId(ring[i]),
                              VertexId(ring[(i + 1) % ring.size()])},
                             0});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
    }
    if (turn(ring[0], ring[1], ring[2]) <= 0) fail("its last triangle is flat or reversed");
    s.triangles.push_back({{VertexId(ring[0]), VertexId(ring[1]), VertexId(ring[2])}, 0});
  }
}

}  // namespace tetfront::io_detail
