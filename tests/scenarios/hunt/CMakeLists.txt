# `regolith hunt` through the CLI (issue 34): a tiny quick hunt end to end, its shrunk failure
# re-run alone by `regolith run` (exit 2), and the resume and --emit-jobs paths.
regolith_test(test_hunt_cli LABEL scenario DEPS)
target_compile_definitions(test_hunt_cli PRIVATE REGOLITH_CLI="$<TARGET_FILE:regolith>")
add_dependencies(test_hunt_cli regolith)
