# The programs: sinergia-cli (headless) and sinergia (the workbench window).

add_executable(sinergia-cli
  cli/main.cpp cli/cli_args.cpp cli/cli_output.cpp
  cli/command_info.cpp cli/command_check.cpp cli/command_plan.cpp
  cli/command_validate.cpp cli/command_export.cpp cli/command_kinematics.cpp
  cli/command_demo.cpp cli/command_synergy.cpp cli/command_bench.cpp cli/command_new_task.cpp cli/command_reproduce.cpp cli/report_folder.cpp cli/command_humanlike.cpp cli/command_simulate.cpp
  cli/command_arm.cpp cli/command_reproduce_human_like.cpp cli/command_reproduce_hand_arm.cpp cli/command_grasp.cpp
  cli/command_base.cpp cli/command_reproduce_mobile_base.cpp cli/command_kautham.cpp)
target_link_libraries(sinergia-cli PRIVATE sinergia_plots sinergia::motion_scene sinergia::motion sinergia::sim sinergia::trajectory sinergia::interop sinergia::experiments sinergia::base sinergia::demos sinergia::synergy sinergia::planning sinergia::collision sinergia::scene
  sinergia::model nlohmann_json::nlohmann_json sinergia::warnings)
target_include_directories(sinergia-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sinergia-cli PRIVATE SINERGIA_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/dual_arm/scene.yaml"
                                              SINERGIA_ARM_SCENE="${PROJECT_SOURCE_DIR}/scenes/pepper_arm/scene.yaml"
                                              SINERGIA_HAND_ARM_SCENE="${PROJECT_SOURCE_DIR}/scenes/hand_arm/scene.yaml"
                                              SINERGIA_MOBILE_SCENE="${PROJECT_SOURCE_DIR}/scenes/mobile_base/scene.yaml")

# The workbench window: controllers (jobs off the GUI thread, the session document) and the GUI.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets)
set(CMAKE_AUTOMOC ON)
add_library(sinergia_controllers STATIC
  controllers/workbench.cpp controllers/plan_run.cpp controllers/plan_controller.cpp
  controllers/analysis_controller.cpp controllers/session_controller.cpp controllers/path_preview.cpp
  controllers/ompl_log.cpp controllers/hand_ik.cpp controllers/job_runner.cpp controllers/run_export.cpp
  controllers/arm_controller.cpp controllers/arm_playback_builder.cpp controllers/sector_overlay.cpp controllers/grasp_set.cpp
  controllers/workbench.h controllers/plan_controller.h controllers/analysis_controller.h
  controllers/session_controller.h controllers/job_runner.h controllers/arm_controller.h)
target_include_directories(sinergia_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinergia_controllers PUBLIC sinergia_widgets sinergia::trajectory sinergia::experiments sinergia::motion_scene sinergia::motion sinergia::demos sinergia::planning
  sinergia::collision sinergia::synergy Qt6::Widgets PRIVATE sinergia::warnings)

add_library(sinergia_window STATIC gui/main_window.cpp gui/main_window_panels.cpp gui/main_window_runs.cpp gui/main_window_arm.cpp gui/main_window_sectors.cpp gui/main_window_grasps.cpp gui/main_window.h)
target_link_libraries(sinergia_window PUBLIC sinergia_controllers PRIVATE sinergia::warnings)
target_compile_definitions(sinergia_window PRIVATE SINERGIA_ARM_SCENE="${PROJECT_SOURCE_DIR}/scenes/pepper_arm/scene.yaml")

add_executable(sinergia gui/main.cpp)
sinergia_keep_modules_loaded(sinergia)
target_link_libraries(sinergia PRIVATE sinergia_window sinergia::warnings)
target_compile_definitions(sinergia PRIVATE SINERGIA_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/dual_arm/scene.yaml")
