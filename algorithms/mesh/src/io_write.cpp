// Writers. Numbers are printed with std::to_chars (locale independent; 17 significant digits
// for doubles, as "%.17g", so they read back bit for bit). A file is written to a temporary in
// the target's folder and renamed over the target only when complete: a failure at any point
// leaves no partial file (and an existing target untouched).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "io_write_msh.hpp"
#include "io_write_out.hpp"
#include "tetfront/kernel/measures.hpp"
#include "tetfront/mesh/io.hpp"

namespace tetfront {
namespace {

using io_detail::MeshView;
using io_detail::Out;

/// Runs `body` on a temporary file next to `file`, then renames it to `file`. Any exception
/// removes the temporary; IoErrors name the target, not the temporary.
template <class Body>
void write_atomically(const std::filesystem::path& file, Body&& body) {
  namespace fs = std::filesystem;
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (file.filename().empty()) throw IoError(file, 0, "the path names a folder, not a file");
  // Exclusive creation ("x") with a random name: two writers never share a temporary.
  std::random_device rd;
  fs::path tmp;
  std::FILE* f = nullptr;
  int err = 0;
  for (int attempt = 0; attempt < 16 && f == nullptr; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp-%08x%08x", rd(), rd());
    // Built with append, not "." + name: GCC 12 warns (falsely, -Wrestrict) on that.
    std::string name(1, '.');
    name.append(file.filename().string()).append(suffix);
    tmp = dir / name;
    f = std::fopen(tmp.c_str(), "wbx");
    err = errno;
    if (f == nullptr && err != EEXIST) break;
  }
  if (f == nullptr)
    throw IoError(file, 0, "cannot create a temporary file in '" + dir.string() +
                               "': " + std::strerror(err));
  try {
    Out out(file, f);
    body(out);
    out.flush();
    const bool flushed = std::fflush(f) == 0 && std::ferror(f) == 0;
    err = errno;
    std::FILE* g = f;
    f = nullptr;
    const bool closed = std::fclose(g) == 0;
    if (!flushed || !closed)
      throw IoError(file, 0, std::string("cannot write the file: ") + std::strerror(flushed ? errno : err));
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) throw IoError(file, 0, "cannot replace the file with the one just written: " + ec.message());
  } catch (...) {
    if (f != nullptr) std::fclose(f);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

// Writing what the readers would refuse would only move the error to the next program.
void check_mesh(const std::filesystem::path& file, const MeshView& m) {
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Point3& p = m.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw IoError(file, 0, "vertex " + std::to_string(i) +
                                 " has a non-finite coordinate; no format can hold it");
  }
  const auto n = m.points.size();
  const auto bad = [&](VertexId v) { return v.index() >= n; };
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    if (std::any_of(m.triangles[i].v.begin(), m.triangles[i].v.end(), bad))
      throw IoError(file, 0, "triangle " + std::to_string(i) + " refers to a vertex beyond the " +
                                 std::to_string(n) + " of the mesh");
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    if (std::any_of(m.tets[i].begin(), m.tets[i].end(), bad))
      throw IoError(file, 0, "tetrahedron " + std::to_string(i) + " refers to a vertex beyond the " +
                                 std::to_string(n) + " of the mesh");
  if (!m.regions.empty() && m.regions.size() != m.tets.size())
    throw IoError(file, 0, "the mesh has " + std::to_string(m.tets.size()) + " tetrahedra but " +
                               std::to_string(m.regions.size()) + " region labels");
}

void write_off(Out& o, const MeshView& m) {
  o << "OFF\n" << m.points.size() << ' ' << m.triangles.size() << " 0\n";
  for (const Point3& p : m.points) o << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const Triangle& t : m.triangles)
    o << "3 " << t.v[0].value << ' ' << t.v[1].value << ' ' << t.v[2].value << '\n';
}

void write_stl(Out& o, const MeshView& m) {
  o << "solid tetfront\n";
  for (const Triangle& t : m.triangles) {
    const Point3 &a = m.points[t.v[0].index()], &b = m.points[t.v[1].index()],
                 &c = m.points[t.v[2].index()];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (len > 0 && std::isfinite(len)) {
      nx /= len;
      ny /= len;
      nz /= len;
    } else {
      nx = ny = nz = 0;  // degenerate facet (or overflow): the normal is informative only
    }
    o << "  facet normal " << nx << ' ' << ny << ' ' << nz << "\n    outer loop\n";
    for (const Point3* p : {&a, &b, &c}) o << "      vertex " << p->x << ' ' << p->y << ' ' << p->z << '\n';
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid tetfront\n";
}

void write_obj(Out& o, const MeshView& m) {
  o << "# tetfront\n";  // an empty surface must not give an empty file, which readers refuse
  for (const Point3& p : m.points) o << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const Triangle& t : m.triangles)
    o << "f " << t.v[0].value + 1ull << ' ' << t.v[1].value + 1ull << ' ' << t.v[2].value + 1ull << '\n';
}

void write_ani3d(Out& o, const MeshView& m) {
  o << m.points.size() << ' ' << m.triangles.size() << '\n';
  for (const Point3& p : m.points) o << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const Triangle& t : m.triangles)
    o << t.v[0].value + 1ull << ' ' << t.v[1].value + 1ull << ' ' << t.v[2].value + 1ull << ' '
      << t.label << '\n';
}

