# Integration tests: seatpan-service runs as a separate process (started and stopped by the test
# fixture in process_control.cpp), clients are seatpan-request processes or an in-process dds::Client.
# Every DDS process uses the loopback config; each test gets its own domain id and the binary a
# Discovery Tag with its pid, so concurrent runs never talk to each other.
if(NOT TARGET seatpan-service OR NOT TARGET seatpan-request)
  return()
endif()
add_executable(integration_tests service_fixture.cpp service_test.cpp lifecycle_test.cpp memory_test.cpp
                                 request_id_test.cpp forgery_test.cpp durability_test.cpp store_fault_test.cpp
                                 peer_limits_test.cpp agreement_test.cpp seat_test.cpp
                                 no_service_test.cpp security_test.cpp config_test.cpp peer_watch_test.cpp)
target_link_libraries(integration_tests PRIVATE seatpan_dds seatpan_app seatpan_test_main nlohmann_json::nlohmann_json)
target_compile_definitions(integration_tests PRIVATE
  SEATPAN_SERVICE_EXE="$<TARGET_FILE:seatpan-service>"
  SEATPAN_REQUEST_EXE="$<TARGET_FILE:seatpan-request>"
  SEATPAN_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/tests/dds/loopback.xml"
  SEATPAN_SECURITY_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/dds-security")
add_dependencies(integration_tests seatpan-service seatpan-request)
gtest_discover_tests(integration_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "integration."
  PROPERTIES TIMEOUT 180 LABELS "dds")

# A client of DesignRequest as schema 1 first shipped (schema1/): an older client is still answered as
# before (test ServiceTest.Schema1ClientIsAnsweredAsBefore). Its types have the current ones' C names, so
# it is a program of its own that links none of the project's DDS libraries.
idlc_generate(TARGET seatpan_schema1_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/schema1/seatpan_schema1.idl)
add_library(seatpan_schema1_idl STATIC)
target_link_libraries(seatpan_schema1_idl PRIVATE seatpan_schema1_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(seatpan_schema1_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(seatpan_schema1_idl PROPERTIES SEATPAN_GENERATED_CODE TRUE)
add_executable(schema1_client schema1/schema1_client.cpp ${PROJECT_SOURCE_DIR}/service/dds/src/qos_profiles.cpp)
target_include_directories(schema1_client PRIVATE ${PROJECT_SOURCE_DIR}/service/dds/include)
target_link_libraries(schema1_client PRIVATE seatpan_schema1_idl nlohmann_json::nlohmann_json)
target_compile_definitions(integration_tests PRIVATE SEATPAN_SCHEMA1_CLIENT_EXE="$<TARGET_FILE:schema1_client>")
add_dependencies(integration_tests schema1_client)
