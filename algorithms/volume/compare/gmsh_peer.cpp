// Gmsh's 3D Delaunay (Mesh.Algorithm3D = 1) and HXT (10) as comparison meshers: the part that
// calls Gmsh, in the peer-mesher plugin (peers.hpp; mesh_gmsh in peers.cpp checks the input and
// converts the result).
//
// Pipeline: check the soup is closed and outward (peers.cpp); initialise Gmsh (no configuration
// files, so the user's gmshrc cannot change the result); add one discrete surface holding the
// input's nodes (tags 1..N, in input order) and triangles, a surface loop on it and a volume in the
// loop (built-in kernel), synchronise, generate(3); read back every node and every 4-node tet;
// finalise. The output nodes are matched to the input's by their exact coordinates (in our runs
// Gmsh kept the input's tags, but Mesh.Renumber, on by default, allows it to renumber), tets are
// oriented with the exact orient3d, and whether the surface was kept is checked, not assumed
// (common.hpp).
//
// Traps:
// - Gmsh is a process-wide singleton, not reentrant: a mutex serialises the calls, and each call
//   initialises and finalises it, so no state (options, models) leaks from one call to the next.
// - One thread (General.NumThreads = 1, Mesh.MaxNumThreads3D = 1): with 2 threads HXT left
//   duplicated vertices (cracks) on a small cube in most runs; one thread is also deterministic.
// - Initialising turns General.Terminal on; it is set again right after (off unless verbose).
// - Errors: initialising sets General.AbortOnError = 2, so a failing API call throws; whatever
//   it throws is caught and the message taken from gmsh::logger::getLastError. A run without
//   tets is an error too.
// - HXT is not deterministic across calls in one process: on box(5), five consecutive calls gave
//   170, 172, 169, 170 and 173 vertices (the same five in every process), with one thread and
//   HXT's "reproducible" flag, which Gmsh sets. Some state survives gmsh::finalize() (not libc's
//   rand(): seeding it changes nothing). Gmsh's Delaunay is deterministic.
// - Debian's Gmsh 4.8 has no Netgen and no MMG: Mesh.Algorithm3D = 4 (Frontal) and
//   Mesh.OptimizeNetgen are not offered.
// - The size of the new tets comes from the surface (Gmsh's mesh size at the boundary nodes,
//   extended inward), so the output is about as fine as the input surface.

#include <gmsh.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "peers.hpp"

namespace tetfront {
namespace {

std::mutex gmsh_mutex;

/// Initialises Gmsh and finalises it on every way out.
struct GmshSession {
  GmshSession() { gmsh::initialize(0, nullptr, /*readConfigFiles=*/false); }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

std::string last_error() {
  std::string e;
  try {
    gmsh::logger::getLastError(e);
  } catch (...) {
  }
  return e.empty() ? "no message (set verbose = true to see Gmsh's log)" : e;
}

}  // namespace

namespace compare {

PeerRun run_gmsh(const TriangleSoup& surface, const GmshOptions& o, const std::string& who) {
  PeerRun run;
  ForeignMesh& out = run.mesh;
  {
    const std::lock_guard<std::mutex> lock(gmsh_mutex);
    const GmshSession session;
    auto fail = [&who](const std::string& what) {
      throw std::runtime_error(who + ": " + what + ": " + last_error());
    };
    try {
      gmsh::option::setNumber("General.Terminal", o.verbose ? 1 : 0);
      gmsh::option::setNumber("General.NumThreads", 1);
      gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
      gmsh::option::setNumber("Mesh.Algorithm3D", double(int(o.algorithm)));
      gmsh::option::setNumber("Mesh.Optimize", o.optimize ? 1 : 0);
      gmsh::model::add("tetfront");

      const int s = gmsh::model::addDiscreteEntity(2);
      std::vector<std::size_t> tags(surface.points.size());
      std::vector<double> coords;
      coords.reserve(3 * surface.points.size());
      for (std::size_t i = 0; i < surface.points.size(); ++i) {
        tags[i] = i + 1;
        const Point3& p = surface.points[i];
        coords.insert(coords.end(), {p.x, p.y, p.z});
      }
      gmsh::model::mesh::addNodes(2, s, tags, coords);
      std::vector<std::size_t> triangles;
      triangles.reserve(3 * surface.triangles.size());
      for (const Triangle& t : surface.triangles)
        for (VertexId v : t.v) triangles.push_back(v.index() + 1);
      gmsh::model::mesh::addElementsByType(s, /*3-node triangle*/ 2, {}, triangles);
      const int loop = gmsh::model::geo::addSurfaceLoop({s});
      gmsh::model::geo::addVolume({loop});
      gmsh::model::geo::synchronize();
    } catch (...) {
      fail("setting up the model failed");
    }

    const auto start = std::chrono::steady_clock::now();
    try {
      gmsh::model::mesh::generate(3);
    } catch (...) {
      fail("generate(3) failed");
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::vector<std::size_t> node_tags, tet_tags, tet_nodes;
    std::vector<double> node_coords, parametric;
    try {
      gmsh::model::mesh::getNodes(node_tags, node_coords, parametric, -1, -1, false, false);
      gmsh::model::mesh::getElementsByType(/*4-node tet*/ 4, tet_tags, tet_nodes);
    } catch (...) {
      fail("reading the mesh back failed");
    }
    if (tet_tags.empty()) fail("Gmsh produced no tets");

    // Node tags -> slots in out.points.
    std::size_t max_tag = 0;
    for (std::size_t t : node_tags) max_tag = std::max(max_tag, t);
    std::vector<std::uint32_t> slot(max_tag + 1, ~std::uint32_t(0));
    out.points.resize(node_tags.size());
    for (std::size_t i = 0; i < node_tags.size(); ++i) {
      slot[node_tags[i]] = std::uint32_t(i);
      out.points[i] = {node_coords[3 * i], node_coords[3 * i + 1], node_coords[3 * i + 2]};
    }
    out.tets.resize(tet_tags.size());
    for (std::size_t t = 0; t < tet_tags.size(); ++t)
      for (int k = 0; k < 4; ++k) {
        const std::size_t tag = tet_nodes[4 * t + k];
        if (tag > max_tag || slot[tag] == ~std::uint32_t(0))
          throw std::runtime_error(who + ": tet " + std::to_string(tet_tags[t]) +
                                   " refers to an unknown node " + std::to_string(tag));
        out.tets[t][k] = slot[tag];
      }
  }

  return run;
}

}  // namespace compare
}  // namespace tetfront
