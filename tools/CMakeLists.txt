# The `regolith` CLI: every subcommand is one cmd_*.cpp in tools/regolith that registers itself.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regolith/*.cpp)
add_executable(regolith ${cli_sources})
target_link_libraries(regolith PRIVATE regolith_scenarios CLI11::CLI11 yaml-cpp)
regolith_target_defaults(regolith)
target_compile_definitions(regolith PRIVATE REGOLITH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
