#include "core/common/error.h"

#include <sstream>

namespace sinergia {
namespace {

std::string formatLocation(const std::string& file, int line, const std::string& field,
                           const std::string& message)
{
    std::string text;
    if (!file.empty()) {
        text += file;
        if (line > 0) text += ":" + std::to_string(line);
        text += ": ";
    }
    if (!field.empty()) text += "'" + field + "': ";
    return text + message;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, const std::string& message)
    : std::runtime_error(formatLocation(file, line, field, message)),
      m_file(std::move(file)),
      m_line(line),
      m_field(std::move(field)),
      m_message(message)
{
}

InputError inFile(const InputError& error, const std::string& file)
{
    if (!error.file().empty()) return error;
    return InputError(file, error.line(), error.field(), error.message());
}

std::string formatNumber(double value)
{
    std::ostringstream text;
    text << value;
    return text.str();
}

}  // namespace sinergia
