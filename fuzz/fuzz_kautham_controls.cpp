// libFuzzer target: Kautham control files (.cntr, readKauthamControls).
#include "core/scene/kautham_problem.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".cntr", [](const std::string& path) {
        std::vector<std::string> warnings;
        sinergia::scene::readKauthamControls(path, warnings);
    });
}
