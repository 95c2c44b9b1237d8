#include "core/common/memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace sinergia {

bool resetPeakResidentMemory()
{
    std::ofstream clear("/proc/self/clear_refs");
    if (!clear) return false;
    clear << "5";
    return static_cast<bool>(clear.flush());
}

double peakResidentMegabytes()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmHWM:", 0) == 0) {
            std::istringstream fields(line.substr(6));
            double kilobytes = 0.0;
            fields >> kilobytes;
            return kilobytes / 1024.0;
        }
    }
    return 0.0;
}

}  // namespace sinergia
