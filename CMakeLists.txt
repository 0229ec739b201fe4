cmake_minimum_required(VERSION 3.22)
# C is needed as well as C++: the idlc-generated type support is C, and Debian's PCL config
# pulls in VTK whose MPI target needs MPI::MPI_C.
project(superion VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the user chose otherwise; never forced.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every executable lands in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SUPERION_BUILD_TESTS "Build the test suite" ON)
option(SUPERION_BUILD_BENCH "Build benchmarks and evaluators" ON)
option(SUPERION_WERROR "Treat warnings as errors" OFF)
# Hardening (docs/hardening.md): sanitizers for every target, and libFuzzer targets (clang).
option(SUPERION_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CompilerOptions)
include(Ccache)
include(Fuzzing)
include(Sanitizers)

find_package(Threads REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
# Only the point types and common containers are needed for the wire conversions.
find_package(PCL REQUIRED COMPONENTS common)

add_subdirectory(idl)
add_subdirectory(engine/common)
add_subdirectory(engine/transport)
add_subdirectory(drivers/camera)
add_subdirectory(drivers/sim)
add_subdirectory(engine/vision)
add_subdirectory(engine/servo)
add_subdirectory(engine/recognition)
add_subdirectory(drivers/cloud)
add_subdirectory(engine/bag)
add_subdirectory(engine/runtime)
add_subdirectory(engine/record)
add_subdirectory(engine/apps/bag)
add_subdirectory(engine/apps/bus)
add_subdirectory(engine/apps/demo)
add_subdirectory(engine/apps/engine)
add_subdirectory(engine/apps/eval)
add_subdirectory(engine/apps/record)
add_subdirectory(console)
add_subdirectory(engine/apps/replay)
add_subdirectory(engine/apps/sim)

if(SUPERION_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# Fuzz targets (SUPERION_FUZZ) and their corpus replays as ordinary tests (SUPERION_BUILD_TESTS).
if(SUPERION_FUZZ OR SUPERION_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()

if(SUPERION_BUILD_BENCH)
  add_subdirectory(bench)
endif()
