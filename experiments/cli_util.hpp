// Small helpers shared by the subcommands: option parsing with Boost.Program_options, the
// quiet/progress policy.
#pragma once

#include <boost/program_options.hpp>

#include <cstdlib>
#include <iostream>
#include <string>
#include <unistd.h>

#include "commands.hpp"

namespace tetfront::cli {

namespace po = boost::program_options;

/// Parses args; prints help and returns false when --help was given.
inline bool parse(const Args& args, const po::options_description& visible,
                  const po::options_description& hidden,
                  const po::positional_options_description& positional, po::variables_map& vm) {
  po::options_description all;
  all.add(visible).add(hidden);
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  if (vm.count("help")) {
    std::cout << visible << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

/// Progress goes to a terminal only: not with --quiet, not in CI, not into a pipe or a file.
inline bool show_progress(bool quiet) {
  return !quiet && std::getenv("CI") == nullptr && ::isatty(STDERR_FILENO);
}

}  // namespace tetfront::cli
