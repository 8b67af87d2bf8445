// Netgen's volume mesher (advancing front with Delaunay start-up, then optimisation), through
// nglib, as a comparison mesher: the part that calls Netgen, in the peer-mesher plugin
// (peers.hpp; mesh_netgen in peers.cpp checks the input and the options and converts the
// result).
//
// Pipeline: check the soup is closed and outward (peers.cpp); Ng_Init; a new mesh; the input's
// points (Ng_AddPoint, 1-based, so point i + 1 is input point i) and triangles
// (Ng_AddSurfaceElement); Ng_GenerateVolumeMesh with Ng_Meshing_Parameters (maxh from the input's
// mean edge length unless given); read back the points and tets; Ng_DeleteMesh, Ng_Exit. The output
// is matched to the input by exact coordinates, tets are oriented with the exact orient3d and
// whether the surface was kept is checked, not assumed (common.hpp).
//
// Traps:
// - Orientation: nglib takes the surface elements as we have them, outward (its surface
//   elements get domain 1 inside, 0 outside). Given inward it does not report an error: it
//   loops until it throws ngcore::Exception("Stop meshing since too many attempts"). Its tets
//   come out negatively oriented in our convention; they are swapped (stats "swapped_tets").
// - Netgen keeps global state (the current mesh, parameters, message streams): a mutex
//   serialises the calls.
// - It prints its progress on stdout. nglib has no switch for that; the verbosity is Netgen's
//   global netgen::printmessage_importance (libmesh.so, declared in Netgen's msghandl.hpp,
//   which libnglib-dev does not ship): set to 0 for the call unless verbose, then restored.
// - Failures come as an Ng_Result or as an exception (ngcore::Exception, a std::exception).
// - Include <netgen/nglib.h> inside namespace nglib { }: it declares global names (Ng_Mesh, ...).
//   Do not use Netgen's CMake config (it pulls MPI, Python and METIS); find_library instead.

#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>

#include "peers.hpp"

namespace nglib {
#include <netgen/nglib.h>
}

namespace netgen {
extern int printmessage_importance;  // libmesh.so: messages of higher importance are printed
}

// (The LeakSanitizer suppression for nglib's start-up blocks is in peers.cpp, the loader.)

namespace tetfront {
namespace {

std::mutex netgen_mutex;

const char* result_name(nglib::Ng_Result r) {
  switch (r) {
    case nglib::NG_OK: return "ok";
    case nglib::NG_ERROR: return "error";
    case nglib::NG_SURFACE_INPUT_ERROR: return "surface input error";
    case nglib::NG_VOLUME_FAILURE: return "volume meshing failed";
    case nglib::NG_STL_INPUT_ERROR: return "STL input error";
    case nglib::NG_SURFACE_FAILURE: return "surface meshing failed";
    case nglib::NG_FILE_NOT_FOUND: return "file not found";
  }
  return "unknown result";
}

/// Ng_Init and a new mesh; the mesh deleted, Ng_Exit and the message level restored on every
/// way out.
class NetgenSession {
 public:
  explicit NetgenSession(bool verbose) : importance_(netgen::printmessage_importance) {
    nglib::Ng_Init();
    if (!verbose) netgen::printmessage_importance = 0;
    mesh_ = nglib::Ng_NewMesh();
  }
  ~NetgenSession() {
    if (mesh_) nglib::Ng_DeleteMesh(mesh_);
    nglib::Ng_Exit();
    netgen::printmessage_importance = importance_;
  }
  NetgenSession(const NetgenSession&) = delete;
  NetgenSession& operator=(const NetgenSession&) = delete;
  nglib::Ng_Mesh* mesh() const { return mesh_; }

 private:
  int importance_;
  nglib::Ng_Mesh* mesh_ = nullptr;
};

}  // namespace

namespace compare {

PeerRun run_netgen(const TriangleSoup& surface, const NetgenOptions& o, double maxh,
                   const std::string& who) {
  PeerRun run;
  ForeignMesh& out = run.mesh;
  {
    const std::lock_guard<std::mutex> lock(netgen_mutex);
    const NetgenSession session(o.verbose);
    nglib::Ng_Mesh* mesh = session.mesh();
    for (const Point3& p : surface.points) {
      double x[3] = {p.x, p.y, p.z};
      nglib::Ng_AddPoint(mesh, x);
    }
    for (const Triangle& t : surface.triangles) {
      int pi[3] = {int(t.v[0].index()) + 1, int(t.v[1].index()) + 1, int(t.v[2].index()) + 1};
      nglib::Ng_AddSurfaceElement(mesh, nglib::NG_TRIG, pi);
    }
    nglib::Ng_Meshing_Parameters mp;
    mp.maxh = maxh;
    mp.fineness = o.fineness;
    mp.grading = o.grading;
    mp.optsteps_3d = o.optsteps;
    mp.optvolmeshenable = o.optsteps > 0 ? 1 : 0;

    const auto start = std::chrono::steady_clock::now();
    nglib::Ng_Result result = nglib::NG_OK;
    try {
      result = nglib::Ng_GenerateVolumeMesh(mesh, &mp);
    } catch (const std::exception& e) {
      throw std::runtime_error(who + ": Ng_GenerateVolumeMesh failed: " + e.what());
    } catch (...) {
      throw std::runtime_error(who +
                               ": Ng_GenerateVolumeMesh failed (unknown exception)");
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (result != nglib::NG_OK)
      throw std::runtime_error(who + ": Ng_GenerateVolumeMesh: " +
                               result_name(result));

    const int np = nglib::Ng_GetNP(mesh), ne = nglib::Ng_GetNE(mesh);
    if (ne <= 0) throw std::runtime_error(who + ": Netgen produced no tets");
    out.points.resize(std::size_t(np));
    for (int i = 0; i < np; ++i) {
      double x[3];
      nglib::Ng_GetPoint(mesh, i + 1, x);
      out.points[std::size_t(i)] = {x[0], x[1], x[2]};
    }
    out.tets.resize(std::size_t(ne));
    for (int e = 0; e < ne; ++e) {
      int pi[10];  // room for any element type, though only tets are expected
      const nglib::Ng_Volume_Element_Type type = nglib::Ng_GetVolumeElement(mesh, e + 1, pi);
      if (type != nglib::NG_TET)
        throw std::runtime_error(who + ": element " + std::to_string(e + 1) +
                                 " is not a tet (type " + std::to_string(int(type)) + ")");
      for (int k = 0; k < 4; ++k) {
        if (pi[k] < 1 || pi[k] > np)
          throw std::runtime_error(who + ": element " + std::to_string(e + 1) +
                                   " refers to point " + std::to_string(pi[k]));
        out.tets[std::size_t(e)][k] = std::uint32_t(pi[k] - 1);
      }
    }
  }

  return run;
}

}  // namespace compare
}  // namespace tetfront
