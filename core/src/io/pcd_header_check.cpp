#include "wltcl/core/io/pcd_header_check.h"

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

// Real headers are a few hundred bytes; reading stops well before a wrong file costs memory.
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

struct PcdHeader {
    std::map<std::string, std::vector<std::string>> entries;
    std::uint64_t dataOffset = 0;
};

class HeaderChecker {
public:
    explicit HeaderChecker(const std::filesystem::path& path) : path_(path) {}

    void fail(const std::string& problem) const {
        throw InputError(path_.string() + ": invalid PCD header: " + problem);
    }

    PcdHeader read(std::ifstream& in) const {
        static const char* const known[] = {"VERSION", "FIELDS", "SIZE",      "TYPE",  "COUNT",
                                            "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
        PcdHeader header;
        std::string line;
        int number = 0;
        while (std::getline(in, line)) {
            ++number;
            if (static_cast<std::size_t>(in.tellg()) > kMaxHeaderBytes)
                fail("no DATA line in the first 64 KiB");
            if (line.empty() || line[0] == '#') continue;
            std::istringstream words(line);
            std::string key;
            words >> key;
            bool isKnown = false;
            for (const char* name : known) isKnown = isKnown || key == name;
            if (!isKnown)
                fail("line " + std::to_string(number) + ": '" + key + "' is not a PCD keyword");
            auto& values = header.entries[key];
            for (std::string word; words >> word;) values.push_back(word);
            if (key == "DATA") {
                header.dataOffset = static_cast<std::uint64_t>(in.tellg());
                return header;
            }
        }
        fail("no DATA line");
        return header;
    }

    const std::vector<std::string>& require(const PcdHeader& header, const std::string& key) const {
        const auto found = header.entries.find(key);
        if (found == header.entries.end() || found->second.empty())
            fail("missing " + key + " line");
        return found->second;
    }

    std::uint64_t count(const PcdHeader& header, const std::string& key) const {
        const auto& values = require(header, key);
        try {
            std::size_t used = 0;
            const long long value = std::stoll(values[0], &used);
            if (used == values[0].size() && value >= 0) return static_cast<std::uint64_t>(value);
        } catch (const std::exception&) {
        }
        fail(key + " must be a non-negative integer, not '" + values[0] + "'");
        return 0;
    }

    // Bytes per point, from SIZE x COUNT; checks that the per-field lists agree.
    std::uint64_t pointStep(const PcdHeader& header) const {
        const auto& fields = require(header, "FIELDS");
        const auto& sizes = require(header, "SIZE");
        const auto& types = require(header, "TYPE");
        const auto counts = header.entries.count("COUNT") ? header.entries.at("COUNT")
                                                          : std::vector<std::string>(fields.size(), "1");
        if (sizes.size() != fields.size() || types.size() != fields.size() ||
            counts.size() != fields.size())
            fail("FIELDS, SIZE, TYPE and COUNT must list the same number of entries (FIELDS has " +
                 std::to_string(fields.size()) + ")");
        std::uint64_t step = 0;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (sizes[i] != "1" && sizes[i] != "2" && sizes[i] != "4" && sizes[i] != "8")
                fail("SIZE of field '" + fields[i] + "' must be 1, 2, 4 or 8, not '" + sizes[i] + "'");
            if (types[i] != "I" && types[i] != "U" && types[i] != "F")
                fail("TYPE of field '" + fields[i] + "' must be I, U or F, not '" + types[i] + "'");
            std::uint64_t fieldCount = 0;
            try {
                fieldCount = std::stoull(counts[i]);
            } catch (const std::exception&) {
                fail("COUNT of field '" + fields[i] + "' must be a positive integer");
            }
            if (fieldCount == 0 || fieldCount > 4096)
                fail("COUNT of field '" + fields[i] + "' must be between 1 and 4096");
            step += std::stoull(sizes[i]) * fieldCount;
        }
        return step;
    }

private:
    std::filesystem::path path_;
};

}  // namespace

void checkPcdHeader(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot open the file");
    const HeaderChecker checker(path);
    const PcdHeader header = checker.read(in);

    const std::uint64_t step = checker.pointStep(header);
    const std::uint64_t width = checker.count(header, "WIDTH");
    const std::uint64_t height = header.entries.count("HEIGHT") ? checker.count(header, "HEIGHT") : 1;
    const std::uint64_t points = checker.count(header, "POINTS");
    if (width == 0 || height == 0 || points == 0) checker.fail("the cloud has no points");
    if (width > (1ull << 32) || height > (1ull << 32) || points != width * height)
        checker.fail("POINTS (" + std::to_string(points) + ") must equal WIDTH x HEIGHT (" +
                     std::to_string(width) + " x " + std::to_string(height) + ")");

    const std::string& encoding = header.entries.at("DATA").empty() ? std::string()
                                                                     : header.entries.at("DATA")[0];
    const std::uint64_t fileSize = std::filesystem::file_size(path);
    const std::uint64_t available = fileSize - header.dataOffset;
    if (encoding == "ascii") {
        // Every value takes at least a digit and a separator: a header that declares more points
        // than the file can hold would have the reader reserve memory for all of them (a 160-byte
        // file declaring 10^8 points took 1.2 GB).
        const std::uint64_t values = header.entries.at("FIELDS").size();
        if (available + 1 < points * values * 2)
            checker.fail("ascii data is truncated: " + std::to_string(available) + " bytes cannot hold " +
                         std::to_string(points) + " points of " + std::to_string(values) + " values");
        return;
    }
    if (encoding == "binary") {
        if (available < points * step)
            checker.fail("binary data is truncated: " + std::to_string(available) + " bytes for " +
                         std::to_string(points) + " points of " + std::to_string(step) + " bytes");
        return;
    }
    if (encoding == "binary_compressed") {
        std::uint32_t sizes[2] = {0, 0};
        in.seekg(static_cast<std::streamoff>(header.dataOffset));
        in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
        if (!in || available < 8 + std::uint64_t{sizes[0]})
            checker.fail("compressed data is truncated");
        if (std::uint64_t{sizes[1]} != points * step)
            checker.fail("compressed data unpacks to " + std::to_string(sizes[1]) +
                         " bytes, but the header needs " + std::to_string(points * step));
        return;
    }
    checker.fail("DATA must be ascii, binary or binary_compressed, not '" + encoding + "'");
}

}  // namespace wltcl::core
