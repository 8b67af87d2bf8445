// Mesh file formats. Readers keep coordinates as the exact doubles written in the file;
// writers print 17 significant digits, so a double survives a round trip bit for bit, and write
// atomically (a temporary file in the same folder, renamed on success): a failed write leaves
// no output file.
//
// Every error is an IoError whose message names the file and, where it applies, the line (or
// the element) at fault: "box.off:12: expected 3 coordinates, got 2".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tetfront/mesh/tet_mesh.hpp"
#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront {

struct IoError : std::runtime_error {
  IoError(const std::filesystem::path& file, long line, const std::string& what);
  std::filesystem::path file;
  long line;  ///< 1-based; 0 when the error has no line
};

enum class Format {
  Off,     ///< .off         surface
  Stl,     ///< .stl         surface, ASCII or binary (read); ASCII (write)
  Obj,     ///< .obj         surface
  Ply,     ///< .ply         surface (read)
  Medit,   ///< .mesh        surface or volume
  Msh,     ///< .msh         Gmsh 4.1 ASCII, surface or volume
  Ani3d,   ///< .frt/.front  Ani3D front: "nV nF", nV lines "x y z", nF lines "v1 v2 v3 [label]", 1-based
  Vtu,     ///< .vtu         VTK unstructured grid (write)
};

/// The format named by the file's extension; IoError for an unknown one.
Format format_of(const std::filesystem::path& file);

/// Any surface format (for .mesh and .msh: their triangles). Labels default to 0.
TriangleSoup read_surface(const std::filesystem::path& file);
/// Medit .mesh or Gmsh .msh with tetrahedra (their triangles become the boundary).
TetMesh read_volume(const std::filesystem::path& file);

/// OFF, STL, OBJ, Medit, Gmsh .msh, Ani3D or VTU by extension.
void write_surface(const std::filesystem::path& file, const TriangleSoup& s);
/// Medit .mesh, VTK .vtu (cell data: region, quality; boundary label on the triangles) or Gmsh
/// .msh 4.1 (physical groups: one per region, one per boundary label).
void write_volume(const std::filesystem::path& file, const TetMesh& m);

}  // namespace tetfront
