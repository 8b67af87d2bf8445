#include "tetfront/mesh/tet_mesh.hpp"

#include <algorithm>
#include <unordered_map>

namespace tetfront {
namespace {

struct FaceKey {
  std::array<std::uint32_t, 3> v;
  friend bool operator==(const FaceKey&, const FaceKey&) = default;
};
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const noexcept {
    std::uint64_t h = k.v[0];
    h = h * 0x9E3779B97F4A7C15ull ^ k.v[1];
    h = h * 0x9E3779B97F4A7C15ull ^ k.v[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

Adjacency build_adjacency(const TetMesh& m) {
  Adjacency a;
  a.opposite.assign(4 * m.tets.size(), Facet{});
  std::unordered_map<FaceKey, Facet, FaceKeyHash> open;
  open.reserve(2 * m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const Facet f{TetId(t), i};
      const auto face = m.face(f);
      FaceKey key{{face[0].value, face[1].value, face[2].value}};
      std::sort(key.v.begin(), key.v.end());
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
