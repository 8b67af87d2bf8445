// Private to io_read.cpp: the readers of the two volume formats, Medit .mesh and Gmsh .msh 4.1
// (ASCII). Both give triangles with labels and tetrahedra with regions.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "io_text.hpp"

namespace tetfront::io_detail {

/// "file ends in the Vertices section after 3 of 8 entries": which section, how far it got.
struct Progress {
  Cursor& c;
  std::string_view section;
  std::size_t total = 0;
  std::size_t done = 0;
  std::string_view next() {
    const auto t = c.next();
    if (!t)
      c.fail("file ends in the " + std::string(section) + " section after " +
             std::to_string(done) + " of " + std::to_string(total) + " entries (truncated file?)");
    return *t;
  }
};

// ---------------------------------------------------------------------------------------------
// Medit .mesh: keywords (any case), each section a count and its entries; '#' comments; End.

inline MeshData read_medit(const std::filesystem::path& file, std::string_view data) {
  Cursor c(file, data, '#');
  MeshData m;
  const auto first = c.next();
  if (!first || !iequals(*first, "MeshVersionFormatted"))
    c.fail("not a Medit .mesh file: expected 'MeshVersionFormatted' first, got " +
           (first ? shown(*first) : std::string("nothing")));
  c.integer("the MeshVersionFormatted number (1 or 2)", 1, 2);
  // Sections read past: keyword and values per entry. Other element types would silently
  // lose part of the mesh, so they are refused below.
  static constexpr std::pair<std::string_view, int> kSkipped[] = {
      {"Edges", 3}, {"Corners", 1}, {"Ridges", 1}, {"RequiredVertices", 1},
      {"RequiredEdges", 1}, {"RequiredTriangles", 1}, {"RequiredTetrahedra", 1},
      {"Normals", 3}, {"NormalAtVertices", 2}, {"Tangents", 3}, {"TangentAtVertices", 2},
      {"TangentAtEdges", 3}, {"NormalAtTriangleVertices", 3}};
  static constexpr std::string_view kRefused[] = {"Quadrilaterals", "Hexahedra", "Hexaedra",
                                                  "Prisms", "Pyramids"};
  while (true) {
    const auto t = c.next();
    if (!t) c.fail("file ends without 'End' (truncated file?)");
    const std::string_view k = *t;
    if (iequals(k, "End")) break;
    if (iequals(k, "Dimension")) {
      const auto d = c.integer("the dimension", 0, std::numeric_limits<int>::max());
      if (d != 3) c.fail("only 3D meshes are supported (Dimension " + std::to_string(d) + ")");
    } else if (iequals(k, "Vertices")) {
      Progress p{c, "Vertices", c.count("the vertex count")};
      c.reserve(m.points, p.total, 8);  // "0 0 0 0\n"
      for (; p.done < p.total; ++p.done) {
        Point3 q{};
        q.x = c.real(p.next(), "x");
        q.y = c.real(p.next(), "y");
        q.z = c.real(p.next(), "z");
        label_from(c, p.next(), "vertex reference");
        check_finite(c, q, "vertex", static_cast<std::int64_t>(m.points.size() + 1));
        if (m.points.size() >= Cursor::kMaxItems) c.fail("too many vertices");
        m.points.push_back(q);
      }
    } else if (iequals(k, "Triangles")) {
      Progress p{c, "Triangles", c.count("the triangle count")};
      c.reserve(m.triangles, p.total, 8);
      for (; p.done < p.total; ++p.done) {
        Triangle tri;
        for (auto& v : tri.v) v = vertex_index(c, p.next(), 1, m.points.size());
        tri.label = label_from(c, p.next(), "triangle reference");
        m.triangles.push_back(tri);
      }
    } else if (iequals(k, "Tetrahedra")) {
      m.has_tets = true;
      Progress p{c, "Tetrahedra", c.count("the tetrahedron count")};
      c.reserve(m.tets, p.total, 10);
      c.reserve(m.regions, p.total, 10);
      for (; p.done < p.total; ++p.done) {
        std::array<VertexId, 4> tet;
        for (auto& v : tet) v = vertex_index(c, p.next(), 1, m.points.size());
        m.tets.push_back(tet);
        m.regions.push_back(label_from(c, p.next(), "tetrahedron reference"));
      }
    } else if (const auto s = std::find_if(std::begin(kSkipped), std::end(kSkipped),
                                           [&](const auto& e) { return iequals(e.first, k); });
               s != std::end(kSkipped)) {
      Progress p{c, s->first, c.count("the entry count")};
      for (; p.done < p.total; ++p.done)
        for (int j = 0; j < s->second; ++j) p.next();
    } else if (std::any_of(std::begin(kRefused), std::end(kRefused),
                           [&](std::string_view r) { return iequals(r, k); })) {
      c.fail("section " + shown(k) + " is not supported: only triangles and tetrahedra are read");
    } else {
      c.fail("unknown Medit keyword " + shown(k));
    }
  }
  return m;
}

// ---------------------------------------------------------------------------------------------
// Gmsh .msh 4.1 ASCII: $MeshFormat, optional $PhysicalNames and $Entities, $Nodes, $Elements.
// A triangle's or tet's label is the first physical tag of its entity, or the entity tag when the
// entity has none. Where a physical group is named "boundary_<n>" (2D) or "region_<n>" (3D) --
// the names write_surface / write_volume give -- its label is n, so labels that are not valid
// physical tags (0, negative) survive a round trip. Elements come out in the order of their
// element tags. Points (type 15) and lines (1, 8) are skipped; other element types are refused.

inline void expect_msh_end(Cursor& c, std::string_view section) {
  const std::string want = "$End" + std::string(section);
  const auto t = c.token(want);
  if (t != want)
    c.fail("expected " + want + ", got " + shown(t) + " (does the section header count match?)");
}

template <class T>
void order_by_tag(const std::vector<std::int64_t>& tags, std::vector<T>& items,
                  std::vector<int>* labels = nullptr) {
  if (std::is_sorted(tags.begin(), tags.end())) return;
  std::vector<std::uint32_t> perm(tags.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(perm.begin(), perm.end(), [&](auto a, auto b) { return tags[a] < tags[b]; });
  std::vector<T> sorted;
  sorted.reserve(items.size());
  for (auto i : perm) sorted.push_back(items[i]);
  items = std::move(sorted);
  if (labels == nullptr) return;
  std::vector<int> l;
  l.reserve(labels->size());
  for (auto i : perm) l.push_back((*labels)[i]);
  *labels = std::move(l);
}

inline MeshData read_msh(const std::filesystem::path& file, std::string_view data) {
  Cursor c(file, data);
  const auto first = c.next();
  if (!first || *first != "$MeshFormat")
    c.fail("not a Gmsh .msh file: expected '$MeshFormat' first");
  const auto version = c.token("the format version");
  if (version != "4.1")
    c.fail("Gmsh format version " + shown(version) +
           " is not supported: save the mesh as version 4.1 (gmsh FILE -save -format msh41)");
  if (c.integer("the file type", 0, 1) == 1)
    c.fail("binary .msh is not supported: save the mesh as ASCII (gmsh option Mesh.Binary=0)");
  c.integer("the data size", 1, 64);
  expect_msh_end(c, "MeshFormat");

  using TagMap = std::unordered_map<std::int64_t, int>;
  std::array<TagMap, 4> entity_physical;       // per dimension: entity tag -> first physical tag
  std::map<std::pair<int, int>, int> named;   // (dim, physical tag) -> label from its name
  std::unordered_map<std::int64_t, std::uint32_t> node;  // node tag -> index
  std::vector<std::int64_t> triangle_tags, tet_tags;      // element tags, to order by
  bool nodes_seen = false, elements_seen = false;
  MeshData m;
  const auto int_min = std::numeric_limits<int>::min(), int_max = std::numeric_limits<int>::max();

  while (const auto t = c.next()) {
    const std::string_view s = *t;
    if (s == "$PhysicalNames") {
      Progress p{c, "$PhysicalNames", c.count("the number of physical names")};
      for (; p.done < p.total; ++p.done) {
        const int dim = static_cast<int>(c.integer(p.next(), "physical dimension", 0, 3));
        const int tag = label_from(c, p.next(), "physical tag");
        const std::string_view name = c.rest_of_line();
        if (name.size() < 2 || name.front() != '"' || name.back() != '"')
          c.fail("expected a quoted physical name, got " + shown(name));
        const std::string_view inner = name.substr(1, name.size() - 2);
        const std::string_view prefix = dim == 3 ? "region_" : dim == 2 ? "boundary_" : "";
        std::int64_t label = 0;
        if (!prefix.empty() && inner.starts_with(prefix) &&
            parse_int(inner.substr(prefix.size()), label) == Parsed::Ok && label >= int_min &&
            label <= int_max)
          named[{dim, tag}] = static_cast<int>(label);
      }
      expect_msh_end(c, "PhysicalNames");
    } else if (s == "$Entities") {
      std::array<std::size_t, 4> n{};
      for (int d = 0; d < 4; ++d) n[d] = c.count("an entity count");
      for (int d = 0; d < 4; ++d) {
        Progress p{c, "$Entities", n[d]};
        for (; p.done < p.total; ++p.done) {
          const std::int64_t tag = c.integer(p.next(), "entity tag", int_min, int_max);
          for (int j = 0; j < (d == 0 ? 3 : 6); ++j) c.real(p.next(), "entity bounding box");
          const std::size_t np = c.count(p.next(), "number of physical tags");
          for (std::size_t j = 0; j < np; ++j) {
            const int phys = label_from(c, p.next(), "physical tag");
            if (j == 0) entity_physical[d][tag] = phys;
          }
          if (d == 0) continue;
          const std::size_t nb = c.count(p.next(), "number of bounding entities");
          for (std::size_t j = 0; j < nb; ++j) c.integer(p.next(), "bounding entity tag", int_min, int_max);
        }
      }
      expect_msh_end(c, "Entities");
    } else if (s == "$Nodes") {
      if (nodes_seen) c.fail("a second $Nodes section");
      nodes_seen = true;
      const std::size_t blocks = c.count("the number of node blocks");
      const std::size_t total = c.count("the number of nodes");
      c.integer("the minimum node tag", 0, INT64_MAX);
      c.integer("the maximum node tag", 0, INT64_MAX);
      c.reserve(m.points, total, 8);  // a tag and 3 coordinates
      node.reserve(std::min(total, c.remaining() / 8 + 1));
      std::vector<std::int64_t> tags;
      std::size_t read = 0;
      for (std::size_t b = 0; b < blocks; ++b) {
        Progress p{c, "$Nodes", total, read};
        const auto dim = c.integer(p.next(), "entity dimension", 0, 3);
        c.integer(p.next(), "entity tag", int_min, int_max);
        const auto parametric = c.integer(p.next(), "the parametric flag", 0, 1);
        const std::size_t n = c.count(p.next(), "the number of nodes in the block");
        if (n > total - read)
          c.fail("node blocks hold more nodes than the $Nodes header announces (" +
                 std::to_string(total) + ")");
        tags.clear();
        c.reserve(tags, n, 2);
        for (std::size_t i = 0; i < n; ++i) tags.push_back(c.integer(p.next(), "node tag", 1, INT64_MAX));
        const int extra = parametric != 0 ? static_cast<int>(dim) : 0;
        for (std::size_t i = 0; i < n; ++i, ++p.done) {
          Point3 q{};
          q.x = c.real(p.next(), "x");
          q.y = c.real(p.next(), "y");
          q.z = c.real(p.next(), "z");
          for (int j = 0; j < extra; ++j) c.real(p.next(), "parametric coordinate");
          check_finite(c, q, "node", tags[i]);
          if (!node.try_emplace(tags[i], static_cast<std::uint32_t>(m.points.size())).second)
            c.fail("node tag " + std::to_string(tags[i]) + " appears twice");
          m.points.push_back(q);
        }
        read += n;
      }
      if (read != total)
        c.fail("the $Nodes header announces " + std::to_string(total) + " nodes, its blocks hold " +
               std::to_string(read));
      expect_msh_end(c, "Nodes");
    } else if (s == "$Elements") {
      if (!nodes_seen) c.fail("$Elements before $Nodes");
      if (elements_seen) c.fail("a second $Elements section");
      elements_seen = true;
      const std::size_t blocks = c.count("the number of element blocks");
      const std::size_t total = c.count("the number of elements");
      c.integer("the minimum element tag", 0, INT64_MAX);
      c.integer("the maximum element tag", 0, INT64_MAX);
      std::size_t read = 0;
      for (std::size_t b = 0; b < blocks; ++b) {
        Progress p{c, "$Elements", total, read};
        const int dim = static_cast<int>(c.integer(p.next(), "entity dimension", 0, 3));
        const std::int64_t entity = c.integer(p.next(), "entity tag", int_min, int_max);
        const auto type = c.integer(p.next(), "element type", 0, int_max);
        const std::size_t n = c.count(p.next(), "the number of elements in the block");
        if (n > total - read)
          c.fail("element blocks hold more elements than the $Elements header announces (" +
                 std::to_string(total) + ")");
        int nodes_per = 0;
        switch (type) {
          case 15: nodes_per = 1; break;  // point
          case 1: nodes_per = 2; break;   // line
          case 8: nodes_per = 3; break;   // second-order line
          case 2: nodes_per = 3; break;   // triangle
          case 4: nodes_per = 4; break;   // tetrahedron
          default:
            c.fail("element type " + std::to_string(type) +
                   " is not supported: only triangles (2) and tetrahedra (4) are read, and points "
                   "(15) and lines (1, 8) skipped");
        }
        int label = static_cast<int>(entity);
        if (const auto e = entity_physical[dim].find(entity); e != entity_physical[dim].end()) {
          const auto nm = named.find({dim, e->second});
          label = nm != named.end() ? nm->second : e->second;
        }
        if (type == 2) {
          c.reserve(m.triangles, n, 8);
          c.reserve(triangle_tags, n, 8);
        }
        if (type == 4) {
          m.has_tets = true;
          c.reserve(m.tets, n, 10);
          c.reserve(m.regions, n, 10);
          c.reserve(tet_tags, n, 10);
        }
        std::array<VertexId, 4> v{};
        for (std::size_t i = 0; i < n; ++i, ++p.done) {
          const std::int64_t tag = c.integer(p.next(), "element tag", 0, INT64_MAX);
          for (int j = 0; j < nodes_per; ++j) {
            const std::int64_t nt = c.integer(p.next(), "node tag", INT64_MIN, INT64_MAX);
            if (type != 2 && type != 4) continue;
            const auto it = node.find(nt);
            if (it == node.end())
              c.fail("element " + std::to_string(tag) + " refers to node " + std::to_string(nt) +
                     ", which is not in $Nodes");
            v[j] = VertexId(it->second);
          }
          if (type == 2) {
            m.triangles.push_back(Triangle{{v[0], v[1], v[2]}, label});
            triangle_tags.push_back(tag);
          }
          if (type == 4) {
            m.tets.push_back(v);
            m.regions.push_back(label);
            tet_tags.push_back(tag);
          }
        }
        read += n;
      }
      if (read != total)
        c.fail("the $Elements header announces " + std::to_string(total) +
               " elements, its blocks hold " + std::to_string(read));
      expect_msh_end(c, "Elements");
    } else if (s == "$PartitionedEntities") {
      c.fail("partitioned meshes are not supported");
    } else if (s.size() > 1 && s[0] == '$' && !s.starts_with("$End")) {
      // Sections this reader has no use for ($NodeData, $Periodic, $Comments, ...).
      const std::string end = "$End" + std::string(s.substr(1));
      const long start = c.line();
      while (true) {
        const auto u = c.next();
        if (!u) throw IoError(file, start, "section " + shown(s) + " has no " + end + " (truncated file?)");
        if (*u == end) break;
      }
    } else {
      c.fail("expected a section such as $Nodes or $Elements, got " + shown(s));
    }
  }
  // Elements in the order of their tags (file order when the tags increase, as gmsh writes
  // them): the writer groups elements by label and keeps their order in the tags.
  order_by_tag(triangle_tags, m.triangles);
  order_by_tag(tet_tags, m.tets, &m.regions);
  return m;
}

}  // namespace tetfront::io_detail
