# optimizer_spine.* — the NLopt driver on the coarse FE spine against a reduced sweep reference.
# ~120 coarse FE evaluations (~2 s each on the 2-core CI machine): hence the generous timeout.
add_executable(optimizer_spine_tests optimum_vs_sweep_test.cpp disc_selection_fe_test.cpp)
target_link_libraries(optimizer_spine_tests PRIVATE seatpan_app GTest::gtest_main)
gtest_discover_tests(optimizer_spine_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "optimizer_spine."
                     PROPERTIES TIMEOUT 1200)
