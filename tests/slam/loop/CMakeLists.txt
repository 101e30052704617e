regolith_test(test_slam_loop LABEL unit DEPS regolith_slam_loop)
add_subdirectory(match3d)
add_subdirectory(bow)
add_subdirectory(matchkf)
