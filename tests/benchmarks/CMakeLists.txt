# Google Benchmark executables, one per area (model_*, monitor_*, app_*). Not run by ctest.
# To add one: add_executable(NAME NAME.cpp) + target_link_libraries(... benchmark::benchmark).

add_executable(model_grid_benchmark model_grid_benchmark.cpp)
target_link_libraries(model_grid_benchmark PRIVATE fieldlens_model benchmark::benchmark
                      fieldlens_warnings)

add_executable(monitor_live_benchmark monitor_live_benchmark.cpp)
target_link_libraries(monitor_live_benchmark PRIVATE fieldlens_loopback_server benchmark::benchmark
                      fieldlens_warnings)

# 1,000,000 live shows with and without Timeline's memory bound, and seeks into spilled shows.
add_executable(monitor_memory_benchmark monitor_memory_benchmark.cpp)
target_link_libraries(monitor_memory_benchmark PRIVATE fieldlens_loopback_server benchmark::benchmark
                      fieldlens_warnings)

add_executable(app_frame_benchmark app_frame_benchmark.cpp)
target_link_libraries(app_frame_benchmark PRIVATE fieldlens_frame benchmark::benchmark fieldlens_warnings)

add_executable(monitor_load_benchmark monitor_load_benchmark.cpp)
target_link_libraries(monitor_load_benchmark PRIVATE fieldlens_monitor benchmark::benchmark ZLIB::ZLIB
                      fieldlens_warnings)
target_compile_definitions(monitor_load_benchmark PRIVATE
                           FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")

add_executable(decide_benchmark decide_benchmark.cpp ${PROJECT_SOURCE_DIR}/app/cli/decision_json.cpp)
target_include_directories(decide_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(decide_benchmark PRIVATE fieldlens_scene benchmark::benchmark fieldlens_warnings)

# The agents' debug logs of a full game, all 22 players (~1.5 GB, built from game5_debug in a
# temp dir): index, one cycle's decode, search across all.
add_executable(agentlog_benchmark agentlog_benchmark.cpp live_debug_benchmark.cpp)
target_link_libraries(agentlog_benchmark PRIVATE fieldlens_agentlog benchmark::benchmark ZLIB::ZLIB
                      fieldlens_warnings)
target_include_directories(agentlog_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(agentlog_benchmark PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
