// libFuzzer target: the recording CSV reader (the rig's 16 measurements per sample).
#include "core/demos/recording.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".csv", [](const std::string& path) { sinergia::demos::readRecordingCsv(path); });
}
