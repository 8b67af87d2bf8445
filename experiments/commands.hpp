// The subcommands of `tetfront`. Each takes the arguments after its name and returns the exit
// status; errors are reported on stderr.
#pragma once

#include <string>
#include <vector>

namespace tetfront::cli {

using Args = std::vector<std::string>;

int selftest(const Args& args);
int predicates(const Args& args);

}  // namespace tetfront::cli
