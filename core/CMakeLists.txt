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
  SOURCES common/error.cpp common/input_limits.cpp common/stop_token.cpp common/memory.cpp common/atomic_file.cpp common/csv.cpp common/json_file.cpp common/recording_rows.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
target_include_directories(sinergia_common PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

sinergia_core_module(geometry
  SOURCES geometry/mesh_loader.cpp geometry/inventor_loader.cpp geometry/inventor_shapes.cpp geometry/pose.cpp geometry/tessellation.cpp
  DEPS sinergia::common)
# Open Inventor and VRML models (Kautham's) through Coin3D
target_link_libraries(sinergia_geometry PRIVATE assimp::assimp Coin::Coin)

sinergia_core_module(model
  SOURCES model/robot_model.cpp model/urdf_loader.cpp model/kinematics.cpp
          model/ur5_ik.cpp model/dls_ik.cpp model/model_edit.cpp
  DEPS sinergia::geometry)
# urdfdom's headers include TinyXML (libtinyxml-dev comes with liburdfdom-dev); the loader
# reads the joint graph with it first
target_link_libraries(sinergia_model PRIVATE ${urdfdom_LIBRARIES} tinyxml)
target_include_directories(sinergia_model SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})

sinergia_core_module(scene
  SOURCES scene/scene.cpp scene/scene_loader.cpp scene/yaml_reader.cpp scene/hand_chains.cpp scene/scene_meshes.cpp
          scene/scene_links.cpp scene/kautham_problem.cpp scene/scene_writer.cpp
  DEPS sinergia::model)
target_link_libraries(sinergia_scene PRIVATE yaml-cpp tinyxml)

sinergia_core_module(collision
  SOURCES collision/collision_world.cpp collision/collision_context.cpp collision/collision_context_search.cpp collision/body_tree.cpp
          collision/shape_bounds.cpp
          collision/allowed_pairs.cpp
  DEPS sinergia::scene)
target_link_libraries(sinergia_collision PRIVATE fcl)


sinergia_core_module(synergy
  SOURCES synergy/joint_table.cpp synergy/synergy_basis.cpp synergy/subspace.cpp synergy/likeness.cpp
          synergy/task_map.cpp synergy/time_fit.cpp synergy/virtual_basis.cpp synergy/velocity_partition.cpp
          synergy/human_likeness.cpp synergy/sector_partition.cpp synergy/sector_partition_io.cpp
          synergy/kautham_synergy_tree.cpp
  DEPS sinergia::common nlohmann_json::nlohmann_json)
target_link_libraries(sinergia_synergy PRIVATE tinyxml)

sinergia_core_module(demos
  SOURCES demos/recording.cpp demos/demonstrator_body.cpp demos/virtual_demonstrator.cpp
          demos/mapping.cpp demos/mapping_report.cpp demos/bvh.cpp
          demos/task_basis.cpp
  DEPS sinergia::scene sinergia::synergy sinergia::collision)

# Hands (seed 000, "Including hand movements"): the Allegro hand, data-glove recordings and the
# virtual glove demonstrator, the glove -> Allegro mapping, grasp phases and families.
sinergia_core_module(hands
  SOURCES hands/allegro_hand.cpp hands/grasp_taxonomy.cpp hands/glove_recording.cpp hands/human_hand.cpp hands/glove_mapping.cpp
          hands/virtual_glove.cpp hands/grasp_phases.cpp hands/grasp_synergies.cpp
  DEPS sinergia::demos sinergia::synergy)

# The mobile base of seed 000 ("Including base movements"): the robot on its planar base, the
# table and targets, marker recordings, the virtual walker and the mapping of markers.
sinergia_core_module(base
  SOURCES base/mobile_robot.cpp base/target_layout.cpp base/marker_recording.cpp base/virtual_walker.cpp base/marker_mapping.cpp base/base_partition.cpp
  DEPS sinergia::demos sinergia::scene sinergia::synergy sinergia::collision)

sinergia_core_module(planning
  SOURCES planning/planner_registry.cpp planning/joint_path.cpp planning/path_io.cpp
          planning/planning_space.cpp planning/motion_planner.cpp planning/planner_instance.cpp planning/ompl_setup.cpp planning/path_validator.cpp
          planning/synergy_space.cpp planning/synergy_field.cpp planning/sector_space.cpp planning/task_queries.cpp planning/task_planner.cpp planning/scene_task_plan.cpp planning/plan_report.cpp
          planning/synergy_rrt_connect.cpp planning/vector_field_rrt.cpp
  DEPS sinergia::collision sinergia::synergy nlohmann_json::nlohmann_json)
target_include_directories(sinergia_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(sinergia_planning PRIVATE ${OMPL_LIBRARIES})

# Above planning, demonstrations and the arm's motion: what a user asks for. The planning entry
# point (a query of any kind, its outcome), benchmarks (Table II), the new-task procedure, the
# human-like IK study of seed 002 (the studies compute here; the CLI writes their reports).
sinergia_core_module(experiments
  SOURCES experiments/plan_query.cpp experiments/benchmark_experiment.cpp experiments/benchmark_results.cpp experiments/new_task.cpp experiments/dual_arm_study.cpp
          experiments/human_like_ik_study.cpp experiments/grasp_goals.cpp experiments/hand_arm_study.cpp experiments/mobile_base_study.cpp
  DEPS sinergia::planning sinergia::demos sinergia::motion sinergia::hands sinergia::base nlohmann_json::nlohmann_json)
target_link_libraries(sinergia_experiments PRIVATE yaml-cpp)

sinergia_core_module(trajectory
  SOURCES trajectory/trajectory.cpp trajectory/blended_path.cpp trajectory/phase_plane.cpp
          trajectory/phase_integration.cpp trajectory/time_optimal.cpp
          trajectory/exporters.cpp trajectory/scene_limits.cpp trajectory/path_export.cpp
  DEPS sinergia::planning sinergia::synergy sinergia::scene)
target_link_libraries(sinergia_trajectory PRIVATE yaml-cpp)

# Kautham's formats, in and out: control files (.cntr) and synergy trees.
sinergia_core_module(interop
  SOURCES interop/kautham_controls.cpp interop/kautham_import.cpp
  DEPS sinergia::synergy sinergia::scene sinergia::planning)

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

# Human-like IK for the 5-DOF arm of seed 002 (Eigen only): the DH arm, movement primitives,
# the decision model, the coupling network (and their model files), the baselines, metrics, the virtual human.
sinergia_core_module(motion
  SOURCES motion/arm_model.cpp motion/arm_targets.cpp motion/similarity.cpp motion/movement_primitives.cpp
          motion/planning_levels.cpp motion/motion_features.cpp motion/least_norm_ik.cpp motion/potential_energy_ik.cpp
          motion/arm_scene.cpp motion/virtual_human.cpp motion/exponential_density.cpp motion/demonstration_labels.cpp
          motion/decision_model.cpp motion/coupling_layout.cpp motion/coupling_network.cpp motion/ihmp.cpp motion/ihmp_model_file.cpp motion/opensim_motion.cpp
          motion/arm_csv.cpp
  DEPS sinergia::common)

# The arm's scene and robot files (YAML, through the scene module's typed reader).
sinergia_core_module(motion_scene
  SOURCES motion/arm_scene_loader.cpp motion/arm_display_scene.cpp
  DEPS sinergia::motion sinergia::scene)
target_link_libraries(sinergia_motion_scene PRIVATE yaml-cpp)
