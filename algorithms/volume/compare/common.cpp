#include "common.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "tetfront/kernel/predicates.hpp"
#include "tetfront/mesh/certificate.hpp"

namespace tetfront::compare {
namespace {

using Key3 = std::array<std::uint32_t, 3>;

struct Key3Hash {
  std::size_t operator()(const Key3& k) const noexcept {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t x : k) h = (h ^ x) * 1099511628211ull;
    return std::size_t(h);
  }
};

/// An oriented triangle rotated so that its smallest vertex comes first (rotations keep the
/// orientation, reflections do not).
Key3 oriented(Key3 v) {
  std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
  return v;
}

Key3 sorted(Key3 v) {
  std::sort(v.begin(), v.end());
  return v;
}

struct PointBits {
  std::uint64_t x, y, z;
  friend bool operator==(const PointBits&, const PointBits&) = default;
};
struct PointBitsHash {
  std::size_t operator()(const PointBits& p) const noexcept {
    return std::size_t(p.x * 0x9E3779B97F4A7C15ull ^ (p.y + 0x632BE59BD9B4E019ull) * 31 ^ p.z);
  }
};
PointBits bits(const Point3& p) {
  // +0.0 and -0.0 are the same point.
  return {std::bit_cast<std::uint64_t>(p.x + 0.0), std::bit_cast<std::uint64_t>(p.y + 0.0),
          std::bit_cast<std::uint64_t>(p.z + 0.0)};
}

}  // namespace

void check_closed_outward(const TriangleSoup& s, const std::string& who) {
  auto reject = [&who](const std::string& why) { throw std::invalid_argument(who + ": " + why); };
  if (s.triangles.empty()) reject("the surface is empty");
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t].v;
    for (int k = 0; k < 3; ++k) {
      if (!v[k].valid() || v[k].index() >= s.points.size())
        reject("triangle " + std::to_string(t) + " refers to a missing vertex");
      if (v[k] == v[(k + 1) % 3])
        reject("triangle " + std::to_string(t) + " repeats vertex " + std::to_string(v[k].value));
    }
    for (int k = 0; k < 3; ++k) ++directed[{v[k].value, v[(k + 1) % 3].value}];
  }
  std::size_t open = 0, overused = 0;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    const int back = it == directed.end() ? 0 : it->second;
    if (n > 1 || back > 1) ++overused;
    else if (back == 0) ++open;
  }
  if (open || overused)
    reject("the surface is not closed and consistently oriented (" + std::to_string(open) +
           " directed edges without their opposite, " + std::to_string(overused) +
           " used more than once): every edge must be shared by exactly two triangles");
  if (!(enclosed_volume(s) > 0))
    reject("the surface encloses no positive volume (it must be oriented outward)");
}

double mean_edge_length(const TriangleSoup& s) {
  double sum = 0;
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const Point3& a = s.point(t.v[k]);
      const Point3& b = s.point(t.v[(k + 1) % 3]);
      sum += std::hypot(b.x - a.x, b.y - a.y, b.z - a.z);
    }
  return sum / (3.0 * double(s.triangles.size()));
}

