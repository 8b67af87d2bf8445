// `tetfront check MESH [--surface SURFACE]`: the validity certificate and the quality report.

#include <cstdio>
#include <stdexcept>

#include "cli_util.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/mesh/io.hpp"

namespace tetfront::cli {

void print_quality(const QualityReport& q) {
  std::printf("N_V %zu, N_T %zu, q_min %.4g, q_mean %.4g, dihedral angles %.3g..%.4g degrees\n",
              q.n_vertices, q.n_tets, q.q_min, q.q_mean, q.min_dihedral_deg, q.max_dihedral_deg);
  std::printf("  q > 1e-1 %zu, 1e-2 %zu, 1e-3 %zu, 1e-4 %zu, 1e-5 %zu, 1e-6 %zu, 1e-7 %zu, 1e-8 %zu\n",
              q.above[0], q.above[1], q.above[2], q.above[3], q.above[4], q.above[5], q.above[6],
              q.above[7]);
}

int check(const Args& args) {
  po::options_description opts(
      "usage: tetfront check MESH [--surface SURFACE] [OPTIONS]\n\n"
      "Certifies a tet mesh (Medit .mesh or Gmsh .msh): every tet positively oriented (exact),\n"
      "every interior face shared by two tets from opposite sides, the boundary exactly the\n"
      "surface's triangles (bit for bit), the volumes summing to the enclosed volume (1e-12).\n"
      "Without --surface the mesh's own boundary triangles are the surface (or, if the file has\n"
      "none, its boundary faces). With --refinement the boundary need only refine the surface:\n"
      "every boundary face on one surface triangle (within 1e-10 of the diagonal), the faces\n"
      "on each triangle covering its area (the meshes `tetfront mesh --split-surface` writes).\n"
      "Prints the quality report; exit status 1 for an invalid mesh.\n\n"
      "options");
  opts.add_options()("help,h", "show this help")("surface,s", po::value<std::string>(),
                                                  "the surface the mesh must keep")(
      "refinement", "with --surface: the boundary may refine the surface at Steiner points")(
      "quiet,q", "print only the verdict");
  po::options_description hidden;
  hidden.add_options()("mesh", po::value<std::string>()->required(), "mesh file");
  po::positional_options_description pos;
  pos.add("mesh", 1);
  po::variables_map vm;
  if (!parse(args, opts, hidden, pos, vm)) return 0;
  const std::string file = vm["mesh"].as<std::string>();
  const TetMesh m = read_volume(file);
  TriangleSoup surface;
  if (vm.count("surface")) {
    surface = read_surface(vm["surface"].as<std::string>());
  } else if (!m.boundary.empty()) {
    surface.points = m.points;
    surface.triangles = m.boundary;
  } else {
    surface = boundary_of(m);
  }
  if (vm.count("refinement") && !vm.count("surface"))
    throw std::invalid_argument("--refinement needs --surface");
  const Certificate c = vm.count("refinement") ? certify_refinement(m, surface) : certify(m, surface);
  if (!vm.count("quiet")) {
    print_quality(quality_report(m));
    std::printf("volume %.17g, enclosed %.17g, relative difference %.3g\n", c.volume,
                c.enclosed_volume, c.volume_error);
    if (vm.count("refinement"))
      std::printf("%zu surface triangles split by Steiner points on them\n", c.split_triangles);
    for (const auto& p : c.problems) std::printf("  %s\n", p.c_str());
  }
  std::printf("%s: %s\n", file.c_str(), c.valid ? "valid" : "INVALID");
  return c.valid ? 0 : 1;
}

}  // namespace tetfront::cli
