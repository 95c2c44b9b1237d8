#pragma once

// Shared by the libFuzzer targets: the readers take file names, so each input is written to a
// scratch file of this process first. Only InputError may leave a reader; anything else (a
// library exception, a crash, a sanitizer report) is a finding.

#include "core/common/error.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace sinergia::fuzz {

/// Writes the input to sinergia-fuzz-PID<extension> in the system's temporary folder ($TMPDIR)
/// and returns the path.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& extension)
{
    const std::string path =
        (std::filesystem::temp_directory_path() / ("sinergia-fuzz-" + std::to_string(::getpid()) + extension)).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

/// Runs `read` on the input; InputError is the expected answer to bad input.
template <typename Read>
int readOne(const std::uint8_t* data, std::size_t size, const std::string& extension, Read read)
{
    const std::string path = writeInput(data, size, extension);
    try {
        read(path);
    } catch (const InputError&) {
    }
    return 0;
}

}  // namespace sinergia::fuzz
