#include "cli_command.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <iostream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"

#include <algorithm>

namespace wltcl::cli {

bool parseArguments(QCommandLineParser& parser, const QStringList& arguments,
                    const QStringList& requiredOptions) {
    parser.addHelpOption();
    if (!parser.parse(arguments)) {
        printError(parser.errorText().toStdString());
        return false;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        std::cout << parser.helpText().toStdString();
        return false;
    }
    for (const QString& option : requiredOptions) {
        if (!parser.isSet(option)) {
            printError("missing required option --" + option.toStdString());
            return false;
        }
    }
    if (!parser.positionalArguments().isEmpty()) {
        printError("unexpected argument '" + parser.positionalArguments().constFirst().toStdString() +
                   "'");
        return false;
    }
    return true;
}

std::filesystem::path outputFolder(const QCommandLineParser& parser, const QString& option) {
    const std::filesystem::path folder = parser.value(option).toStdString();
    const std::string name = "--" + option.toStdString() + " " + folder.string();
    if (std::filesystem::exists(folder) && !std::filesystem::is_directory(folder))
        throw core::InputError(name + ": is a file; give a folder (the files are written into it)");
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) throw core::InputError(name + ": cannot create the folder (" + error.message() + ")");
    return folder;
}

double numberOption(const QCommandLineParser& parser, const QString& name, double fallback, double low, double high) {
    if (!parser.isSet(name)) return fallback;
    bool ok = false;
    const double value = parser.value(name).toDouble(&ok);
    if (ok && std::isfinite(value) && value >= low && value <= high) return value;
    std::ostringstream expected;
    if (low > -1e300 && high < 1e300) expected << "a number from " << low << " to " << high;
    else expected << "a finite number";
    throw core::InputError("--" + name.toStdString() + " expects " + expected.str() + ", not '" +
                           parser.value(name).toStdString() + "'");
}

void printError(const std::string& message) {
    std::fprintf(stderr, "wltcl-cli: %s\n", message.c_str());
}

void writeOutput(const QString& path, const std::string& text) {
    if (path.isEmpty()) {
        std::cout << text << '\n';
        return;
    }
    core::writeTextAtomically(path.toStdString(), text + "\n");
}

}  // namespace wltcl::cli
