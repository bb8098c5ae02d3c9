find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Test support: the fixtures' monitor captures (NAME.bin.gz + NAME.jsonl.gz), for the live
# client's tests and benchmarks and the loopback server that replays them.
add_library(fieldlens_capture_file STATIC support/capture_file.cpp)
target_include_directories(fieldlens_capture_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_capture_file PUBLIC ZLIB::ZLIB PRIVATE nlohmann_json::nlohmann_json fieldlens_warnings)

# The benchmarks build with the release flags, like the code they time.
add_subdirectory(benchmarks)

# Test code builds at -O1: about 30 % less compile time than -O3 for a gtest file, and the
# libraries under test keep the release flags (ISO C++: no FP contraction, so no result moves).
if(NOT FIELDLENS_SANITIZE)
  add_compile_options(-O1)
endif()

# One folder per library under test; each adds its own executables.
add_subdirectory(model)
add_subdirectory(monitor)
add_subdirectory(agentlog)
add_subdirectory(app)
add_subdirectory(fuzz)
add_subdirectory(text)

# The .deb (cpack -G DEB) installs into a temporary root and runs from there (not in the
# sanitizer builds: their binary is not what users install).
if(NOT FIELDLENS_SANITIZE)
  add_test(NAME deb_package_installs_and_runs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION} ${FIELDLENS_FIXTURES_DIR}/game4_short_v6.rcg.gz)
  set_tests_properties(deb_package_installs_and_runs PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
