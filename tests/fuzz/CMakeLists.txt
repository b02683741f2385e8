# libFuzzer targets for every parser of outside input (docs/fuzzing.md). Built only with -DSEATPAN_FUZZ=ON
# and clang, in their own build directory (scripts/fuzz uses build-fuzz/), so the normal build is untouched.
if(NOT SEATPAN_FUZZ)
  return()
endif()

# The parsers are compiled from their own sources rather than through the whole seatpan_spine/seatpan_app
# libraries: those pull in the FE solver and the optimizer (about 60 more instrumented files), which no
# parser calls; likewise only the readers of seatpan_comfort. Files added to a parser must be added here.
set(SPINE ${PROJECT_SOURCE_DIR}/solver/spine)
add_library(seatpan_fuzz_spine_data STATIC ${SPINE}/src/data_files.cpp ${SPINE}/src/anatomy.cpp
            ${SPINE}/src/calibration.cpp ${SPINE}/src/posture.cpp ${SPINE}/src/evaluation_damping.cpp
            ${SPINE}/src/seat_data.cpp)
target_include_directories(seatpan_fuzz_spine_data PUBLIC ${SPINE}/include ${PROJECT_SOURCE_DIR}/solver/include)
target_link_libraries(seatpan_fuzz_spine_data PUBLIC nlohmann_json::nlohmann_json
                                                     fmt::fmt Eigen3::Eigen)
target_compile_definitions(seatpan_fuzz_spine_data PRIVATE SEATPAN_SOURCE_DATA_DIR="${SPINE}/data"
                           SEATPAN_RELATIVE_DATA_DIR="share/seatpan/data"
                           SEATPAN_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/seatpan/data")

set(APP ${PROJECT_SOURCE_DIR}/service/app)
add_library(seatpan_fuzz_app STATIC ${APP}/src/job_json.cpp ${APP}/src/schema.cpp)
target_include_directories(seatpan_fuzz_app PUBLIC ${APP}/include ${PROJECT_SOURCE_DIR}/optimizer/include)
# validate() checks disc names against the default anatomy; the DDS validator parses NLopt algorithm names.
target_sources(seatpan_fuzz_app PRIVATE ${PROJECT_SOURCE_DIR}/optimizer/src/algorithm.cpp)
target_link_libraries(seatpan_fuzz_app PUBLIC seatpan_fuzz_spine_data NLopt::nlopt nlohmann_json::nlohmann_json
                                              fmt::fmt)

function(seatpan_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

set(COMFORT ${PROJECT_SOURCE_DIR}/solver/comfort)
add_library(seatpan_fuzz_comfort_data STATIC ${COMFORT}/src/excitation_files.cpp ${COMFORT}/src/signals.cpp
                                             ${COMFORT}/src/quarter_car.cpp)
target_include_directories(seatpan_fuzz_comfort_data PUBLIC ${COMFORT}/include)
target_link_libraries(seatpan_fuzz_comfort_data PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(seatpan_fuzz_comfort_data PRIVATE SEATPAN_COMFORT_SOURCE_DATA_DIR="${COMFORT}/data"
                           SEATPAN_COMFORT_RELATIVE_DATA_DIR="share/seatpan/data"
                           SEATPAN_COMFORT_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/seatpan/data")

seatpan_fuzz_target(fuzz_request seatpan_fuzz_app seatpan_idl fmt::fmt)
target_sources(fuzz_request PRIVATE ${PROJECT_SOURCE_DIR}/service/dds/src/request_spec.cpp)
target_include_directories(fuzz_request PRIVATE ${PROJECT_SOURCE_DIR}/service/dds/include)
seatpan_fuzz_target(fuzz_job_json seatpan_fuzz_app)
seatpan_fuzz_target(fuzz_psd_csv seatpan_fuzz_comfort_data)
seatpan_fuzz_target(fuzz_time_history_csv seatpan_fuzz_comfort_data)
seatpan_fuzz_target(fuzz_quarter_car seatpan_fuzz_comfort_data)
seatpan_fuzz_target(fuzz_anatomy seatpan_fuzz_spine_data)
seatpan_fuzz_target(fuzz_calibrations seatpan_fuzz_spine_data)
seatpan_fuzz_target(fuzz_damping seatpan_fuzz_spine_data)
seatpan_fuzz_target(fuzz_posture seatpan_fuzz_spine_data)
seatpan_fuzz_target(fuzz_seat seatpan_fuzz_spine_data)
