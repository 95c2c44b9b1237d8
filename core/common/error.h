#pragma once

#include <stdexcept>
#include <string>

namespace sinergia {

/// Bad user input: a file or an argument that cannot be used. Names where the problem is.
/// Thrown at core boundaries (loaders, parsers); caught at the app boundary and shown.
class InputError : public std::runtime_error {
public:
    /// @param file  the file at fault (empty for a command-line argument)
    /// @param line  1-based line, or 0 when unknown
    /// @param field the field, key or argument at fault (may be empty)
    InputError(std::string file, int line, std::string field, const std::string& message);

    const std::string& file() const { return m_file; }
    int line() const { return m_line; }
    const std::string& field() const { return m_field; }
    /// The bare message, without the location prefix that what() carries.
    const std::string& message() const { return m_message; }

private:
    std::string m_file;
    int m_line;
    std::string m_field;
    std::string m_message;
};

/// `error` again, naming `file` when it names no file: for checks of a file's contents made
/// after its reader (a table with too few samples for a basis, a path for other joints).
InputError inFile(const InputError& error, const std::string& file);

/// A number as a message shows it: the shortest of %g's six digits (0.01, 1e-05, 2.5).
std::string formatNumber(double value);

}  // namespace sinergia
