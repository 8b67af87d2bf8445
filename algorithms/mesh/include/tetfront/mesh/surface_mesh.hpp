// SurfaceMesh: a closed, edge-manifold triangle surface on OpenMesh's half-edge structure, with
// double coordinates and a boundary label per face.
//
// Build it from a TriangleSoup that passed the surface checks; OpenMesh's own readers are never
// used (OpenMesh 9 parses coordinates as float even into a double mesh).
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <stdexcept>

#include "tetfront/mesh/triangle_soup.hpp"

namespace tetfront {

struct OpenMeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OpenMeshTri = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;

class SurfaceMesh {
 public:
  SurfaceMesh();
  /// Throws std::invalid_argument naming the triangle OpenMesh cannot add (a non-manifold
  /// configuration); run the surface checks first for a full diagnosis.
  static SurfaceMesh from_soup(const TriangleSoup& soup);
  TriangleSoup to_soup() const;

  OpenMeshTri& mesh() { return mesh_; }
  const OpenMeshTri& mesh() const { return mesh_; }
  int label(OpenMeshTri::FaceHandle f) const { return mesh_.property(label_, f); }
  void set_label(OpenMeshTri::FaceHandle f, int l) { mesh_.property(label_, f) = l; }
  std::size_t n_vertices() const { return mesh_.n_vertices(); }
  std::size_t n_faces() const { return mesh_.n_faces(); }

 private:
  OpenMeshTri mesh_;
  OpenMesh::FPropHandleT<int> label_;
};

}  // namespace tetfront
