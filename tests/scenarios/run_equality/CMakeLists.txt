# `regolith run` (one front end, one back end per strategy) against four separate `regolith slam`
# runs on the dataset it saved (issue 9): the same trajectories and constraints, and the time of
# each, measured in the same test.
regolith_test(test_run_equality LABEL scenario DEPS)
target_compile_definitions(test_run_equality PRIVATE REGOLITH_CLI="$<TARGET_FILE:regolith>")
add_dependencies(test_run_equality regolith)
