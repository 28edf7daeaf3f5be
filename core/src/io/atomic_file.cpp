#include "wltcl/core/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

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

// rename() alone is atomic but not durable; fsync makes the content reach the disk first.
void flushToDisk(const std::filesystem::path& path) {
    const int descriptor = ::open(path.c_str(), O_RDONLY);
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
    flushToDisk(temporary);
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
