#include "tetfront/mesh/surface_mesh.hpp"

#include <string>

namespace tetfront {

SurfaceMesh::SurfaceMesh() { mesh_.add_property(label_, "tetfront:label"); }

SurfaceMesh SurfaceMesh::from_soup(const TriangleSoup& soup) {
  SurfaceMesh s;
  auto& m = s.mesh_;
  std::vector<OpenMeshTri::VertexHandle> vh;
  vh.reserve(soup.points.size());
  for (const Point3& p : soup.points) vh.push_back(m.add_vertex({p.x, p.y, p.z}));
  for (std::size_t i = 0; i < soup.triangles.size(); ++i) {
    const Triangle& t = soup.triangles[i];
    const auto f = m.add_face(vh[t.v[0].index()], vh[t.v[1].index()], vh[t.v[2].index()]);
    if (!f.is_valid())
      throw std::invalid_argument("triangle " + std::to_string(i) +
                                  " cannot be added to a manifold surface (complex edge or vertex)");
    s.set_label(f, t.label);
  }
  return s;
}

TriangleSoup SurfaceMesh::to_soup() const {
  TriangleSoup soup;
  soup.points.reserve(mesh_.n_vertices());
  for (auto v : mesh_.vertices()) {
    const auto& p = mesh_.point(v);
    soup.points.push_back({p[0], p[1], p[2]});
  }
  soup.triangles.reserve(mesh_.n_faces());
  for (auto f : mesh_.faces()) {
    Triangle t;
    int k = 0;
    for (auto v : mesh_.fv_range(f)) t.v[k++] = VertexId(v.idx());
    t.label = label(f);
    soup.triangles.push_back(t);
  }
  return soup;
}

}  // namespace tetfront
