#include "io_polygon.hpp"

#include <cmath>
#include <string>

#include "tetfront/kernel/ear_clipping.hpp"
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
    std::vector<Point2> flat;
    for (std::uint32_t v : ring) flat.push_back(proj(v));
    std::vector<std::array<std::uint32_t, 3>> cut;
    // The triangulation with the largest smallest angle: greedy ears could leave a cap of
    // three nearly collinear vertices (mpi.off: 1e-5 rad wide, 10 long), which caps the quality
    // of every tet on it and on which geometry recovery cycled.
    if (!triangulate_best(flat, sense, cut)) fail("no triangulation (is it simple and planar enough to project?)");
    for (const auto& t : cut)
      s.triangles.push_back({{VertexId(ring[t[0]]), VertexId(ring[t[1]]), VertexId(ring[t[2]])}, 0});
  }
}

}  // namespace tetfront::io_detail
