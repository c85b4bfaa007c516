cmake_minimum_required(VERSION 3.25)
project(pourlab VERSION 0.1.0 LANGUAGES C CXX)

# Pourlab: a cooking and lab training game on a particle-and-volume liquid model.
# Layout and data flow: docs/architecture.md. Every part has its own CMakeLists.txt.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Executables land in DIR/bin (the README promises DIR/bin/pourlab).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(POURLAB_TESTS "Build the unit tests" ON)
option(POURLAB_BENCHMARKS "Build the Google Benchmark suites" ON)
option(POURLAB_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# Determinism is a feature (docs/liquid.md, "Determinism"): the same binary and inputs give
# the same state hash, so no fused multiply-add contraction and no fast-math anywhere. The
# x86-64 level (cmake/x86_64_level.cmake) then changes speed, not results.
add_compile_options(-ffp-contract=off -fno-fast-math)
# Eigen's own SIMD code calls fused multiply-adds by intrinsic where the level has FMA (3x3
# products, for one) and picks its packet width from the level, which -ffp-contract cannot
# stop: its explicit vectorization is off, so an Eigen expression is the same scalar IEEE
# operations at every level (engine/geometry/geometry.hpp refuses to compile otherwise).
add_compile_definitions(EIGEN_DONT_VECTORIZE)
include(cmake/x86_64_level.cmake)
include(cmake/warnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# Every part is a library whose include directory holds only its public headers
# (cmake/part_headers.cmake); a part links the parts below it, never one above
# (docs/architecture.md, "Layers"; tests/layers checks it).
include(cmake/part_headers.cmake)
include(cmake/data_layout.cmake)

# The version is known to the code (replays record it): pourlab/version.hpp, for whatever
# links pourlab_version. The source tree's path is not (docs/install.md): the data folder's
# layout, which the build tree mirrors, comes from cmake/data_layout.cmake.
configure_file(engine/version.hpp.in ${CMAKE_BINARY_DIR}/generated/version/pourlab/version.hpp @ONLY)
add_library(pourlab_version INTERFACE)
target_include_directories(pourlab_version INTERFACE ${CMAKE_BINARY_DIR}/generated/version)

if(POURLAB_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(POURLAB_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(engine)
add_subdirectory(game)
# cmake --install and the .deb (CPack): docs/install.md.
include(cmake/install.cmake)
if(POURLAB_TESTS)
  add_subdirectory(tests)
endif()
