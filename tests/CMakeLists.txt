find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# One folder per library under test; each adds its own executables.
add_subdirectory(model)
add_subdirectory(monitor)
add_subdirectory(app)
add_subdirectory(benchmarks)
add_subdirectory(fuzz)
add_subdirectory(text)
