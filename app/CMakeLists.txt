# The programs. sinergia-cli is headless; the GUI arrives with the workbench issue.
find_package(Qt6 REQUIRED COMPONENTS Gui)

# Figures of the analytics, rendered with Qt's painter into PNGs (offscreen; no display needed).
add_library(sinergia_plots STATIC plots/plot_canvas.cpp plots/synergy_plots.cpp)
target_include_directories(sinergia_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinergia_plots PUBLIC Qt6::Gui PRIVATE sinergia::synergy sinergia::warnings)

add_executable(sinergia-cli
  cli/main.cpp cli/cli_args.cpp cli/cli_output.cpp
  cli/command_info.cpp cli/command_check.cpp cli/command_plan.cpp
  cli/command_validate.cpp cli/command_export.cpp cli/command_kinematics.cpp
  cli/command_demo.cpp cli/command_synergy.cpp cli/command_bench.cpp cli/command_new_task.cpp cli/command_reproduce.cpp cli/command_humanlike.cpp cli/command_simulate.cpp)
target_link_libraries(sinergia-cli PRIVATE sinergia_plots sinergia::sim sinergia::trajectory sinergia::demos sinergia::synergy sinergia::planning sinergia::collision sinergia::scene
  sinergia::model nlohmann_json::nlohmann_json sinergia::warnings)
target_include_directories(sinergia-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sinergia-cli PRIVATE SINERGIA_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/dual_arm/scene.yaml")
