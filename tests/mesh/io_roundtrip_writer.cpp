// Writes a small labelled cube mesh in every format tetfront writes, for other programs (meshio,
// gmsh) to read back: tests/mesh/check_io_meshio.py and check_io_gmsh.py.
//
//   io_roundtrip_writer OUTDIR
//
// OUTDIR gets cube.{mesh,msh,vtu} (volume), surface.{off,stl,obj,mesh,msh,vtu,frt} (its boundary)
// and reference.json: the exact mesh, coordinates as C99 hex floats (Python's float.fromhex), so
// the readers can be checked bit for bit.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "tetfront/kernel/measures.hpp"
#include "tetfront/mesh/io.hpp"

namespace {

using tetfront::Point3;
using tetfront::VertexId;

// A box whose coordinates are awkward on purpose: a subnormal, values with no short decimal
// form, a neighbour of 1 and a tiny negative; 8 corners and a point inside.
tetfront::TetMesh cube() {
  const double xs[2] = {4.9406564584124654e-324, 1.0 / 3.0};
  const double ys[2] = {0.1, std::nextafter(1.0, 2.0)};
  const double zs[2] = {-1e-300, 2.5};
  tetfront::TetMesh m;
  for (int i = 0; i < 8; ++i) m.points.push_back({xs[i & 1], ys[(i >> 1) & 1], zs[i >> 2]});
  const Point3 centre{0.1, 0.3, 1.0 / 7.0};
  m.points.push_back(centre);
  // Each face as a quad of corner indices (bit 0: x, bit 1: y, bit 2: z), split in two.
  struct Face {
    std::array<int, 4> q;
    int axis, side;
  };
  const Face faces[6] = {{{0, 2, 6, 4}, 0, 0}, {{1, 3, 7, 5}, 0, 1}, {{0, 1, 5, 4}, 1, 0},
                         {{2, 3, 7, 6}, 1, 1}, {{0, 1, 3, 2}, 2, 0}, {{4, 5, 7, 6}, 2, 1}};
  for (const Face& f : faces) {
    for (const auto& tri : {std::array<int, 3>{f.q[0], f.q[1], f.q[2]},
                            std::array<int, 3>{f.q[0], f.q[2], f.q[3]}}) {
      std::array<int, 3> t = tri;
      // Orient outward: the tet (a, c, b, centre) must be positive for outward (a, b, c).
      if (tetfront::signed_volume(m.points[t[0]], m.points[t[2]], m.points[t[1]], centre) < 0)
        std::swap(t[1], t[2]);
      tetfront::Triangle b{{VertexId(t[0]), VertexId(t[1]), VertexId(t[2])}, f.axis == 0 ? 3 : 4};
      m.boundary.push_back(b);
      m.tets.push_back({VertexId(t[0]), VertexId(t[2]), VertexId(t[1]), VertexId(8)});
      m.region.push_back(f.side == 0 ? 1 : 2);
    }
  }
  return m;
}

std::string hex(double d) {
  char b[64];
  std::snprintf(b, sizeof b, "\"%a\"", d);
  return b;
}

void write_reference(const std::filesystem::path& file, const tetfront::TetMesh& m) {
  std::ofstream o(file);
  o << "{\n\"points\": [";
  for (std::size_t i = 0; i < m.points.size(); ++i)
    o << (i ? ",\n  " : "") << '[' << hex(m.points[i].x) << ", " << hex(m.points[i].y) << ", "
      << hex(m.points[i].z) << ']';
  o << "],\n\"tets\": [";
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    o << (i ? ", " : "") << '[' << m.tets[i][0] << ", " << m.tets[i][1] << ", " << m.tets[i][2]
      << ", " << m.tets[i][3] << ']';
  o << "],\n\"regions\": [";
  for (std::size_t i = 0; i < m.region.size(); ++i) o << (i ? ", " : "") << m.region[i];
  o << "],\n\"quality\": [";
  for (std::size_t i = 0; i < m.tets.size(); ++i) {
    const auto& t = m.tets[i];
    o << (i ? ", " : "")
      << hex(tetfront::quality(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3])));
  }
  o << "],\n\"triangles\": [";
  for (std::size_t i = 0; i < m.boundary.size(); ++i)
    o << (i ? ", " : "") << '[' << m.boundary[i].v[0] << ", " << m.boundary[i].v[1] << ", "
      << m.boundary[i].v[2] << ']';
  o << "],\n\"labels\": [";
  for (std::size_t i = 0; i < m.boundary.size(); ++i) o << (i ? ", " : "") << m.boundary[i].label;
  o << "]\n}\n";
  if (!o) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: io_roundtrip_writer OUTDIR\n";
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    const tetfront::TetMesh m = cube();
    for (const char* ext : {".mesh", ".msh", ".vtu"}) tetfront::write_volume(dir / ("cube" + std::string(ext)), m);
    // The boundary without the inner point: a surface file should not carry an isolated vertex.
    const tetfront::TriangleSoup s{{m.points.begin(), m.points.end() - 1}, m.boundary};
    for (const char* ext : {".off", ".stl", ".obj", ".mesh", ".msh", ".vtu", ".frt"})
      tetfront::write_surface(dir / ("surface" + std::string(ext)), s);
    write_reference(dir / "reference.json", m);
  } catch (const std::exception& e) {
    std::cerr << "io_roundtrip_writer: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
