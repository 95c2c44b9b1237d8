#include "app/cli/report_folder.h"

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sinergia::cli {
namespace {

namespace fs = std::filesystem;

const char* const kManifest = ".report-files";
const char* const kIncomplete = "INCOMPLETE.md";

/// A manifest entry that stays inside `folder`: relative, without "..", through no linked folder.
bool insideFolder(const fs::path& folder, const fs::path& relative)
{
    if (relative.empty() || relative.is_absolute()) return false;
    fs::path at = folder;
    for (const auto& part : relative.parent_path()) {
        if (part == ".." || part == ".") return false;
        at /= part;
        std::error_code error;
        if (fs::is_symlink(fs::symlink_status(at, error)) || error) return false;
    }
    return relative.filename() != ".." && relative.filename() != ".";
}

/// Every regular file under `folder` (linked folders not followed), by relative name, with its time.
std::map<std::string, fs::file_time_type> filesUnder(const fs::path& folder)
{
    std::map<std::string, fs::file_time_type> files;
    std::error_code error;
    for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
        std::error_code ignored;
        if (!it->is_regular_file(ignored) || it->is_symlink(ignored)) continue;
        files[it->path().lexically_relative(folder).generic_string()] = it->last_write_time(ignored);
    }
    return files;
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
        if (insideFolder(folder, line) && fs::is_regular_file(fs::symlink_status(folder / line, ignored))) fs::remove(folder / line, ignored);
    manifest.close();
    fs::remove(folder / kManifest, ignored);
    fs::remove(folder / "README.md", ignored);
    fs::remove(folder / "summary.json", ignored);
    writeFileAtomically(path(kIncomplete), "# Incomplete report\n\nsinergia-cli reproduce (pid " + std::to_string(::getpid()) +
                                               ") is writing this folder, or was stopped before it finished: what is here is not a "
                                               "whole report. Run reproduce again with the same --out.\n");
    // what the folder holds besides: the report's files are those new or rewritten by finish()
    m_before = filesUnder(folder);
}

std::string ReportFolder::path(const std::string& name) const { return (fs::path(m_out) / name).string(); }

void ReportFolder::finish(const std::string& readme)
{
    writeFileAtomically(path("README.md"), readme);
    std::ostringstream list;
    for (const auto& [name, time] : filesUnder(fs::path(m_out))) {
        if (name == kIncomplete || name == kManifest || name == ".lock") continue;
        const auto before = m_before.find(name);
        if (before == m_before.end() || before->second != time) list << name << "\n";
    }
    writeFileAtomically(path(kManifest), list.str());
    std::error_code ignored;
    fs::remove(path(kIncomplete), ignored);
}

}  // namespace sinergia::cli
