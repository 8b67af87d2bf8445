// The subcommands of `tetfront`. Each takes the arguments after its name and returns the exit
// status; errors are reported on stderr.
#pragma once

#include <string>
#include <vector>

namespace tetfront::cli {

using Args = std::vector<std::string>;

int selftest(const Args& args);
int info(const Args& args);
int check(const Args& args);
int mesh(const Args& args);
int run(const Args& args);
int predicates(const Args& args);
int surface(const Args& args);

}  // namespace tetfront::cli
