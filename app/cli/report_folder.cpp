#include "app/cli/report_folder.h"

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sinergia::cli {
namespace {

namespace fs = std::filesystem;

const char* const kManifest = ".report-files";
const char* const kIncomplete = "INCOMPLETE.md";

/// A manifest entry that stays inside the folder: relative, without "..".
bool insideFolder(const fs::path& relative)
{
    if (relative.empty() || relative.is_absolute()) return false;
    for (const auto& part : relative)
        if (part == "..") return false;
    return true;
}

}  // namespace

ReportFolder::ReportFolder(std::string out) : m_out(std::move(out))
{
    createOutputFolder(m_out);
    m_lock = std::make_unique<FolderLock>(m_out, "--out");
    const fs::path folder(m_out);
    // the earlier report's own files, as it listed them; README.md and summary.json in any case
    std::error_code ignored;
    std::ifstream manifest(folder / kManifest);
    for (std::string line; std::getline(manifest, line);)
        if (insideFolder(line) && fs::is_regular_file(fs::symlink_status(folder / line, ignored))) fs::remove(folder / line, ignored);
    fs::remove(folder / kManifest, ignored);
    fs::remove(folder / "README.md", ignored);
    fs::remove(folder / "summary.json", ignored);
    const std::string incomplete = path(kIncomplete);
    writeFileAtomically(incomplete, "# Incomplete report\n\nsinergia-cli reproduce (pid " + std::to_string(::getpid()) +
                                        ") is writing this folder, or was stopped before it finished: what is here is not a "
                                        "whole report. Run reproduce again with the same --out.\n");
    // the file system's own clock: what is written from here on is no older than this
    m_begun = fs::last_write_time(incomplete);
}

std::string ReportFolder::path(const std::string& name) const { return (fs::path(m_out) / name).string(); }

void ReportFolder::finish(const std::string& readme)
{
    writeFileAtomically(path("README.md"), readme);
    const fs::path folder(m_out);
    std::ostringstream list;
    std::error_code error;
    for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
        if (!it->is_regular_file(error)) continue;
        const fs::path relative = it->path().lexically_relative(folder);
        if (relative == kIncomplete || relative == kManifest || relative == ".lock") continue;
        if (it->last_write_time(error) >= m_begun) list << relative.generic_string() << "\n";
    }
    writeFileAtomically(path(kManifest), list.str());
    std::error_code ignored;
    fs::remove(path(kIncomplete), ignored);
}

}  // namespace sinergia::cli