VolumeResult to_volume_result(const TriangleSoup& surface, const ForeignMesh& out,
                              const std::string& who) {
  const std::size_t n_in = surface.points.size();
  std::unordered_map<PointBits, std::uint32_t, PointBitsHash> input;
  input.reserve(n_in);
  for (std::size_t i = 0; i < n_in; ++i) input.emplace(bits(surface.points[i]), std::uint32_t(i));

  // Output point -> our vertex: an input vertex, or a new one appended in output order.
  constexpr std::uint32_t kUnused = ~std::uint32_t(0);
  std::vector<bool> used(out.points.size(), false);
  for (const auto& t : out.tets)
    for (std::uint32_t v : t) {
      if (v >= out.points.size())
        throw std::runtime_error(who + ": an output tet refers to point " + std::to_string(v) +
                                 " of " + std::to_string(out.points.size()));
      used[v] = true;
    }
  VolumeResult r;
  TetMesh& m = r.mesh;
  m.points = surface.points;
  std::vector<std::uint32_t> ours(out.points.size(), kUnused);
  std::vector<bool> taken(n_in, false);
  std::size_t duplicates = 0;
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    if (!used[i]) continue;
    const auto it = input.find(bits(out.points[i]));
    if (it != input.end() && !taken[it->second]) {
      taken[it->second] = true;
      ours[i] = it->second;
      continue;
    }
    if (it != input.end()) ++duplicates;
    ours[i] = std::uint32_t(m.points.size());
    m.points.push_back(out.points[i]);
  }

  // Tets, positively oriented; flat ones kept (the certificate will name them).
  std::size_t swapped = 0, flat = 0;
  m.tets.reserve(out.tets.size());
  for (const auto& ft : out.tets) {
    std::array<VertexId, 4> t;
    for (int k = 0; k < 4; ++k) t[k] = VertexId(ours[ft[k]]);
    const Sign s = orient3d(m.point(t[0]), m.point(t[1]), m.point(t[2]), m.point(t[3]));
    if (s == Sign::Negative) {
      std::swap(t[2], t[3]);
      ++swapped;
    } else if (s == Sign::Zero) {
      ++flat;
    }
    m.tets.push_back(t);
  }
  m.region.assign(m.tets.size(), 1);

  // The faces with one tet, against the input's triangles.
  std::unordered_map<Key3, std::pair<int, Key3>, Key3Hash> faces;
  faces.reserve(4 * m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int i = 0; i < 4; ++i) {
      const auto f = m.face({TetId(t), i});
      const Key3 k{f[0].value, f[1].value, f[2].value};
      auto& [count, face] = faces[sorted(k)];
      if (count++ == 0) face = k;
    }
  std::unordered_map<Key3, int, Key3Hash> wanted;  // oriented input triangle -> its index
  wanted.reserve(surface.triangles.size());
  for (std::size_t i = 0; i < surface.triangles.size(); ++i) {
    const auto& v = surface.triangles[i].v;
    wanted.emplace(oriented({v[0].value, v[1].value, v[2].value}), int(i));
  }
  std::vector<Triangle> own;
  std::size_t matched = 0;
  for (const auto& [k, cf] : faces) {
    if (cf.first != 1) continue;
    own.push_back({{VertexId(cf.second[0]), VertexId(cf.second[1]), VertexId(cf.second[2])}, 0});
    if (wanted.count(oriented(cf.second))) ++matched;
  }
  const std::size_t missing = surface.triangles.size() - matched, extra = own.size() - matched;
  r.surface_kept = missing == 0 && extra == 0 && duplicates == 0;
  if (r.surface_kept) {
    m.boundary = surface.triangles;
  } else {
    // A stable order (the hash map's is not).
    std::sort(own.begin(), own.end(), [](const Triangle& a, const Triangle& b) {
      return std::lexicographical_compare(a.v.begin(), a.v.end(), b.v.begin(), b.v.end(),
                                          [](VertexId x, VertexId y) { return x.value < y.value; });
    });
    m.boundary = std::move(own);
    r.stats["missing_boundary_faces"] = double(missing);
    r.stats["extra_boundary_faces"] = double(extra);
  }

  r.stats["tets"] = double(m.tets.size());
  r.stats["vertices"] = double(m.points.size());
  r.stats["boundary_faces"] = double(m.boundary.size());
  r.stats["inserted_vertices"] = double(m.points.size() - n_in);
  if (swapped) r.stats["swapped_tets"] = double(swapped);
  if (flat) r.stats["flat_tets"] = double(flat);
  if (duplicates) r.stats["duplicate_vertices"] = double(duplicates);
  return r;
}

}  // namespace tetfront::compare
