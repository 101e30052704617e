regolith_test(test_cli LABEL unit DEPS)
target_compile_definitions(test_cli PRIVATE REGOLITH_CLI="$<TARGET_FILE:regolith>")
add_dependencies(test_cli regolith)
