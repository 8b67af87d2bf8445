// Polygon faces (OFF, OBJ, PLY): kept as index lists while a file is read, triangulated once its
// points are known. Each polygon is cut by ear clipping in the plane of its Newell normal
// (dropping the normal's largest axis; exact orient2d), the ear with the largest smallest angle
// first, so that the triangles keep the polygon's orientation and no triangle is flat. A polygon
// without such a triangulation (self-overlapping, collinear, repeated vertices) is an error naming
// the file, the line and the face.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront::io_detail {

struct Polygons {
  struct Face {
    std::size_t first;   ///< into verts
    std::uint32_t size;  ///< > 3
    long line;           ///< where the file gave it (0: no lines, binary)
    std::size_t index;   ///< its face number in the file
  };
  std::vector<std::uint32_t> verts;
  std::vector<Face> faces;

  void add(const std::vector<std::uint32_t>& v, long line, std::size_t index) {
    faces.push_back({verts.size(), static_cast<std::uint32_t>(v.size()), line, index});
    verts.insert(verts.end(), v.begin(), v.end());
  }
};

/// Appends the triangles of every polygon to s (labels 0). Throws IoError.
void triangulate_polygons(const std::filesystem::path& file, const Polygons& p, TriangleSoup& s);

}  // namespace tetfront::io_detail
