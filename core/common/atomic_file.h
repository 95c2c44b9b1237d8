#pragma once

#include <string>

namespace sinergia {

/// Writes `contents` to `path` atomically: a temporary file in the same folder, flushed,
/// then renamed over the target, so a crash leaves the old file or the new one, never half.
/// @throws InputError naming the path when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Reads a whole file. @throws InputError naming the path when it cannot be read.
std::string readTextFile(const std::string& path);

}  // namespace sinergia
