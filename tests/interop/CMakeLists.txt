# Interoperability with other DDS vendors. The IDL must compile with every IDL compiler installed
# (scripts/interop/check-idl: idlc always, fastddsgen and omniidl when present). The Fast DDS client
# (fastdds/) is a project of its own, built and run by scripts/interop/fastdds-client, not by this build.
add_test(NAME interop.idl_compilers COMMAND ${PROJECT_SOURCE_DIR}/scripts/interop/check-idl)
set_tests_properties(interop.idl_compilers PROPERTIES LABELS "unit" TIMEOUT 120)
