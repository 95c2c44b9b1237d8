// libFuzzer target: the synergy basis JSON reader.
#include "core/synergy/synergy_basis.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".json", [](const std::string& path) { sinergia::synergy::readBasisJson(path); });
}
