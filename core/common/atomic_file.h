#pragma once

#include "core/common/input_limits.h"

#include <cstdint>
#include <string>

namespace sinergia {

/// Writes `contents` to `path` atomically: a temporary file `path.tmp-PID` in the same folder,
/// flushed to disk, then renamed over the target, so a crash or a kill leaves the old file or
/// the new one, never half. The temporary file is removed on every error; temporary files of
/// the same target left by processes that no longer run (a killed writer) are removed first.
/// @throws InputError naming the path when it cannot be written (a folder, a missing folder,
///         no permission, a full disk).
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Makes `path` a folder that output can be written into (with its parents), or says why not.
/// @throws InputError naming the path and `field` when it is a file or cannot be created
///         (no permission, a read-only or special file system such as /proc).
void createOutputFolder(const std::string& path, const std::string& field = "--out");

/// Reads a whole file, refusing special files and files larger than `maxBytes` first
/// (checkInputFile). @throws InputError naming the path when it cannot be read.
std::string readTextFile(const std::string& path, std::uintmax_t maxBytes = limits::kMaxJsonBytes);

/// Holds a folder for one writer while it lives: an exclusive lock (flock) on `folder/.lock`, which
/// the system drops when the process ends however it ends. A second writer of the same folder
/// (two `bench` runs given one --out) is refused instead of each losing the other's results.
class FolderLock {
public:
    /// @throws InputError naming `folder` and `field` when another process holds it.
    FolderLock(const std::string& folder, const std::string& field);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    int m_fd = -1;
};

/// Removes `path.tmp-PID` files of `path` whose writing process no longer runs; returns how
/// many were removed.
int removeStaleTemporaries(const std::string& path);

}  // namespace sinergia
