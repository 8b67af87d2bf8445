#include "tetfront/mesh/tet_mesh.hpp"

#include "tetfront/mesh/face_key.hpp"

#include <algorithm>
#include <unordered_map>

namespace tetfront {

Adjacency build_adjacency(const TetMesh& m) {
  Adjacency a;
  a.opposite.assign(4 * m.tets.size(), Facet{});
  std::unordered_map<FaceKey, Facet, FaceKeyHash> open;
  open.reserve(2 * m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Facet f{TetId(t), i};
      const auto face = m.face(f);
      const FaceKey key = face_key({face[0].value, face[1].value, face[2].value});
      const auto [it, inserted] = open.try_emplace(key, f);
      if (inserted) continue;
      const Facet g = it->second;
      if (!g.tet.valid()) {  // already paired: a third tet on this face
        a.non_manifold.push_back(f);
        continue;
      }
      a.opposite[4 * t + i] = g;
      a.opposite[4 * g.tet.index() + g.i] = f;
      it->second = Facet{};  // mark paired
    }
  return a;
}

}  // namespace tetfront
