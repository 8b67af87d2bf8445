// `tetfront mesh IN -o OUT`: surface in, certified tet mesh out.

#include <chrono>
#include <cstdio>

#include "cli_util.hpp"
#include "tetfront/mesh/atomic_file.hpp"
#include "tetfront/mesh/certificate.hpp"
#include "tetfront/mesh/io.hpp"
#include "tetfront/mesh/surface_check.hpp"
#include "tetfront/pipeline/experiment.hpp"
#include "tetfront/volume/result.hpp"

namespace tetfront::cli {

void print_quality(const QualityReport& q);

int mesh(const Args& args) {
  po::options_description opts(
      "usage: tetfront mesh IN -o OUT [OPTIONS]\n\n"
      "Meshes the volume bounded by the surface IN and writes the tet mesh to OUT (.mesh, .vtu,\n"
      "or .msh, by extension). The surface must pass `tetfront info`; the result must pass the\n"
      "certificate, or nothing is written.\n\noptions");
  std::string out, mesher = "aft+delaunay", config, leftover, stats;
  double coarsening = 0;
  opts.add_options()("help,h", "show this help")("output,o", po::value(&out)->required(),
                                                  "output mesh file")(
      "mesher,m", po::value(&mesher)->default_value(mesher),
      "volume mesher strategy: aft+delaunay (the AFT, then the Delaunay method on what it left;\n"
      "keeps the surface), aft (alone; may leave a front), delaunay (alone), cgal-mesh3\n"
      "(remeshes the surface), or the comparison meshers that keep it: gmsh-delaunay, gmsh-hxt,\n"
      "netgen, tetgen")(
      "config,c", po::value(&config), "TOML file with a [mesher] table of options")(
      "coarsening,k", po::value(&coarsening), "aft, aft+delaunay: the coarsening factor k >= 1")(
      "leftover", po::value(&leftover),
      "aft: write the front it could not mesh (OFF; empty when closed) and accept a partial mesh")(
      "stats", po::value(&stats), "write the mesher's statistics as JSON")(
      "split-surface",
      "aft+delaunay: where no attempt keeps the surface, write the valid mesh whose boundary\n"
      "refines it at the Steiner points left on it (certified as a refinement) instead of\n"
      "failing")(
      "quiet,q", "print nothing but errors");
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>()->required(), "surface file");
  po::positional_options_description pos;
  pos.add("input", 1);
  po::variables_map vm;
  if (!parse(args, opts, hidden, pos, vm)) return 0;
  const bool quiet = vm.count("quiet") > 0;
  const std::string in = vm["input"].as<std::string>();
  format_of(out);  // an unknown output format fails before any work
  std::vector<std::pair<std::string, ParamValue>> overrides;
  if (vm.count("coarsening")) overrides.emplace_back("coarsening", ParamValue{coarsening});
  if (vm.count("split-surface")) overrides.emplace_back("split_surface", ParamValue{true});
  const VolumeStage stage = load_mesher(config, mesher, overrides);
  const TriangleSoup surface = read_surface(in);
  const SurfaceReport r = check_surface(surface);
  if (!r.valid()) {
    std::fprintf(stderr, "tetfront mesh: %s cannot be meshed (%zu problems):\n", in.c_str(),
                 r.problems_total);
    for (std::size_t i = 0; i < r.problems.size() && i < 10; ++i)
      std::fprintf(stderr, "  %s: %s\n", name(r.problems[i].kind), r.problems[i].message.c_str());
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const VolumeResult result = stage(surface);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Certificate c = certify_result(result, surface);
  const bool partial_ok = !leftover.empty();
  if (!c.valid || (!result.leftover.triangles.empty() && !partial_ok)) {
    std::fprintf(stderr, "tetfront mesh: the %s result is not a valid mesh of %s; nothing written\n",
                 mesher.c_str(), in.c_str());
    for (const auto& p : c.problems) std::fprintf(stderr, "  %s\n", p.c_str());
    if (!result.leftover.triangles.empty())
      std::fprintf(stderr, "  %zu front faces left unmeshed (--leftover FILE accepts a partial mesh)\n",
                   result.leftover.triangles.size());
    return 1;
  }
  write_volume(out, result.mesh);
  if (partial_ok) write_surface(leftover, result.leftover);
  if (!stats.empty())
    write_file_atomically(stats, [&](std::ostream& os) {
      os << "{\n  \"mesher\": \"" << mesher << "\",\n  \"seconds\": " << secs;
      os.precision(17);
      for (const auto& [k, v] : result.stats)
        if (k != "seconds") os << ",\n  \"" << k << "\": " << v;  // once: the wall time above
      os << "\n}\n";
    });
  if (result.surface_split)  // said even with --quiet: the boundary is not the input's
    std::fprintf(stderr,
                 "tetfront mesh: %s: the surface is split: %zu of its triangles are refined at "
                 "Steiner points left on them\n",
                 out.c_str(), c.split_triangles);
  if (!quiet) {
    std::printf("%s: %zu tets in %.3g s%s, %zu front faces left\n", out.c_str(),
                result.mesh.tets.size(), secs,
                result.surface_kept ? "" : result.surface_split ? " (surface split)" : " (surface not kept)",
                result.leftover.triangles.size());
    print_quality(quality_report(result.mesh));
  }
  return 0;
}

}  // namespace tetfront::cli
