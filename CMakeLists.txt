cmake_minimum_required(VERSION 3.25)
project(fieldlens VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FIELDLENS_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ON)
option(FIELDLENS_NATIVE "Tune for this CPU (-march=native); the grid vectorises only with it" ON)

# Warnings for our own targets only (not for system headers).
add_library(fieldlens_warnings INTERFACE)
target_compile_options(fieldlens_warnings INTERFACE -Wall -Wextra)
if(FIELDLENS_NATIVE)
  add_compile_options(-march=native)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(glfw3 3.3 REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL GLX)
find_package(X11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # whole-buffer gzip inflate

# Where the shared fixtures live (read-only, beside the checkout); tests skip when absent.
set(FIELDLENS_FIXTURES_DIR "${CMAKE_SOURCE_DIR}/../shared/fixtures" CACHE PATH "rcssserver recordings")

add_subdirectory(text)   # untrusted strings made safe for JSON, terminal, ImGui, file names
add_subdirectory(model)
add_subdirectory(monitor)
add_subdirectory(app)
add_subdirectory(app/scene)  # what-if scene files: needs fieldlens_embedded from app/

if(FIELDLENS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
