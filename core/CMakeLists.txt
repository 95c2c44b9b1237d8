# The headless library: one target per heavy dependency, none links Qt.
function(sinergia_core_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(sinergia_${name} STATIC ${M_SOURCES})
  add_library(sinergia::${name} ALIAS sinergia_${name})
  target_include_directories(sinergia_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(sinergia_${name} PUBLIC ${M_DEPS} PRIVATE sinergia::warnings)
  set_target_properties(sinergia_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

configure_file(common/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/common/version.h @ONLY)

sinergia_core_module(common
  SOURCES common/error.cpp common/input_limits.cpp common/stop_token.cpp common/memory.cpp common/atomic_file.cpp common/csv.cpp common/json_file.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
target_include_directories(sinergia_common PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

sinergia_core_module(geometry
  SOURCES geometry/mesh_loader.cpp geometry/pose.cpp
  DEPS sinergia::common)
target_link_libraries(sinergia_geometry PRIVATE assimp::assimp)

sinergia_core_module(model
  SOURCES model/robot_model.cpp model/urdf_loader.cpp model/kinematics.cpp
          model/ur5_ik.cpp model/dls_ik.cpp
  DEPS sinergia::geometry)
# urdfdom's headers include TinyXML (libtinyxml-dev comes with liburdfdom-dev); the loader
# reads the joint graph with it first
target_link_libraries(sinergia_model PRIVATE ${urdfdom_LIBRARIES} tinyxml)
target_include_directories(sinergia_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})

sinergia_core_module(scene
  SOURCES scene/scene.cpp scene/scene_loader.cpp scene/yaml_reader.cpp
  DEPS sinergia::model)
target_link_libraries(sinergia_scene PRIVATE yaml-cpp)

sinergia_core_module(collision
  SOURCES collision/collision_world.cpp collision/collision_context.cpp
          collision/allowed_pairs.cpp
  DEPS sinergia::scene)
target_link_libraries(sinergia_collision PRIVATE fcl)


sinergia_core_module(synergy
  SOURCES synergy/joint_table.cpp synergy/synergy_basis.cpp synergy/subspace.cpp synergy/likeness.cpp
          synergy/task_map.cpp synergy/time_fit.cpp synergy/virtual_basis.cpp synergy/velocity_partition.cpp
          synergy/human_likeness.cpp
  DEPS sinergia::common nlohmann_json::nlohmann_json)

sinergia_core_module(demos
  SOURCES demos/recording.cpp demos/hand_chains.cpp demos/demonstrator_body.cpp demos/virtual_demonstrator.cpp
          demos/mapping.cpp demos/mapping_report.cpp demos/bvh.cpp
          demos/task_basis.cpp
  DEPS sinergia::scene sinergia::synergy sinergia::collision)

sinergia_core_module(planning
  SOURCES planning/planner_registry.cpp planning/joint_path.cpp planning/path_io.cpp
          planning/motion_planner.cpp planning/planner_instance.cpp planning/ompl_setup.cpp planning/path_validator.cpp
          planning/synergy_space.cpp planning/task_queries.cpp planning/task_planner.cpp planning/scene_task_plan.cpp planning/plan_report.cpp
          planning/benchmark_experiment.cpp planning/benchmark_results.cpp planning/new_task.cpp
  DEPS sinergia::collision sinergia::synergy sinergia::demos nlohmann_json::nlohmann_json)
target_include_directories(sinergia_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(sinergia_planning PRIVATE ${OMPL_LIBRARIES} yaml-cpp)

sinergia_core_module(trajectory
  SOURCES trajectory/trajectory.cpp trajectory/blended_path.cpp trajectory/phase_plane.cpp
          trajectory/phase_integration.cpp trajectory/time_optimal.cpp
          trajectory/exporters.cpp trajectory/kautham_controls.cpp trajectory/scene_limits.cpp trajectory/path_export.cpp
  DEPS sinergia::planning sinergia::synergy sinergia::scene)
target_link_libraries(sinergia_trajectory PRIVATE yaml-cpp)

# A second collision backend on Bullet, for cross-checks of FCL (double precision build).
sinergia_core_module(collision_bullet
  SOURCES collision/bullet_checker.cpp
  DEPS sinergia::collision)
target_include_directories(sinergia_collision_bullet SYSTEM PUBLIC /usr/include/bullet)
target_compile_definitions(sinergia_collision_bullet PUBLIC BT_USE_DOUBLE_PRECISION)
target_link_libraries(sinergia_collision_bullet PUBLIC BulletCollision-float64 LinearMath-float64)

# The physics check of an execution (Bullet dynamics, double precision).
sinergia_core_module(sim
  SOURCES sim/execution_check.cpp
  DEPS sinergia::collision sinergia::trajectory)
target_include_directories(sinergia_sim SYSTEM PUBLIC /usr/include/bullet)
target_compile_definitions(sinergia_sim PUBLIC BT_USE_DOUBLE_PRECISION)
target_link_libraries(sinergia_sim PUBLIC BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
