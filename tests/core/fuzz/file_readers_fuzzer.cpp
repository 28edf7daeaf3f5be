// libFuzzer target for the readers of what a user or an integrator hands the program: the site
// file, the locator parameters, the calibration file, the board boxes, the raw sweep, and the
// PCD and PLY header checks that bound a cloud's allocation by the file's size. Whatever the bytes, a reader either returns or throws
// InputError; anything else (another exception, a crash, an out-of-bounds read, an allocation
// beyond the RSS limit) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/pcd_header_check.h"
#include "wltcl/core/io/ply_header_check.h"
#include "wltcl/core/keypoints/locator_parameters.h"
#include "wltcl/core/measurement/raw_sweep_file.h"
#include "wltcl/core/world_frame/board_boxes_file.h"
#include "wltcl/core/world_frame/site_file.h"

namespace {

using namespace wltcl::core;

template <typename Read>
void expectReadOrInputError(Read read) {
    try {
        read();
    } catch (const InputError&) {
    }
    // Any other exception escapes and libFuzzer reports it with the input.
}

// The header checks read a file: one per process, rewritten for every input, removed at exit.
std::string scratchPath(const std::string& extension) {
    return "/tmp/wltcl_fuzz_" + std::to_string(::getpid()) + "." + extension;
}

void removeScratchFiles() {
    std::remove(scratchPath("pcd").c_str());
    std::remove(scratchPath("ply").c_str());
}

void writeScratch(const std::string& path, const std::uint8_t* data, std::size_t size) {
    static const bool cleanupRegistered = std::atexit(removeScratchFiles) == 0;
    (void)cleanupRegistered;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    // The first byte picks the reader, so one corpus explores all seven.
    const std::uint8_t which = data[0] % 7;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    switch (which) {
        case 0: expectReadOrInputError([&] { parseSite(text, "fuzz.json"); }); break;
        case 1: expectReadOrInputError([&] { parseLocatorParameters(text, "fuzz.json"); }); break;
        case 4: expectReadOrInputError([&] { parseCalibration(text, "fuzz.json"); }); break;
        case 5: expectReadOrInputError([&] { parseBoardBoxes(text, "fuzz.json"); }); break;
        case 6: {
            const std::vector<unsigned char> bytes(data + 1, data + size);
            expectReadOrInputError([&] { parseRawSweep(bytes, "fuzz.raw"); });
            break;
        }
        case 2: {
            const std::string path = scratchPath("pcd");
            writeScratch(path, data + 1, size - 1);
            expectReadOrInputError([&] { checkPcdHeader(path); });
            break;
        }
        default: {
            const std::string path = scratchPath("ply");
            writeScratch(path, data + 1, size - 1);
            expectReadOrInputError([&] { checkPlyHeader(path); });
            break;
        }
    }
    return 0;
}
