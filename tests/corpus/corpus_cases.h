#pragma once

// The corpus of malformed inputs: each case is one file (or a special file) and the
// sinergia-cli command that reads it. Generated here, in code, so that the repository
// stays small and every case says what it tests.

#include <string>
#include <utility>
#include <vector>

namespace sinergia::corpus {

/// One malformed input and how to feed it to the CLI.
struct Case {
    std::string name;      ///< unique, "reader/what" (e.g. "scene/duplicate-key")
    std::string file;      ///< file name inside the corpus folder, or an absolute special file
    std::string contents;  ///< bytes written to `file` (ignored for special files)
    /// Other files written beside it (name, bytes), e.g. the mesh a malformed scene names.
    std::vector<std::pair<std::string, std::string>> extras;
    /// Command-line arguments; "{file}" is replaced by the file's path, "{dir}" by a scratch
    /// folder of the case, "{corpus}" by the corpus folder (where extras are).
    std::vector<std::string> args;
    /// Text the error message must contain (the file's path by default).
    std::string mustName;
    enum class Kind { Regular, Fifo, Folder, Existing } kind = Kind::Regular;
    int expectedExit = 2;
};

/// Every case. `sourceDir` is the repository root (bundled scenes and robots are used as
/// the valid parts around the malformed one).
std::vector<Case> corpusCases(const std::string& sourceDir);

}  // namespace sinergia::corpus
