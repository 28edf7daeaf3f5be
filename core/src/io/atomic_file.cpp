#include "wltcl/core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

std::filesystem::path temporaryNameFor(const std::filesystem::path& target) {
    std::random_device entropy;
    auto name = target.filename().string() + ".tmp-" + std::to_string(entropy());
    return target.parent_path() / name;
}

// rename() alone is atomic but not durable; fsync makes the content reach the disk first, and
// is where a full disk or an I/O error shows on file systems that allocate late. Empty when done,
// else the system's reason.
std::string flushToDisk(const std::filesystem::path& path) {
    const int descriptor = ::open(path.c_str(), O_RDONLY);
    if (descriptor < 0) return std::strerror(errno);
    const int result = ::fsync(descriptor);
    const int fsyncError = errno;
    ::close(descriptor);
    return result == 0 ? std::string() : std::strerror(fsyncError);
}

// The rename itself is durable only once the folder's entry is on the disk (a power cut after
// the rename could otherwise bring back the old file, or none). Best effort: some file systems
// refuse fsync on a folder, and the new content is complete either way.
void flushFolder(const std::filesystem::path& folder) {
    const int descriptor = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (descriptor < 0) return;
    ::fsync(descriptor);
    ::close(descriptor);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(const std::filesystem::path&)>& writer,
                         bool keepPrevious) {
    const auto folder = target.parent_path().empty() ? std::filesystem::path(".")
                                                     : target.parent_path();
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (!std::filesystem::is_directory(folder))
        throw InputError(target.string() + ": cannot create folder " + folder.string());

    const auto temporary = temporaryNameFor(folder / target.filename());
    try {
        writer(temporary);
    } catch (...) {
        std::filesystem::remove(temporary, error);
        throw;
    }
    if (const std::string why = flushToDisk(temporary); !why.empty()) {
        std::filesystem::remove(temporary, error);
        throw InputError(target.string() + ": cannot write (" + why + "); the previous file is unchanged");
    }
    if (keepPrevious && std::filesystem::exists(target)) {
        std::filesystem::path previous = target;
        previous += ".previous";
        std::filesystem::copy_file(target, previous,
                                   std::filesystem::copy_options::overwrite_existing, error);
    }
    std::filesystem::rename(temporary, target, error);
    if (error) {
        std::filesystem::remove(temporary);
        throw InputError(target.string() + ": cannot write (" + error.message() + ")");
    }
    flushFolder(folder);
}

void writeTextAtomically(const std::filesystem::path& target, std::string_view text,
                         bool keepPrevious) {
    writeFileAtomically(
        target,
        [&](const std::filesystem::path& temporary) {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            out.close();
            if (!out) throw InputError(target.string() + ": cannot write the file");
        },
        keepPrevious);
}

}  // namespace wltcl::core
