# Integration tests: seatpan-service runs as a separate process (started and stopped by the test
# fixture in process_control.cpp), clients are seatpan-request processes or an in-process dds::Client.
# Every DDS process uses the loopback config; each test gets its own domain id and the binary a
# Discovery Tag with its pid, so concurrent runs never talk to each other.
if(NOT TARGET seatpan-service OR NOT TARGET seatpan-request)
  return()
endif()
add_executable(integration_tests service_fixture.cpp service_test.cpp lifecycle_test.cpp memory_test.cpp
                                 request_id_test.cpp forgery_test.cpp durability_test.cpp store_fault_test.cpp
                                 peer_limits_test.cpp agreement_test.cpp)
target_link_libraries(integration_tests PRIVATE seatpan_dds seatpan_app GTest::gtest_main)
target_compile_definitions(integration_tests PRIVATE
  SEATPAN_SERVICE_EXE="$<TARGET_FILE:seatpan-service>"
  SEATPAN_REQUEST_EXE="$<TARGET_FILE:seatpan-request>"
  SEATPAN_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/tests/dds/loopback.xml")
add_dependencies(integration_tests seatpan-service seatpan-request)
gtest_discover_tests(integration_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "integration."
  PROPERTIES TIMEOUT 180)
