add_executable(app_tests job_spec_test.cpp run_job_test.cpp schema_test.cpp progress_meter_test.cpp
                         seat_fields_test.cpp)
target_link_libraries(app_tests PRIVATE seatpan_app seatpan_test_main)
target_compile_definitions(app_tests PRIVATE SEATPAN_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
if(TARGET seatpan)
  # seat_fields_test.cpp runs the `seatpan` program (its STHT against the spine's evaluation).
  target_compile_definitions(app_tests PRIVATE SEATPAN_CLI_EXE="$<TARGET_FILE:seatpan>")
  add_dependencies(app_tests seatpan)
endif()
gtest_discover_tests(app_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "app."
                     TEST_FILTER "JobSpec*:JobSchema*:Progress*" PROPERTIES LABELS "unit")
gtest_discover_tests(app_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "app."
                     TEST_FILTER "-JobSpec*:JobSchema*:Progress*" PROPERTIES LABELS "verification")

# The command-line contract of docs/cli.md, checked on the built binary.
add_test(NAME cli.contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:seatpan>)
set_tests_properties(cli.contract PROPERTIES TIMEOUT 900 LABELS "slow")
# `seatpan report` runs gnuplot without a shell and fails clearly without it (cli_report.sh).
add_test(NAME cli.report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_report.sh $<TARGET_FILE:seatpan>)
set_tests_properties(cli.report PROPERTIES TIMEOUT 900 LABELS "slow")
# Usage errors exit 2 with a short message, --version prints one line, for all three programs.
if(TARGET seatpan-service AND TARGET seatpan-request)
  add_test(NAME cli.usage COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage.sh $<TARGET_FILE:seatpan>
           $<TARGET_FILE:seatpan-service> $<TARGET_FILE:seatpan-request>)
else()
  add_test(NAME cli.usage COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage.sh $<TARGET_FILE:seatpan>)
endif()
set_tests_properties(cli.usage PROPERTIES LABELS "verification")
# Progress counts and ETA on a terminal, Ctrl-C during a report, replacing a report (cli_progress.sh).
add_test(NAME cli.progress COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_progress.sh $<TARGET_FILE:seatpan>)
set_tests_properties(cli.progress PROPERTIES TIMEOUT 900 LABELS "slow")
# The exported CalculiX deck reproduces `seatpan modes --preload off` (cli_ccx_deck.sh; skipped without ccx).
add_test(NAME cli.ccx_deck COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_ccx_deck.sh $<TARGET_FILE:seatpan>)
set_tests_properties(cli.ccx_deck PROPERTIES TIMEOUT 1200 SKIP_RETURN_CODE 77 LABELS "ccx")
