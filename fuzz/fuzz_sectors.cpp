// libFuzzer target: the annular-sector partition JSON reader (plan --sectors).
#include "core/synergy/sector_partition.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".json", [](const std::string& path) { sinergia::synergy::readSectorPartitionJson(path); });
}
