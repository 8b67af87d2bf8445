// `tetfront info SURFACE`: the surface checks; exit 0 only for a surface volume meshing accepts.

#include <cstdio>

#include "cli_util.hpp"
#include "tetfront/mesh/io.hpp"
#include "tetfront/mesh/surface_check.hpp"

namespace tetfront::cli {

int info(const Args& args) {
  po::options_description opts(
      "usage: tetfront info SURFACE [OPTIONS]\n\n"
      "Reads a surface (OFF, STL, OBJ, PLY, Medit .mesh, Gmsh .msh, Ani3D .frt) and checks what\n"
      "volume meshing needs: closed, edge-manifold, consistently and outward oriented, no\n"
      "duplicate vertices or triangles, no zero-area triangles, no self-intersections (exact).\n"
      "Exit status 0 only when all hold.\n\noptions");
  std::size_t max_problems = 20;
  opts.add_options()("help,h", "show this help")(
      "max-problems", po::value(&max_problems)->default_value(max_problems),
      "problems listed per kind")("quiet,q", "print only the verdict");
  po::options_description hidden;
  hidden.add_options()("surface", po::value<std::string>()->required(), "surface file");
  po::positional_options_description pos;
  pos.add("surface", 1);
  po::variables_map vm;
  if (!parse(args, opts, hidden, pos, vm)) return 0;
  const std::string file = vm["surface"].as<std::string>();
  const TriangleSoup s = read_surface(file);
  SurfaceCheckOptions o;
  o.max_problems_per_kind = max_problems;
  const SurfaceReport r = check_surface(s, o);
  if (!vm.count("quiet")) {
    std::printf("%s: %zu vertices, %zu triangles, %zu edges, %zu component%s\n", file.c_str(),
                r.n_vertices, r.n_triangles, r.n_edges, r.n_components,
                r.n_components == 1 ? "" : "s");
    if (r.enclosed_volume != 0) std::printf("enclosed volume %.17g\n", r.enclosed_volume);
    for (const SurfaceProblem& p : r.problems) std::printf("  %s: %s\n", name(p.kind), p.message.c_str());
    if (r.problems_total > r.problems.size())
      std::printf("  ... %zu problems in all\n", r.problems_total);
  }
  if (r.valid()) {
    std::printf("%s: valid: volume meshing accepts this surface\n", file.c_str());
    return 0;
  }
  std::printf("%s: invalid: %zu problem%s\n", file.c_str(), r.problems_total,
              r.problems_total == 1 ? "" : "s");
  return 1;
}

}  // namespace tetfront::cli
