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

# A sanitizer build (README, "Tests"): FIELDLENS_SANITIZE=address,undefined or thread, in a
# build folder of its own. -O1 with line tables: fast enough to run the tests, short to build.
set(FIELDLENS_SANITIZE "" CACHE STRING "Build with -fsanitize=<list> (address,undefined or thread)")
if(FIELDLENS_SANITIZE)
  add_compile_options(-fsanitize=${FIELDLENS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FIELDLENS_SANITIZE})
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -g1 -DNDEBUG")
endif()

# CMake's unity build, 8 sources a translation unit: a clean build then compiles the heavy headers
# (CLI11, GoogleTest, nlohmann::json, Eigen) once a batch instead of once a file. setup.sh turns it
# on for the build folders it makes; left off, an edit recompiles its one file, not its batch.
# Sources with options of their own (control_grid.cpp, calibration.cpp) are compiled alone.
option(FIELDLENS_UNITY_BUILD "Compile the sources in batches of 8 (faster clean builds)" OFF)
if(FIELDLENS_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
  # A batch #includes its .cpp files, so GCC takes a test fixture in an anonymous namespace,
  # which TEST_F derives from, as a header's type used by another file's class: a false warning.
  target_compile_options(fieldlens_warnings INTERFACE -Wno-subobject-linkage)
endif()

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
add_subdirectory(agentlog)  # librcsc agents' debug logs and debug-server messages
add_subdirectory(app)
add_subdirectory(app/scene)  # what-if scene files: needs fieldlens_embedded from app/

# `cpack -G DEB` in the build folder: an installable fieldlens_<version>_<arch>.deb whose
# dependencies dpkg-shlibdeps reads off the binary (Debian package names).
set(CPACK_PACKAGE_NAME fieldlens)
set(CPACK_PACKAGE_VENDOR "fieldlens developers")
set(CPACK_PACKAGE_CONTACT "fieldlens developers <fieldlens@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "visual debugger and field analyser for RoboCup Soccer Simulation 2D")
set(CPACK_PACKAGE_INSTALL_DIRECTORY fieldlens)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Mesa's drivers are loaded at run time (GLVND), so dpkg-shlibdeps cannot see them.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri, libegl-mesa0, libglx-mesa0")
include(CPack)

if(FIELDLENS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
