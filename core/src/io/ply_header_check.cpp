#include "wltcl/core/io/ply_header_check.h"

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

std::uint64_t sizeOfType(const std::string& type) {
    static const std::map<std::string, std::uint64_t> sizes = {
        {"char", 1},   {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},  {"ushort", 2},
        {"int16", 2},  {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},  {"uint32", 4},
        {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
    const auto found = sizes.find(type);
    return found == sizes.end() ? 1 : found->second;
}

}  // namespace

void checkPlyHeader(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot open the file");
    std::string line, format;
    // Lower bounds: bytes in binary, values in ascii (a list property counts as its length field).
    std::uint64_t minimumBytes = 0, minimumValues = 0, count = 0;
    bool inElement = false;
    std::uint64_t headerBytes = 0;
    while (std::getline(in, line)) {
        headerBytes += line.size() + 1;
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "format") words >> format;
        if (keyword == "element") {
            std::string name;
            words >> name >> count;
            inElement = true;
        }
        if (keyword == "property" && inElement) {
            std::string type;
            words >> type;
            minimumBytes += count * sizeOfType(type == "list" ? (words >> type, type) : type);
            minimumValues += count;
        }
        if (keyword == "end_header") break;
    }
    const std::uint64_t available = std::filesystem::file_size(path) - std::min(headerBytes, std::filesystem::file_size(path));
    const bool ascii = format == "ascii";
    if ((ascii && available + 1 < 2 * minimumValues) || (!ascii && available < minimumBytes))
        throw InputError(path.string() + ": PLY data is truncated: " + std::to_string(available) +
                         " bytes cannot hold the elements its header declares");
}

}  // namespace wltcl::core
