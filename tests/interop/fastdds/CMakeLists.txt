# A seatpan client written with eProsima Fast DDS from idl/seatpan.idl and docs/service.md alone, to test
# the wire contract against another vendor. A project of its own, NOT part of seatpan's build: it needs
# `apt-get install libfastrtps-dev fastddsgen` (Fast DDS 2.9.1, Fast CDR 1.0 on Debian bookworm).
# scripts/interop/fastdds-client builds it and runs it against a seatpan-service on loopback.
cmake_minimum_required(VERSION 3.16)
project(seatpan_fastdds_client CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(IDL ${CMAKE_CURRENT_SOURCE_DIR}/../../../idl/seatpan.idl)
set(GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_custom_command(OUTPUT ${GEN}/seatpan.cxx ${GEN}/seatpanPubSubTypes.cxx
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN}
  COMMAND ${FASTDDSGEN} -replace -d ${GEN} ${IDL}
  DEPENDS ${IDL} VERBATIM)
add_executable(seatpan-fastdds-client fastdds_client.cpp ${GEN}/seatpan.cxx
                                      ${GEN}/seatpanPubSubTypes.cxx)
target_include_directories(seatpan-fastdds-client PRIVATE ${GEN})
set_source_files_properties(${GEN}/seatpan.cxx PROPERTIES
  COMPILE_OPTIONS "-include;${CMAKE_CURRENT_SOURCE_DIR}/bounds_in_scope.hpp")
target_link_libraries(seatpan-fastdds-client PRIVATE fastrtps fastcdr)
target_compile_definitions(seatpan-fastdds-client PRIVATE FASTDDS_VERSION_TEXT="${fastrtps_VERSION}")
