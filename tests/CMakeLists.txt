find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file; every test is registered with CTest.
function(sinergia_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main sinergia::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

sinergia_test(test_cli
  SOURCES cli/test_cli.cpp cli/test_cli_synergy.cpp cli/test_cli_bench.cpp cli/test_cli_arm.cpp cli/test_cli_usage.cpp cli/test_cli_hand_arm.cpp cli/test_cli_faults.cpp
          cli/test_cli_base.cpp cli/test_cli_kautham.cpp cli/cli_runner.cpp
  DEPS nlohmann_json::nlohmann_json sinergia::motion sinergia::synergy)
target_compile_definitions(test_cli PRIVATE SINERGIA_CLI="$<TARGET_FILE:sinergia-cli>")
add_dependencies(test_cli sinergia-cli)

sinergia_test(test_common SOURCES core/test_common.cpp DEPS sinergia::common)
sinergia_test(test_geometry SOURCES core/test_geometry.cpp DEPS sinergia::geometry)
sinergia_test(test_synergy SOURCES core/test_synergy.cpp DEPS sinergia::synergy)
sinergia_test(test_demos SOURCES core/test_demos.cpp DEPS sinergia::demos sinergia::synergy sinergia::scene)
sinergia_test(test_model SOURCES core/test_model.cpp DEPS sinergia::model)
sinergia_test(test_scene SOURCES core/test_scene.cpp DEPS sinergia::scene)
sinergia_test(test_collision SOURCES core/test_collision.cpp DEPS sinergia::collision fcl)
sinergia_test(test_hands_model SOURCES core/test_hands_model.cpp DEPS sinergia::hands sinergia::collision)
sinergia_test(test_hands_grasps SOURCES core/test_hands_grasps.cpp DEPS sinergia::hands)
sinergia_test(test_synergy_planner SOURCES core/test_synergy_planner.cpp DEPS sinergia::planning)
target_include_directories(test_synergy_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
sinergia_test(test_hand_arm_study SOURCES core/test_hand_arm_study.cpp DEPS sinergia::experiments sinergia::hands sinergia::collision)
sinergia_test(test_planning SOURCES core/test_planning.cpp DEPS sinergia::planning ${OMPL_LIBRARIES})
target_include_directories(test_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
sinergia_test(test_task_planning SOURCES core/test_task_planning.cpp DEPS sinergia::planning sinergia::demos)
sinergia_test(test_benchmark SOURCES core/test_benchmark.cpp DEPS sinergia::experiments)
sinergia_test(test_human_likeness SOURCES core/test_human_likeness.cpp DEPS sinergia::synergy sinergia::demos)
sinergia_test(test_trajectory SOURCES core/test_trajectory.cpp DEPS sinergia::trajectory sinergia::synergy sinergia::scene)
sinergia_test(test_interop SOURCES core/test_interop.cpp DEPS sinergia::interop)
sinergia_test(test_kautham SOURCES core/test_kautham.cpp DEPS sinergia::interop sinergia::experiments sinergia::collision)
sinergia_test(test_time_optimal SOURCES core/test_time_optimal.cpp DEPS sinergia::trajectory)
sinergia_test(test_bullet_cross_check SOURCES core/test_bullet_cross_check.cpp DEPS sinergia::collision_bullet sinergia::scene)
sinergia_test(test_sim SOURCES core/test_sim.cpp DEPS sinergia::sim sinergia::planning)
sinergia_test(test_hardening SOURCES core/test_hardening.cpp DEPS sinergia::trajectory sinergia::planning sinergia::collision sinergia::scene)

# QtTest for widgets and the workbench window, under a virtual X display (xvfb-run) so that
# the 3-D view renders with Mesa's llvmpipe.
find_package(Qt6 REQUIRED COMPONENTS Test)
find_program(XVFB_RUN xvfb-run)
set(SINERGIA_SCREENSHOT_DIR ${CMAKE_BINARY_DIR}/tests/screenshots)
function(sinergia_gui_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE ${T_DEPS} Qt6::Test sinergia::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SINERGIA_SCREENSHOT_DIR="${SINERGIA_SCREENSHOT_DIR}")
  sinergia_keep_modules_loaded(${name})
  if(XVFB_RUN)
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

sinergia_gui_test(test_gui_widgets SOURCES gui/test_widgets.cpp DEPS sinergia_widgets sinergia_plots sinergia::scene)
sinergia_gui_test(test_gui_workbench SOURCES gui/test_workbench.cpp DEPS sinergia_window sinergia::base sinergia::demos)
sinergia_gui_test(test_gui_hand_arm SOURCES gui/test_hand_arm_window.cpp DEPS sinergia_window sinergia::experiments)
target_compile_definitions(test_gui_workbench PRIVATE SINERGIA_WINDOW="$<TARGET_FILE:sinergia>")
add_dependencies(test_gui_workbench sinergia)

# The corpus of malformed inputs (tests/corpus): each one through the CLI command that reads it
# must give exit 2 naming the file, within a time limit and 1 GiB of address space.
find_package(Threads REQUIRED)
add_executable(run_corpus corpus/run_corpus.cpp corpus/corpus_cases.cpp corpus/corpus_json_cases.cpp corpus/corpus_arm_cases.cpp corpus/corpus_hands_base_cases.cpp corpus/corpus_kautham_cases.cpp)
target_link_libraries(run_corpus PRIVATE nlohmann_json::nlohmann_json Threads::Threads sinergia::warnings)
target_include_directories(run_corpus PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(run_corpus sinergia-cli)
if(SINERGIA_SANITIZE STREQUAL "")
  set(SINERGIA_CORPUS_LIMITS --memory-mb 1024 --timeout 30)
  set(SINERGIA_CORPUS_TIMEOUT 600)
else()
  # sanitizers reserve terabytes of address space and run several times slower
  set(SINERGIA_CORPUS_LIMITS --memory-mb 0 --timeout 180)
  set(SINERGIA_CORPUS_TIMEOUT 3000)
endif()
add_test(NAME corpus COMMAND run_corpus $<TARGET_FILE:sinergia-cli> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/corpus --jobs 2
                             ${SINERGIA_CORPUS_LIMITS})
set_tests_properties(corpus PROPERTIES TIMEOUT ${SINERGIA_CORPUS_TIMEOUT})
# seed 002: the 5-DOF arm, its IK methods and the study
sinergia_test(test_motion_arm SOURCES core/test_motion_arm.cpp DEPS sinergia::motion sinergia::model)
sinergia_test(test_motion_ik SOURCES core/test_motion_ik.cpp DEPS sinergia::motion)
sinergia_test(test_motion_learning SOURCES core/test_motion_learning.cpp DEPS sinergia::motion)
sinergia_test(test_motion_io SOURCES core/test_motion_io.cpp DEPS sinergia::motion_scene sinergia::motion)
sinergia_gui_test(test_gui_arm_workspace SOURCES gui/test_arm_workspace.cpp DEPS sinergia_window sinergia::experiments sinergia::motion_scene)

# seed 000, "Including base movements": the mobile base, its walker, the sector partition and planning in it
sinergia_test(test_mobile_base SOURCES core/test_mobile_base.cpp DEPS sinergia::experiments sinergia::base)
