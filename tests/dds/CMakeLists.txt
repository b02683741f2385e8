# Unit tests of the DDS plumbing that need no second process: request validation, the result store,
# the answer codecs, the bounded queue. (The loopback XML config of every DDS test also lives here.)
if(NOT TARGET seatpan_dds)
  return()
endif()
add_executable(dds_unit_tests request_spec_test.cpp result_store_test.cpp answer_codec_test.cpp
                              bounded_queue_test.cpp service_config_test.cpp)
target_link_libraries(dds_unit_tests PRIVATE seatpan_dds seatpan_test_main CLI11::CLI11)
gtest_discover_tests(dds_unit_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "dds." PROPERTIES LABELS "unit")
