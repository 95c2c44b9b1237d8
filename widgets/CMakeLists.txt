# Widgets show and edit core data; no algorithms. Depends on core, never the other way.
find_package(Qt6 REQUIRED COMPONENTS Gui Widgets OpenGLWidgets)

# Figures of the analytics, painted with Qt's painter on images (the CLI's PNGs, offscreen) or widgets.
add_library(sinergia_plots STATIC plots/plot_canvas.cpp plots/synergy_plots.cpp plots/path_plot.cpp plots/partition_plot.cpp
  plots/motion_plots.cpp plots/arm_plots.cpp plots/sector_plot.cpp)
target_include_directories(sinergia_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinergia_plots PUBLIC Qt6::Gui PRIVATE sinergia::synergy sinergia::warnings)

set(CMAKE_AUTOMOC ON)
add_library(sinergia_widgets STATIC
  scene_view.cpp scene_view.h joint_panel.cpp joint_panel.h parameter_editor.cpp parameter_editor.h
  planner_panel.cpp planner_panel.h results_model.cpp results_model.h animation_bar.cpp animation_bar.h
  plot_widget.cpp plot_widget.h scene_tree_model.cpp scene_tree_model.h log_view.cpp log_view.h
  synergy_panel.cpp synergy_panel.h tasks_panel.cpp tasks_panel.h ik_panel.cpp ik_panel.h partition_panel.cpp partition_panel.h
  arm_panel.cpp arm_panel.h arm_playback.h)
target_include_directories(sinergia_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinergia_widgets PUBLIC sinergia_plots sinergia::planning sinergia::scene sinergia::synergy
  Qt6::Widgets Qt6::OpenGLWidgets PRIVATE sinergia::geometry sinergia::model sinergia::warnings)
