// `tetfront surface box|sphere -o OUT`: writes a built-in surface, the same the harness's `box`
// and `sphere` sources make, so that the other commands (and other meshers) can take it.

#include <cstdio>

#include "cli_util.hpp"
#include "tetfront/mesh/io.hpp"
#include "tetfront/surface/builtin.hpp"

namespace tetfront::cli {

int surface(const Args& args) {
  po::options_description opts(
      "usage: tetfront surface box|sphere -o OUT [OPTIONS]\n\n"
      "Writes a built-in surface: `box`, the unit cube with n x n squares per face split in two\n"
      "(N_F = 12 n^2, labels 1..6), or `sphere`, the unit sphere from an icosahedron subdivided\n"
      "`level` times (N_F = 20 * 4^level). The format follows OUT's extension.\n\noptions");
  int n = 10, level = 3;
  std::string out;
  opts.add_options()("help,h", "show this help")("output,o", po::value(&out)->required(),
                                                 "output surface file")(
      "n", po::value(&n)->default_value(n), "box: squares per cube edge")(
      "level", po::value(&level)->default_value(level), "sphere: subdivision level")(
      "quiet,q", "print nothing but errors");
  po::options_description hidden;
  hidden.add_options()("kind", po::value<std::string>()->required(), "box or sphere");
  po::positional_options_description pos;
  pos.add("kind", 1);
  po::variables_map vm;
  if (!parse(args, opts, hidden, pos, vm)) return 0;
  const std::string kind = vm["kind"].as<std::string>();
  TriangleSoup s;
  if (kind == "box") {
    if (n < 1 || n > 2000) throw std::invalid_argument("--n must be in [1, 2000]");
    s = make_box(n);
  } else if (kind == "sphere") {
    if (level < 0 || level > 10) throw std::invalid_argument("--level must be in [0, 10]");
    s = make_icosphere(level);
  } else {
    throw std::invalid_argument("unknown surface '" + kind + "' (known: box, sphere)");
  }
  write_surface(out, s);
  if (!vm.count("quiet"))
    std::printf("wrote %s: %zu vertices, %zu triangles\n", out.c_str(), s.points.size(),
                s.triangles.size());
  return 0;
}

}  // namespace tetfront::cli
