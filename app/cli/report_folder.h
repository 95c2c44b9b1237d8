#pragma once

#include "core/common/atomic_file.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace sinergia::cli {

/// A study's report folder (`reproduce --out DIR`). Until finish() the folder holds INCOMPLETE.md
/// and no README.md or summary.json, so a run that is stopped never leaves a report that looks
/// whole beside another run's files. The files an earlier report listed in its manifest
/// (`.report-files`: those it created or rewrote) are removed first, so that none of them stays
/// beside the new ones (a Bottle plan of another seed); files the folder held besides are left
/// alone. A run stopped before finish() lists nothing: a file only it wrote stays until removed
/// by hand. One process at a time writes the folder (FolderLock).
class ReportFolder {
public:
    /// Makes the folder (createOutputFolder), removes the earlier report's files and marks it incomplete.
    /// @throws InputError naming `out` when it cannot be made or written.
    explicit ReportFolder(std::string out);

    const std::string& out() const { return m_out; }
    /// `name` (a file or relative path) in the folder.
    std::string path(const std::string& name) const;
    /// Writes README.md, then the manifest of every file created or rewritten since the
    /// constructor, then removes INCOMPLETE.md: the report is whole.
    void finish(const std::string& readme);

private:
    std::string m_out;
    std::unique_ptr<FolderLock> m_lock;
    std::map<std::string, std::filesystem::file_time_type> m_before;  ///< the folder's files at the start
};

}  // namespace sinergia::cli
