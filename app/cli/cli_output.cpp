#include "app/cli/cli_output.h"

#include "core/common/json_file.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace sinergia::cli {

void printJson(const nlohmann::json& json)
{
    // names come from files: never fail on bytes that are not UTF-8 after the work is done
    std::cout << dumpJson(json, 2) << std::endl;
}

nlohmann::json toJson(const Eigen::VectorXd& v)
{
    return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json finiteOrNull(double value)
{
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string fixed(double v, int precision)
{
    std::ostringstream t;
    t << std::fixed << std::setprecision(precision) << v;
    return t.str();
}

}  // namespace sinergia::cli
