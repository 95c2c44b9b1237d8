# libFuzzer targets for the readers (-DSINERGIA_FUZZ=ON with clang; see README "Robustness").
# Each target links the core module it fuzzes; the whole build is instrumented for coverage
# (-fsanitize=fuzzer-no-link, set in the top-level CMakeLists.txt) and these add the driver.
function(sinergia_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_DEPS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

sinergia_fuzzer(fuzz_scene DEPS sinergia::scene)
sinergia_fuzzer(fuzz_urdf DEPS sinergia::model)
sinergia_fuzzer(fuzz_bvh DEPS sinergia::demos sinergia::scene)
sinergia_fuzzer(fuzz_recording DEPS sinergia::demos)
sinergia_fuzzer(fuzz_basis DEPS sinergia::synergy)
# the path reader and validator alone, not the whole planning module (OMPL)
sinergia_fuzzer(fuzz_path
  SOURCES ${PROJECT_SOURCE_DIR}/core/planning/path_io.cpp ${PROJECT_SOURCE_DIR}/core/planning/path_validator.cpp
          ${PROJECT_SOURCE_DIR}/core/planning/joint_path.cpp
  DEPS sinergia::collision nlohmann_json::nlohmann_json)
# seed 000's readers: annular sectors, glove recordings, walker markers
sinergia_fuzzer(fuzz_sectors DEPS sinergia::synergy)
sinergia_fuzzer(fuzz_glove DEPS sinergia::hands)
sinergia_fuzzer(fuzz_markers DEPS sinergia::base)
# Kautham's formats: problems (and the scene built from one), control files, synergy trees, and
# the Inventor / VRML models their URDFs name (through Coin3D)
sinergia_fuzzer(fuzz_kautham DEPS sinergia::scene)
sinergia_fuzzer(fuzz_kautham_controls DEPS sinergia::scene)
sinergia_fuzzer(fuzz_synergy_tree DEPS sinergia::synergy)
sinergia_fuzzer(fuzz_inventor DEPS sinergia::geometry)
# the meshes URDFs name, through assimp
sinergia_fuzzer(fuzz_mesh DEPS sinergia::geometry)
