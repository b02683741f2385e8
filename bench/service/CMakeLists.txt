# Service overhead (request->result latency minus the solver's own time) and a burst of 100 cheap
# requests; run.sh starts the service and puts the figures next to ddsperf's round trip. Prints figures,
# never pass/fail on time.
if(NOT TARGET seatpan_dds)
  return()
endif()
add_executable(bench_service bench_service.cpp)
target_link_libraries(bench_service PRIVATE seatpan_dds seatpan_app CLI11::CLI11 fmt::fmt)

# Replicas: throughput with 1, 2, 4 replicas, overhead and discovery up to 8 (replicas.sh drives it).
add_executable(bench_replicas bench_replicas.cpp)
target_link_libraries(bench_replicas PRIVATE seatpan_dds seatpan_app CLI11::CLI11 fmt::fmt)
