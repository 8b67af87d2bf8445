// `tetfront predicates [FILE]`: exact signs of predicates given one per line, e.g.
//   orient3d 0 0 0  1 0 0  0 1 0  0x1p-60 0 1e-300
// Numbers are read with strtod (decimal, correctly rounded, or hexadecimal floats, exact).

#include <boost/program_options.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "commands.hpp"
#include "tetfront/kernel/predicates.hpp"

namespace tetfront::cli {
namespace po = boost::program_options;

namespace {

const std::map<std::string, int> kArity = {
    {"orient2d", 6}, {"orient3d", 12}, {"incircle", 8}, {"insphere", 15}, {"insphere_sos", 15}};

Sign evaluate(const std::string& name, const std::vector<double>& v) {
  auto p2 = [&](int i) { return Point2{v[2 * i], v[2 * i + 1]}; };
  auto p3 = [&](int i) { return Point3{v[3 * i], v[3 * i + 1], v[3 * i + 2]}; };
  if (name == "orient2d") return orient2d(p2(0), p2(1), p2(2));
  if (name == "orient3d") return orient3d(p3(0), p3(1), p3(2), p3(3));
  if (name == "incircle") return incircle(p2(0), p2(1), p2(2), p2(3));
  if (name == "insphere") return insphere(p3(0), p3(1), p3(2), p3(3), p3(4));
  return insphere_sos(p3(0), p3(1), p3(2), p3(3), p3(4));
}

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void run(std::istream& in, const std::string& file, std::ostream& out) {
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string name;
    if (!(words >> name)) continue;
    auto where = [&] { return file + ":" + std::to_string(lineno) + ": "; };
    const auto arity = kArity.find(name);
    if (arity == kArity.end())
      throw InputError(where() + "unknown predicate '" + name +
                       "' (orient2d, orient3d, incircle, insphere, insphere_sos)");
    std::vector<double> v;
    for (std::string w; words >> w;) {
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(w.c_str(), &end);
      if (end == w.c_str() || *end != '\0')
        throw InputError(where() + "not a number: '" + w + "'");
      if (!std::isfinite(x)) throw InputError(where() + "not a finite double: '" + w + "'");
      v.push_back(x);
    }
    if (static_cast<int>(v.size()) != arity->second)
      throw InputError(where() + name + " takes " + std::to_string(arity->second) +
                       " coordinates, got " + std::to_string(v.size()));
    out << to_int(evaluate(name, v)) << "\n";
  }
}

}  // namespace

int predicates(const Args& args) {
  po::options_description opts(
      "usage: tetfront predicates [FILE]\n\n"
      "Reads lines 'NAME x1 y1 [z1] x2 ...' (from FILE, or standard input when FILE is absent or\n"
      "'-') and prints the exact sign of each, -1, 0 or 1, one per line. NAME is orient2d (3 2D\n"
      "points), orient3d (4 3D points), incircle (4 2D points), insphere or insphere_sos (5 3D\n"
      "points). Conventions are CGAL's: orient3d > 0 for a positively oriented tetrahedron,\n"
      "insphere > 0 when the fifth point is inside. '#' starts a comment.\n\noptions");
  opts.add_options()("help,h", "show this help");
  po::options_description hidden;
  hidden.add_options()("file", po::value<std::string>()->default_value("-"), "input file");
  po::options_description all;
  all.add(opts).add(hidden);
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return 0;
  }
  po::notify(vm);
  const std::string file = vm["file"].as<std::string>();
  std::ostringstream out;  // all or nothing: no partial output on a bad line
  try {
    if (file == "-") {
      run(std::cin, "<stdin>", out);
    } else {
      std::ifstream in(file);
      if (!in) throw InputError(file + ": cannot open");
      run(in, file, out);
    }
  } catch (const InputError& e) {
    std::cerr << "tetfront predicates: " << e.what() << "\n";
    return 1;
  }
  std::cout << out.str();
  return 0;
}

}  // namespace tetfront::cli
