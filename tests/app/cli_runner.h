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
// The same for another built program (wltcl-sim).
CliRun runProgram(const std::string& name, const std::vector<std::string>& arguments);

// A built program running beside the test (wltcl-sim): its stdout goes to a file the test can
// read while it runs; the destructor stops it with SIGTERM.
class BackgroundProgram {
public:
    BackgroundProgram(const std::string& name, const std::vector<std::string>& arguments);
    ~BackgroundProgram();
    BackgroundProgram(const BackgroundProgram&) = delete;
    BackgroundProgram& operator=(const BackgroundProgram&) = delete;

    // The first line of its output, or empty when none came within the time.
    std::string firstLine(int timeoutMs);
    // SIGTERM, then its exit code.
    int stop();

private:
    int pid_ = -1;
    std::string outPath_;
};

}  // namespace wltcl::testing
