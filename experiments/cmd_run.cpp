// `tetfront run CONFIG`: an experiment from a config file, written to results/NAME/.

#include <cstdio>

#include "cli_util.hpp"
#include "tetfront/pipeline/experiment.hpp"

namespace tetfront::cli {

int run(const Args& args) {
  po::options_description opts(
      "usage: tetfront run CONFIG.toml [OPTIONS]\n\n"
      "Runs the experiment a config file describes (source, mesher, sweeps, repeats; see\n"
      "experiments/configs/) and writes table.md, table.csv, quality.csv and quality.png to\n"
      "results/NAME/ (or --out). The whole config is checked before the first run.\n\noptions");
  std::string out;
  opts.add_options()("help,h", "show this help")("out,o", po::value(&out),
                                                  "output folder (default results/NAME)")(
      "quiet,q", "no progress, print only the files written");
  po::options_description hidden;
  hidden.add_options()("config", po::value<std::string>()->required(), "config file");
  po::positional_options_description pos;
  pos.add("config", 1);
  po::variables_map vm;
  if (!parse(args, opts, hidden, pos, vm)) return 0;
  const Experiment e = load_experiment(vm["config"].as<std::string>());
  RunOptions o;
  o.progress = show_progress(vm.count("quiet") > 0);
  const auto records = run_experiment(e, o);
  const auto files = write_results(e, records, out.empty() ? "results/" + e.name : out);
  for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
  std::size_t invalid = 0;
  for (const auto& r : records) invalid += !r.valid;
  if (invalid) {
    std::fprintf(stderr, "tetfront run: %zu of %zu results failed the certificate\n", invalid,
                 records.size());
    return 1;
  }
  return 0;
}

}  // namespace tetfront::cli
