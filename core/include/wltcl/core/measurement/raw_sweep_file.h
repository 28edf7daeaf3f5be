#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wltcl/core/measurement/raw_sweep.h"

namespace wltcl::core {

// The raw-sweep file (docs/raw-sweep-format.md): "WLTCLRAW", version, counts, then the samples
// and the angle readings, each section followed by its CRC-32. Writes atomically; the loader
// refuses truncated or corrupt files with InputError naming the file and the section.
void saveRawSweep(const RawSweep& sweep, const std::filesystem::path& path);
RawSweep loadRawSweep(const std::filesystem::path& path);
// The same from the file's bytes; `file` names it in the errors.
RawSweep parseRawSweep(const std::vector<unsigned char>& data, const std::string& file);

}  // namespace wltcl::core
