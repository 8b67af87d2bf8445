// tetfront: unstructured tetrahedral mesh generation. `tetfront COMMAND --help` for each command.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const tetfront::cli::Args&);
};

constexpr Command kCommands[] = {
    {"info", "check a surface: closed, manifold, oriented, no self-intersections", tetfront::cli::info},
    {"mesh", "mesh the volume bounded by a surface", tetfront::cli::mesh},
    {"check", "certify a tet mesh and report its quality", tetfront::cli::check},
    {"surface", "write a built-in surface (box, sphere) to a file", tetfront::cli::surface},
    {"run", "run an experiment config and write its tables and plot", tetfront::cli::run},
    {"selftest", "check the geometric kernel against its exact oracle", tetfront::cli::selftest},
    {"predicates", "evaluate predicates given as text lines (exact signs)",
     tetfront::cli::predicates},
};

void usage(std::ostream& os) {
  os << "usage: tetfront COMMAND [OPTIONS]\n\ncommands:\n";
  for (const auto& c : kCommands) os << "  " << c.name << "\t" << c.summary << "\n";
  os << "\n'tetfront COMMAND --help' describes each command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(std::cout);
    return 0;
  }
  const tetfront::cli::Args args(argv + 2, argv + argc);
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const std::exception& e) {
      std::cerr << "tetfront " << name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "tetfront: unknown command '" << name << "'\n\n";
  usage(std::cerr);
  return 2;
}
