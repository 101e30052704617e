regolith_test(test_sim_motion LABEL unit DEPS regolith_sim_motion)
