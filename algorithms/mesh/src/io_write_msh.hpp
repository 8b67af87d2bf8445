// Private to io_write.cpp: the Gmsh .msh 4.1 ASCII writer.
//
// Labels become entities and physical groups: one discrete surface per boundary label and one
// discrete volume per region, each with its own physical group named "boundary_<label>" or
// "region_<label>". Gmsh wants positive physical tags, so the tag is the label when it is
// positive, and else the smallest positive integer no other group of that dimension uses; the
// name keeps the label itself, and read_surface / read_volume take it from there.
#pragma once

#include <algorithm>
#include <limits>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "io_write_out.hpp"

namespace tetfront::io_detail {

struct MshGroup {
  int label = 0;
  int physical = 0;
  Point3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  Point3 hi{-lo.x, -lo.y, -lo.z};
  void add(const Point3& p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
};

/// The groups of a list of labels, in order of first appearance; `group[i]` is element i's.
struct MshGroups {
  std::vector<MshGroup> groups;
  std::vector<std::uint32_t> group;
};

inline MshGroups msh_groups(std::size_t n, auto label_of) {
  MshGroups g;
  g.group.reserve(n);
  std::unordered_map<int, std::uint32_t> at;
  for (std::size_t i = 0; i < n; ++i) {
    const int l = label_of(i);
    const auto [it, inserted] = at.try_emplace(l, static_cast<std::uint32_t>(g.groups.size()));
    if (inserted) g.groups.push_back(MshGroup{l});
    g.group.push_back(it->second);
  }
  std::set<int> used;
  for (const auto& x : g.groups)
    if (x.label > 0) used.insert(x.label);
  int fresh = 1;
  for (auto& x : g.groups) {
    if (x.label > 0) {
      x.physical = x.label;
      continue;
    }
    while (used.count(fresh) != 0) ++fresh;
    x.physical = fresh++;
  }
  return g;
}

inline void write_msh_bbox(Out& o, const MshGroup& g) {
  o << g.lo.x << ' ' << g.lo.y << ' ' << g.lo.z << ' ' << g.hi.x << ' ' << g.hi.y << ' ' << g.hi.z;
}

/// One element block per group. The element tag is the element's place in the mesh (plus
/// `first_tag`), and the reader orders elements by tag: grouping keeps the blocks few (one per
/// label, as meshio and gmsh like them) without losing the order of the elements.
template <class Nodes>
void write_msh_blocks(Out& o, int dim, int type, const MshGroups& g, std::size_t first_tag,
                      Nodes nodes_of) {
  std::vector<std::vector<std::uint32_t>> members(g.groups.size());
  for (std::size_t i = 0; i < g.group.size(); ++i)
    members[g.group[i]].push_back(static_cast<std::uint32_t>(i));
  for (std::size_t b = 0; b < members.size(); ++b) {
    o << dim << ' ' << b + 1 << ' ' << type << ' ' << members[b].size() << '\n';
    for (const std::uint32_t i : members[b]) {
      o << first_tag + i;
      for (VertexId v : nodes_of(i)) o << ' ' << v.value + 1ull;
      o << '\n';
    }
  }
}

inline void write_msh(Out& o, const MeshView& m) {
  MshGroups tri = msh_groups(m.triangles.size(), [&](std::size_t i) { return m.triangles[i].label; });
  MshGroups tet = msh_groups(m.tets.size(), [&](std::size_t i) { return m.region(i); });
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (VertexId v : m.triangles[i].v) tri.groups[tri.group[i]].add(m.points[v.index()]);
  for (std::size_t i = 0; i < m.tets.size(); ++i)
    for (VertexId v : m.tets[i]) tet.groups[tet.group[i]].add(m.points[v.index()]);

  o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  o << "$PhysicalNames\n" << tri.groups.size() + tet.groups.size() << '\n';
  for (const auto& g : tri.groups) o << "2 " << g.physical << " \"boundary_" << g.label << "\"\n";
  for (const auto& g : tet.groups) o << "3 " << g.physical << " \"region_" << g.label << "\"\n";
  o << "$EndPhysicalNames\n";

  // Nodes belong to an entity: the first volume, else the first surface, else (no elements at
  // all) a point entity made for them.
  const bool orphan_nodes = tri.groups.empty() && tet.groups.empty() && !m.points.empty();
  o << "$Entities\n" << (orphan_nodes ? 1 : 0) << " 0 " << tri.groups.size() << ' '
    << tet.groups.size() << '\n';
  if (orphan_nodes) {
    const Point3& p = m.points[0];
    o << "1 " << p.x << ' ' << p.y << ' ' << p.z << " 0\n";
  }
  for (std::size_t i = 0; i < tri.groups.size(); ++i) {
    o << i + 1 << ' ';
    write_msh_bbox(o, tri.groups[i]);
    o << " 1 " << tri.groups[i].physical << " 0\n";
  }
  for (std::size_t i = 0; i < tet.groups.size(); ++i) {
    o << i + 1 << ' ';
    write_msh_bbox(o, tet.groups[i]);
    o << " 1 " << tet.groups[i].physical << " 0\n";
  }
  o << "$EndEntities\n";

  const std::size_t n = m.points.size();
  o << "$Nodes\n";
  if (n == 0) {
    o << "0 0 0 0\n";
  } else {
    const int dim = !tet.groups.empty() ? 3 : !tri.groups.empty() ? 2 : 0;
    o << "1 " << n << " 1 " << n << '\n' << dim << " 1 0 " << n << '\n';
    for (std::size_t i = 1; i <= n; ++i) o << i << '\n';
    for (const Point3& p : m.points) o << p.x << ' ' << p.y << ' ' << p.z << '\n';
  }
  o << "$EndNodes\n";

  const std::size_t total = m.triangles.size() + m.tets.size();
  o << "$Elements\n" << tri.groups.size() + tet.groups.size() << ' ' << total << ' '
    << (total == 0 ? 0 : 1) << ' ' << total << '\n';
  write_msh_blocks(o, 2, 2, tri, 1, [&](std::size_t i) { return m.triangles[i].v; });
  write_msh_blocks(o, 3, 4, tet, 1 + m.triangles.size(), [&](std::size_t i) { return m.tets[i]; });
  o << "$EndElements\n";
}

}  // namespace tetfront::io_detail
