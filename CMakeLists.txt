cmake_minimum_required(VERSION 3.25)
# Defaults, as cache entries set before project() so that project() keeps them and a -D on the command
# line (or an existing cache) wins. Release by default; -O2 rather than CMake's -O3 for Release: the same
# speed for this sparse/Eigen code, markedly shorter compile times on the project's 2-core machines.
set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (single-configuration generators)")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags")
# C is required: idlc_generate emits C sources that a CXX-only project silently skips.
project(seatpan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(SEATPAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEATPAN_WERROR "Treat warnings as errors" OFF)
option(SEATPAN_BUILD_TESTS "Build the test suite" ON)
option(SEATPAN_BUILD_BENCH "Build the benchmarks" ON)
option(SEATPAN_BUILD_SERVICE "Build the DDS service and client (needs Cyclone DDS)" ON)
option(SEATPAN_CONTAINER_TESTS "Register docker/test-image as the test container.image (podman, root)" OFF)
option(SEATPAN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; scripts/fuzz)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Sanitizers on everything, generated C included: one instrumented process or none.
if(SEATPAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SEATPAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEATPAN_FUZZ needs clang for C and C++ (scripts/fuzz sets CC=clang-14 CXX=clang++-14)")
  endif()
  # Coverage feedback for libFuzzer in every object; the fuzz targets alone link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

add_subdirectory(solver)
add_subdirectory(optimizer)
if(SEATPAN_BUILD_SERVICE AND EXISTS ${PROJECT_SOURCE_DIR}/idl/CMakeLists.txt)
  add_subdirectory(idl)
endif()
add_subdirectory(service)

if(SEATPAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEATPAN_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The warnings on every target built from the project's own sources (cmake/Warnings.cmake).
seatpan_warn_own_targets(${PROJECT_SOURCE_DIR})