void write_medit(Out& o, const MeshView& m) {
  // Version 2: double precision, the version readers (meshio, Medit, MMG) take as "doubles".
  o << "MeshVersionFormatted 2\nDimension 3\n\nVertices\n" << m.points.size() << '\n';
  for (const Point3& p : m.points) o << p.x << ' ' << p.y << ' ' << p.z << " 0\n";
  if (!m.triangles.empty() || !m.volume) {
    o << "\nTriangles\n" << m.triangles.size() << '\n';
    for (const Triangle& t : m.triangles)
      o << t.v[0].value + 1ull << ' ' << t.v[1].value + 1ull << ' ' << t.v[2].value + 1ull << ' '
        << t.label << '\n';
  }
  if (m.volume) {
    o << "\nTetrahedra\n" << m.tets.size() << '\n';
    for (std::size_t i = 0; i < m.tets.size(); ++i) {
      for (VertexId v : m.tets[i]) o << v.value + 1ull << ' ';
      o << m.region(i) << '\n';
    }
  }
  o << "\nEnd\n";
}

// VTK XML unstructured grid, ASCII. Volume: the tets (type 10), then the boundary triangles
// (type 5), with cell data "region" (-1 on triangles: they belong to no region),
// "boundary_label" (-1 on tets) and "quality" (q_T of kernel/measures.hpp; 0 on triangles).
// Surface: triangles with "boundary_label".
void write_vtu(Out& o, const MeshView& m) {
  const std::size_t nt = m.tets.size(), nf = m.triangles.size();
  o << "<?xml version=\"1.0\"?>\n"
       "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
    << m.points.size() << "\" NumberOfCells=\"" << nt + nf << "\">\n<Points>\n"
    << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Point3& p : m.points) o << p.x << ' ' << p.y << ' ' << p.z << '\n';
  o << "</DataArray>\n</Points>\n<Cells>\n"
       "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : m.tets)
    o << t[0].value << ' ' << t[1].value << ' ' << t[2].value << ' ' << t[3].value << '\n';
  for (const Triangle& t : m.triangles)
    o << t.v[0].value << ' ' << t.v[1].value << ' ' << t.v[2].value << '\n';
  o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= nt; ++i) o << 4 * i << '\n';
  for (std::size_t i = 1; i <= nf; ++i) o << 4 * nt + 3 * i << '\n';
  o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < nt; ++i) o << "10\n";
  for (std::size_t i = 0; i < nf; ++i) o << "5\n";
  o << "</DataArray>\n</Cells>\n<CellData>\n";
  if (m.volume) {
    o << "<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < nt; ++i) o << m.region(i) << '\n';
    for (std::size_t i = 0; i < nf; ++i) o << "-1\n";
    o << "</DataArray>\n";
  }
  o << "<DataArray type=\"Int32\" Name=\"boundary_label\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < nt; ++i) o << "-1\n";
  for (const Triangle& t : m.triangles) o << t.label << '\n';
  o << "</DataArray>\n";
  if (m.volume) {
    o << "<DataArray type=\"Float64\" Name=\"quality\" format=\"ascii\">\n";
    for (const auto& t : m.tets)
      o << quality_exact_sign(m.points[t[0].index()], m.points[t[1].index()],
                              m.points[t[2].index()], m.points[t[3].index()])
        << '\n';
    for (std::size_t i = 0; i < nf; ++i) o << "0\n";
    o << "</DataArray>\n";
  }
  o << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

void write_any(const std::filesystem::path& file, const MeshView& m) {
  const Format f = format_of(file);
  if (file.extension() == ".gz" || file.extension() == ".GZ")
    throw IoError(file, 0, "writing compressed files is not supported: drop the .gz");
  if (f == Format::Ply)
    throw IoError(file, 0, "writing PLY is not supported: write .off, .obj or .stl instead");
  if (m.volume && f != Format::Medit && f != Format::Msh && f != Format::Vtu)
    throw IoError(file, 0, "this format cannot hold tetrahedra: write_volume writes .mesh, .msh or .vtu");
  check_mesh(file, m);
  write_atomically(file, [&](Out& o) {
    switch (f) {
      case Format::Off: write_off(o, m); break;
      case Format::Stl: write_stl(o, m); break;
      case Format::Obj: write_obj(o, m); break;
      case Format::Ani3d: write_ani3d(o, m); break;
      case Format::Medit: write_medit(o, m); break;
      case Format::Msh: io_detail::write_msh(o, m); break;
      case Format::Vtu: write_vtu(o, m); break;
      case Format::Ply: break;
    }
  });
}

}  // namespace

void write_surface(const std::filesystem::path& file, const TriangleSoup& s) {
  write_any(file, MeshView{s.points, s.triangles, {}, {}, false});
}

void write_volume(const std::filesystem::path& file, const TetMesh& m) {
  write_any(file, MeshView{m.points, m.boundary, m.tets, m.region, true});
}

}  // namespace tetfront
