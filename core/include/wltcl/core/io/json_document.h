#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {

// The one way our files are read as JSON: every parse error (bad syntax, a number like 1e999
// that does not fit) becomes an InputError that names the source.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);
// The same for a file; `what` names it for the error when it cannot be opened ("site file").
nlohmann::json readJsonFile(const std::filesystem::path& path, const std::string& what);

// A text field: the fallback when absent, an InputError naming the source and the key when it
// is there but not text.
std::string optionalText(const nlohmann::json& document, const char* key, const std::string& fallback,
                         const std::string& source);

// Runs read(document reader); a type or range error nlohmann throws inside (a field of the wrong
// kind that a reader did not check) becomes an InputError naming the source, never a crash.
template <typename Read>
auto guardJsonRead(const std::string& source, Read&& read) -> decltype(read()) {
    try {
        return std::forward<Read>(read)();
    } catch (const nlohmann::json::exception& error) {
        throw InputError(source + ": a field has the wrong type or value (" + error.what() + ")");
    }
}

}  // namespace wltcl::core
