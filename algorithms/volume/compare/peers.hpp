// The peer meshers that bring large libraries with them live in a plugin, libtetfront_peers.so,
// loaded on first use. Gmsh and Netgen pull in some 100 shared libraries (OpenCASCADE, MPI,
// Python, X11, FLTK, ...): linked into every program, the dynamic loader's symbol look-ups over
// all of them took about 250 ms at each start, `tetfront --help` included.
//
// The plugin holds only what talks to those libraries: it takes the input soup and returns the
// foreign mesh in the peer's own numbering. The input checks and the conversion to a
// VolumeResult (common.hpp) stay in tetfront_volume, so the plugin refers to no tetfront
// symbol (it is linked with --no-undefined) and no tetfront state exists twice.
#pragma once

#include <string>

#include "common.hpp"
#include "tetfront/volume/gmsh_mesher.hpp"
#include "tetfront/volume/netgen_mesher.hpp"

namespace tetfront::compare {

/// A peer's mesh and the seconds its own meshing call took.
struct PeerRun {
  ForeignMesh mesh;
  double seconds = 0;
};

/// Bumped whenever PeerApi or the types it passes change: a plugin of another build is refused.
inline constexpr int kPeerAbi = 1;

struct PeerApi {
  int abi;
  /// Gmsh's Delaunay or HXT on the (checked) surface; `who` prefixes the error messages.
  PeerRun (*gmsh)(const TriangleSoup& surface, const GmshOptions& options, const std::string& who);
  /// Netgen on the (checked) surface with the options checked and the mesh size maxh > 0.
  PeerRun (*netgen)(const TriangleSoup& surface, const NetgenOptions& options, double maxh,
                    const std::string& who);
};

/// The plugin's own functions (gmsh_peer.cpp, netgen_peer.cpp), reached through peers().
PeerRun run_gmsh(const TriangleSoup& surface, const GmshOptions& options, const std::string& who);
PeerRun run_netgen(const TriangleSoup& surface, const NetgenOptions& options, double maxh,
                   const std::string& who);

/// The plugin's table, loaded once: from ../lib/ beside the running program, else from the
/// build tree it was built in. Throws std::runtime_error saying where it looked and why not.
const PeerApi& peers();

}  // namespace tetfront::compare

/// The plugin's one entry point.
extern "C" const tetfront::compare::PeerApi* tetfront_peers_api();
