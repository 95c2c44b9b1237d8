#pragma once

// Third-party fixtures in ../shared/data beside the repository. CI always has them: a test that
// needs them skips only outside CI (CI unset) and fails under CI.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sinergia::test {

/// ../shared/data beside the repository.
inline std::string sharedData(const std::string& relative = "")
{
    const std::filesystem::path root = std::filesystem::path(SINERGIA_SOURCE_DIR) / ".." / "shared" / "data";
    return (relative.empty() ? root : root / relative).lexically_normal().string();
}

inline bool underCi() { return std::getenv("CI") != nullptr; }

}  // namespace sinergia::test

/// Skips the test (outside CI) or fails it (under CI) when `path` does not exist.
#define SINERGIA_REQUIRE_SHARED(path)                                                                          \
    do {                                                                                                       \
        if (!std::filesystem::exists(path)) {                                                                  \
            if (::sinergia::test::underCi()) FAIL() << "CI has ../shared/data, but " << (path) << " is missing"; \
            GTEST_SKIP() << "shared data not found: " << (path);                                               \
        }                                                                                                      \
    } while (false)
