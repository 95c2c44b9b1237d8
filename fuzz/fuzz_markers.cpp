// libFuzzer target: the walker's marker recording CSV reader (base map).
#include "core/base/marker_recording.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".csv", [](const std::string& path) { sinergia::base::readMarkerCsv(path); });
}
