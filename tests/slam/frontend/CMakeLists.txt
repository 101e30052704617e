regolith_test(test_slam_frontend LABEL unit DEPS regolith_slam_frontend regolith_slam_vio)

# Per-frame time of SGM depth + submap building at 688×512 (not a test; run by hand or `regolith bench`).
if(REGOLITH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_frontend bench/bench_frontend.cpp)
  target_link_libraries(bench_frontend PRIVATE regolith_slam_submap benchmark::benchmark)
  regolith_target_defaults(bench_frontend)
endif()
