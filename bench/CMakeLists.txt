# SPDX-License-Identifier: LGPL-3.0-or-later
# Benchmarks (Google Benchmark): built by default, never run by the tests.
find_package(benchmark REQUIRED)
add_executable(bench_two_robot bench_two_robot.cpp)
target_link_libraries(bench_two_robot PRIVATE ponyx::lab benchmark::benchmark)
target_compile_definitions(bench_two_robot PRIVATE PONYX_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_executable(bench_n_robot bench_n_robot.cpp)
target_link_libraries(bench_n_robot PRIVATE ponyx::lab benchmark::benchmark)
target_include_directories(bench_n_robot PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the chain filter
add_executable(bench_grid bench_grid.cpp)
target_link_libraries(bench_grid PRIVATE ponyx::lab benchmark::benchmark)
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE ponyx::ponyx benchmark::benchmark)
add_executable(bench_graph bench_graph.cpp)
target_link_libraries(bench_graph PRIVATE ponyx::ponyx benchmark::benchmark)
