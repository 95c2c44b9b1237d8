#include "app/cli/cli_output.h"

#include <cmath>
#include <iostream>

namespace sinergia::cli {

void printJson(const nlohmann::json& json)
{
    std::cout << json.dump(2) << std::endl;
}

nlohmann::json toJson(const Eigen::VectorXd& v)
{
    return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json finiteOrNull(double value)
{
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace sinergia::cli
