#include "wltcl/core/io/json_document.h"

#include <fstream>
#include <sstream>

namespace wltcl::core {

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& error) {
        throw InputError(source + ": not valid JSON (" + error.what() + ")");
    }
}

nlohmann::json readJsonFile(const std::filesystem::path& path, const std::string& what) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
        throw InputError(path.string() + ": is a folder, not a " + what);
    std::ifstream in(path);
    if (!in) throw InputError(path.string() + ": cannot open the " + what);
    std::stringstream text;
    text << in.rdbuf();
    return parseJsonText(text.str(), path.string());
}

std::string optionalText(const nlohmann::json& document, const char* key, const std::string& fallback,
                         const std::string& source) {
    if (!document.is_object() || !document.contains(key)) return fallback;
    const auto& value = document[key];
    if (!value.is_string()) throw InputError(source + ": field '" + key + "' must be text, not " + value.dump());
    return value.get<std::string>();
}

}  // namespace wltcl::core
