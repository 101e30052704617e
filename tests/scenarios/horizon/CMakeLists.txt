# No shipped scenario shows the edge of the world (issue 14): every scenario, full and quick, one
# CTest test each, so they spread over ctest -j2 and stay out of the long test_scenarios process.
regolith_test(test_horizon LABEL scenario DEPS regolith_scenarios)
