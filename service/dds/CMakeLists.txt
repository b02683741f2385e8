# The DDS service and client. seatpan_dds holds everything but the two main()s so that the integration
# tests and the benchmark drive the same code.
find_package(Threads REQUIRED)
file(GLOB SEATPAN_DDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER SEATPAN_DDS_SOURCES EXCLUDE REGEX "_main\\.cpp$")
add_library(seatpan_dds STATIC ${SEATPAN_DDS_SOURCES})
target_include_directories(seatpan_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(seatpan_dds PRIVATE SEATPAN_VERSION="${PROJECT_VERSION}")
# Public: the headers use the IDL's types, dds.h, nlohmann, std::thread and the app's JobSpec/JobResult
# and app::validate (the solver stays out of here: the service receives run_job as a function). SQLite
# (behind forward declarations) and fmt are used inside only.
target_link_libraries(seatpan_dds PUBLIC seatpan_idl seatpan_app CycloneDDS::ddsc nlohmann_json::nlohmann_json
                                         Threads::Threads
                                  PRIVATE SQLite::SQLite3 fmt::fmt CLI11::CLI11)

add_executable(seatpan-service src/service_main.cpp)
target_link_libraries(seatpan-service PRIVATE seatpan_dds seatpan_app CLI11::CLI11 fmt::fmt)

add_executable(seatpan-request src/request_main.cpp)
target_link_libraries(seatpan-request PRIVATE seatpan_dds seatpan_app CLI11::CLI11 fmt::fmt)
target_compile_definitions(seatpan-service PRIVATE SEATPAN_VERSION="${PROJECT_VERSION}")
target_compile_definitions(seatpan-request PRIVATE SEATPAN_VERSION="${PROJECT_VERSION}")

install(TARGETS seatpan-service seatpan-request RUNTIME DESTINATION bin)
