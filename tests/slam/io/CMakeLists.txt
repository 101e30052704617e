regolith_test(test_slam_io LABEL unit DEPS regolith_slam_io)
