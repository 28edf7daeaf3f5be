#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace wltcl::core {

// Writes a file so that readers see either the old content or the complete new one: the writer
// fills a temporary file next to the target, which is flushed and renamed over it. When
// keepPrevious is set, the old file survives as "<name>.previous".
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(const std::filesystem::path& temporary)>& writer,
                         bool keepPrevious = false);

void writeTextAtomically(const std::filesystem::path& target, std::string_view text,
                         bool keepPrevious = false);

}  // namespace wltcl::core
