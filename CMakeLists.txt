cmake_minimum_required(VERSION 3.25)
# C is required: idlc_generate emits C sources that a CXX-only project silently skips.
project(seatpan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -O2 rather than CMake's default -O3 for Release: the same speed for this sparse/Eigen code, markedly
# shorter compile times on the project's 2-core machines.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)

option(SEATPAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEATPAN_WERROR "Treat warnings as errors" OFF)
option(SEATPAN_BUILD_TESTS "Build the test suite" ON)
option(SEATPAN_BUILD_BENCH "Build the benchmarks" ON)
option(SEATPAN_BUILD_SERVICE "Build the DDS service and client (needs Cyclone DDS)" ON)
option(SEATPAN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; scripts/fuzz)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SEATPAN_WERROR)
  add_compile_options(-Werror)
endif()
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
