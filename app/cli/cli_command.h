#pragma once

#include <filesystem>

#include <QCommandLineParser>
#include <QStringList>

#include <functional>
#include <string>
#include <vector>

#include "wltcl/core/world_frame/board_boxes_file.h"

namespace wltcl::cli {

// Exit codes of wltcl-cli, a contract with the scripts that call it.
// kFailure: a device failed or a scan was aborted (the reason on stderr).
enum ExitCode : int { kSuccess = 0, kFailure = 1, kBadInput = 2, kNotFound = 3 };

struct CliCommand {
    const char* name;
    const char* summary;
    // Receives the arguments after the command name; returns an ExitCode.
    std::function<int(const QStringList& arguments)> run;
};

// Parses arguments (the command name first) with the options already added to parser. On a
// parse error or a missing required option it prints one line to stderr and returns false.
bool parseArguments(QCommandLineParser& parser, const QStringList& arguments,
                    const QStringList& requiredOptions);

// Prints "wltcl-cli: <message>" as one line on stderr.
void printError(const std::string& message);

// The folder an --out option names, created when missing; an InputError that names the option
// when it is a file or cannot be created.
std::filesystem::path outputFolder(const QCommandLineParser& parser, const QString& option = QStringLiteral("out"));


// The number an option names, `fallback` when it is not given; an InputError naming the option,
// the range and what was given when it is not a number in [low, high] (Qt reads "nan" and "inf"
// as numbers; no option of ours means them).
double numberOption(const QCommandLineParser& parser, const QString& name, double fallback,
                    double low = -1e300, double high = 1e300);

// Writes text to the file atomically, or to stdout when path is empty.
void writeOutput(const QString& path, const std::string& text);

int runInfo(const QStringList& arguments);
int runLocate(const QStringList& arguments);
int runDataset(const QStringList& arguments);
int runEval(const QStringList& arguments);
int runSiteEval(const QStringList& arguments);
int runSite(const QStringList& arguments);
int runCalibrate(const QStringList& arguments);
int runAssemble(const QStringList& arguments);
int runSimulateCalibration(const QStringList& arguments);
int runPlc(const QStringList& arguments);
int runScan(const QStringList& arguments);
int runLidar(const QStringList& arguments);

}  // namespace wltcl::cli
