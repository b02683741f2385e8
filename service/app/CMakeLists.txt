# The application layer: the job schema (one table of fields and limits), its validation, JSON and
# command-line forms, and run_job. Shared by the `seatpan` CLI and the DDS service; knows no DDS.
file(GLOB SEATPAN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seatpan_app ${SEATPAN_APP_SOURCES})
add_library(seatpan::app ALIAS seatpan_app)
target_include_directories(seatpan_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Public: the headers include the optimizer's, the spine's and the comfort library's types, nlohmann (the codec) and CLI11
# (cli_options.hpp). fmt is used inside only.
target_link_libraries(seatpan_app PUBLIC seatpan_optimizer seatpan_spine seatpan_comfort nlohmann_json::nlohmann_json CLI11::CLI11
                                  PRIVATE fmt::fmt)
