#include "cli_command.h"

#include <cstdio>
#include <iostream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/io/json_document.h"

#include <algorithm>

namespace wltcl::cli {

std::vector<core::SelectionRegion> readBoxFile(const std::string& path) {
    const nlohmann::json document = core::readJsonFile(path, "board boxes file");
    const char* key = document.is_object() && document.contains("reflector_boxes") ? "reflector_boxes" : "boxes";
    if (!document.is_object() || !document.contains(key) || !document[key].is_array())
        throw core::InputError(path + ": field 'boxes' must be a list of [x0, y0, z0, x1, y1, z1]");
    std::vector<core::SelectionRegion> regions;
    for (std::size_t i = 0; i < document[key].size(); ++i) {
        const auto& box = document[key][i];
        if (!box.is_array() || box.size() != 6 || !std::all_of(box.begin(), box.end(), [](const auto& v) { return v.is_number(); }))
            throw core::InputError(path + ": " + key + "[" + std::to_string(i) + "] must be [x0, y0, z0, x1, y1, z1]");
        const Eigen::Vector3d low(box[0].get<double>(), box[1].get<double>(), box[2].get<double>());
        const Eigen::Vector3d high(box[3].get<double>(), box[4].get<double>(), box[5].get<double>());
        // A site made in the GUI keeps no boxes: they were drawn in the view's frame, not the platform's.
        if (low.isZero() && high.isZero())
            throw core::InputError(path + ": " + key + "[" + std::to_string(i) +
                                   "] is empty (a site made in the GUI keeps no boxes); give a boxes file");
        regions.push_back(core::SelectionRegion::box(low, high));
    }
    return regions;
}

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
