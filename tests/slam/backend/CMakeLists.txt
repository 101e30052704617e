regolith_test(test_slam_backend LABEL unit DEPS regolith_slam_backend)

# Pose-graph update time at 100 and 1000 submaps (not a test; run by hand or `regolith bench`).
if(REGOLITH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_posegraph bench/bench_posegraph.cpp)
  target_link_libraries(bench_posegraph PRIVATE regolith_slam_backend benchmark::benchmark)
  regolith_target_defaults(bench_posegraph)
endif()
