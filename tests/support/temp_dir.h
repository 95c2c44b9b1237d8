#pragma once

// Scratch files for tests: one folder per test process under the system temp folder.

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace sinergia::test {

/// A fresh folder under the system temp folder, removed with the object.
class TempDir {
public:
    TempDir()
    {
        static int counter = 0;
        m_path = std::filesystem::temp_directory_path() /
                 ("sinergia-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::create_directories(m_path);
    }
    ~TempDir()
    {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    /// A path inside the folder (the file is not created).
    std::string path(const std::string& name) const { return (m_path / name).string(); }
    /// Writes `contents` to a file of the folder (its subfolders created) and returns its path.
    std::string write(const std::string& name, const std::string& contents) const
    {
        std::filesystem::create_directories((m_path / name).parent_path());
        std::ofstream(m_path / name) << contents;
        return path(name);
    }

private:
    std::filesystem::path m_path;
};

/// A folder `name` inside this test process's scratch folder (created; kept for inspection).
inline std::string scratchDir(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / ("sinergia-tests-" + std::to_string(::getpid())) / name;
    std::filesystem::create_directories(dir);
    return dir.string();
}

/// A file path inside this test process's scratch folder.
inline std::string scratchFile(const std::string& name)
{
    return (std::filesystem::path(scratchDir("files")) / name).string();
}

}  // namespace sinergia::test
