// libFuzzer target: the CyberGlove recording CSV reader (grasp analyse, reproduce --glove).
#include "core/hands/glove_recording.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".csv", [](const std::string& path) { sinergia::hands::readGloveCsv(path); });
}
