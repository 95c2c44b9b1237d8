#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sinergia {

/// Parses a JSON file. @throws InputError naming the file when it cannot be read or parsed.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace sinergia
