regolith_test(test_slam_bow LABEL unit DEPS regolith_slam_bow)

# Transform, query and load times (not a test; `build/bin/bench_bow`).
if(REGOLITH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_bow bench/bench_bow.cpp)
  target_link_libraries(bench_bow PRIVATE regolith_slam_bow benchmark::benchmark)
  regolith_target_defaults(bench_bow)
endif()
