// libFuzzer target: Kautham problem files (readKauthamProblem, then the scene built from it),
// read beside a small robot (kautham-arm.urdf) and its control file (kautham-arm.cntr), so
// that inputs naming them get past the file look-ups.
#include "core/scene/kautham_problem.h"
#include "fuzz/fuzz_input.h"
#include "tests/corpus/kautham_arm.h"

#include <filesystem>
#include <fstream>

namespace {

const char* const kControls = R"(<?xml version="1.0"?>
<ControlSet>
  <Control eigValue="1"><DOF name="arm/b" value="1"/></Control>
</ControlSet>
)";

std::string g_folder;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    g_folder = (std::filesystem::temp_directory_path() / ("sinergia-fuzz-kautham-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(g_folder);
    std::ofstream(g_folder + "/kautham-arm.urdf") << sinergia::corpus::kKauthamArmUrdf;
    std::ofstream(g_folder + "/kautham-arm.cntr") << kControls;
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = g_folder + "/problem.xml";
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
    try {
        const sinergia::scene::KauthamProblem problem = sinergia::scene::readKauthamProblem(path);
        sinergia::scene::buildKauthamScene(problem);
    } catch (const sinergia::InputError&) {
    }
    return 0;
}
