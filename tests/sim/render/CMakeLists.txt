regolith_test(test_sim_render LABEL unit DEPS regolith_sim_render)
