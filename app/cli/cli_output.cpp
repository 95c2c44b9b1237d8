#include "app/cli/cli_output.h"

#include "core/common/json_file.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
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

std::function<void(int, int)> stderrProgress(std::string what)
{
    using Clock = std::chrono::steady_clock;
    struct State {
        Clock::time_point begin = Clock::now(), shown = Clock::time_point::min();
        bool any = false;
    };
    auto state = std::make_shared<State>();
    return [state, what = std::move(what)](int done, int total) {
        const Clock::time_point now = Clock::now();
        const bool last = done >= total;
        if (now - state->begin < std::chrono::seconds(1) && !(last && state->any)) return;
        if (!last && now - state->shown < std::chrono::milliseconds(250)) return;
        state->shown = now;
        state->any = true;
        std::cerr << "\r" << what << " " << done << "/" << total << (last ? "\n" : "") << std::flush;
    };
}

}  // namespace sinergia::cli
