#pragma once

#include <string>
#include <vector>

namespace wltcl::testing {

struct CliRun {
    int exitCode = -1;
    std::string standardOutput;
    std::string standardError;
};

// Runs the built wltcl-cli with the arguments (no shell involved) and collects its output.
CliRun runCli(const std::vector<std::string>& arguments);

}  // namespace wltcl::testing
