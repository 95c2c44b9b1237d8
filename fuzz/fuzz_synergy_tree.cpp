// libFuzzer target: Kautham synergy trees (*SynergyTree.xml, readKauthamSynergyTree).
#include "core/synergy/kautham_synergy_tree.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".xml", [](const std::string& path) { sinergia::synergy::readKauthamSynergyTree(path); });
}
