#include "core/common/json_file.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace sinergia {

nlohmann::json readJsonFile(const std::string& path)
{
    try {
        return nlohmann::json::parse(readTextFile(path));
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(path, 0, "", std::string("not valid JSON: ") + e.what());
    }
}

}  // namespace sinergia
