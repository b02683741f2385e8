# optimizer_spine.* — the NLopt driver on the coarse FE spine against a reduced sweep reference.
# ~120 coarse FE evaluations (~2 s each on the 2-core CI machine), and the design search against its
# grids (~2 x 180 seated-cushion evaluations, ~0.5 s each): hence the generous timeout.
add_executable(optimizer_spine_tests optimum_vs_sweep_test.cpp disc_selection_fe_test.cpp design_vs_grid_test.cpp)
target_link_libraries(optimizer_spine_tests PRIVATE seatpan_app seatpan_test_main)
gtest_discover_tests(optimizer_spine_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "optimizer_spine."
                     PROPERTIES TIMEOUT 1200 LABELS "slow")
