// Loads the peer-mesher plugin (peers.hpp) and runs Gmsh and Netgen through it.

#include "peers.hpp"

#include <dlfcn.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#ifndef TETFRONT_PEERS_PLUGIN
#error "TETFRONT_PEERS_PLUGIN must name the peer-mesher plugin as built"
#endif

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer (TETFRONT_SANITIZE builds): Netgen's libraries register their classes for
// archiving when they are loaded (ngcore::RegisterClassForArchive) and keep the names
// __cxa_demangle returned (992 bytes in 34 blocks, from realloc), so every process that loads
// nglib "leaks". libstdc++ has no frame pointers, so the fast unwinder's stack ends there and
// Netgen's frames cannot be named: the suppression is for blocks from realloc, which our C++
// code never calls. LeakSanitizer reads this hook at start-up, before the plugin is loaded, so
// it lives here, in the program, beside the loader.
extern "C" const char* __lsan_default_suppressions() { return "leak:__interceptor_realloc\n"; }
#endif

namespace tetfront {
namespace compare {
namespace {

constexpr const char* kPluginName = "libtetfront_peers.so";

const PeerApi* load() {
  std::vector<std::filesystem::path> where;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) where.push_back(exe.parent_path().parent_path() / "lib" / kPluginName);
  where.emplace_back(TETFRONT_PEERS_PLUGIN);
  std::string tried;
  for (const std::filesystem::path& p : where) {
    if (!std::filesystem::exists(p, ec)) {
      tried += "\n  " + p.string() + ": not there";
      continue;
    }
    void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = dlerror();
      tried += "\n  " + p.string() + ": " + (e ? e : "dlopen failed");
      continue;
    }
    using Entry = const PeerApi* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "tetfront_peers_api"));
    const PeerApi* api = entry ? entry() : nullptr;
    if (!api) {
      tried += "\n  " + p.string() + ": no tetfront_peers_api";
    } else if (api->abi != kPeerAbi) {
      tried += "\n  " + p.string() + ": built for interface " + std::to_string(api->abi) +
               ", this program needs " + std::to_string(kPeerAbi);
    } else {
      return api;  // kept loaded for the life of the process
    }
    dlclose(handle);
  }
  throw std::runtime_error(std::string("the peer-mesher plugin ") + kPluginName +
                           " (Gmsh and Netgen) could not be loaded:" + tried);
}

}  // namespace

const PeerApi& peers() {
  static const PeerApi* api = load();  // a failed load throws and is tried again next time
  return *api;
}

}  // namespace compare

VolumeResult mesh_gmsh(const TriangleSoup& surface, const GmshOptions& o) {
  const std::string who =
      o.algorithm == GmshOptions::Algorithm::Hxt ? "mesh_gmsh (HXT)" : "mesh_gmsh (Delaunay)";
  compare::check_closed_outward(surface, who);
  const compare::PeerRun run = compare::peers().gmsh(surface, o, who);
  VolumeResult r = compare::to_volume_result(surface, run.mesh, who);
  r.stats["gmsh_time_s"] = run.seconds;
  return r;
}

VolumeResult mesh_netgen(const TriangleSoup& surface, const NetgenOptions& o) {
  const std::string who = "mesh_netgen";
  compare::check_closed_outward(surface, who);
  auto bad = [&who](const std::string& why) { throw std::invalid_argument(who + ": " + why); };
  if (!(o.maxh >= 0) || !std::isfinite(o.maxh)) bad("maxh must be >= 0 (0: from the input)");
  if (!(o.fineness >= 0 && o.fineness <= 1)) bad("fineness must be in [0, 1]");
  if (!(o.grading >= 0 && o.grading <= 1)) bad("grading must be in [0, 1]");
  if (o.optsteps < 0) bad("optsteps must be >= 0");
  const double maxh = o.maxh > 0 ? o.maxh : compare::mean_edge_length(surface);
  if (!(maxh > 0) || !std::isfinite(maxh)) bad("the surface has no positive mean edge length");
  const compare::PeerRun run = compare::peers().netgen(surface, o, maxh, who);
  VolumeResult r = compare::to_volume_result(surface, run.mesh, who);
  r.stats["netgen_time_s"] = run.seconds;
  r.stats["maxh"] = maxh;
  return r;
}

}  // namespace tetfront
