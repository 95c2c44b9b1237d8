find_package(benchmark REQUIRED)

# Cost of one full collision check: bundled primitives vs the real UR5 meshes.
add_executable(bench_collision bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE sinergia::collision sinergia::scene benchmark::benchmark sinergia::warnings)
target_compile_definitions(bench_collision PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A batch of seeded dual-arm queries with RRTConnect: medians per query.
add_executable(bench_planning bench_planning.cpp)
target_link_libraries(bench_planning PRIVATE sinergia::planning sinergia::collision sinergia::scene sinergia::warnings)
target_compile_definitions(bench_planning PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Task plans on one thread and on two: wall time ratio, and the same results on both.
add_executable(bench_task_threads bench_task_threads.cpp)
target_link_libraries(bench_task_threads PRIVATE sinergia::planning sinergia::collision sinergia::scene sinergia::warnings)
target_compile_definitions(bench_task_threads PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The human-likeness index of a long path against a velocity partition.
add_executable(bench_human_likeness bench_human_likeness.cpp)
target_link_libraries(bench_human_likeness PRIVATE sinergia::synergy benchmark::benchmark sinergia::warnings)

# Frame rate of the 3-D view (needs a display: run under xvfb-run), grid alone as the baseline.
add_executable(bench_scene_view bench_scene_view.cpp)
target_link_libraries(bench_scene_view PRIVATE sinergia_widgets sinergia::scene sinergia::warnings)
target_include_directories(bench_scene_view PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_scene_view PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whether time limits hold: every planner on unsolvable queries, wall clock against the limit.
add_executable(bench_time_limits bench_time_limits.cpp)
target_link_libraries(bench_time_limits PRIVATE sinergia::planning sinergia::collision sinergia::scene sinergia::warnings)

# Resident memory over 1000 consecutive plans in one process.
add_executable(bench_plan_memory bench_plan_memory.cpp)
target_link_libraries(bench_plan_memory PRIVATE sinergia::planning sinergia::collision sinergia::scene sinergia::warnings)
target_compile_definitions(bench_plan_memory PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One IK query of each method of seed 002 on the circle study's targets (the issue: under 1 ms).
add_executable(bench_arm_ik bench_arm_ik.cpp)
target_link_libraries(bench_arm_ik PRIVATE sinergia::motion benchmark::benchmark sinergia::warnings)

# The mobile base (seed 000): the annular-sector partition of the walker's 216 demonstrations
# (the issue: under 10 s on one core), the walk and the marker mapping before it.
add_executable(bench_mobile_base bench_mobile_base.cpp)
target_link_libraries(bench_mobile_base PRIVATE sinergia::base benchmark::benchmark sinergia::warnings)
target_compile_definitions(bench_mobile_base PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Kautham's demo problems planned as Kautham plans them: median time, checks, time per check.
add_executable(bench_kautham bench_kautham.cpp)
target_link_libraries(bench_kautham PRIVATE sinergia::interop sinergia::experiments sinergia::warnings)
target_compile_definitions(bench_kautham PRIVATE SINERGIA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
