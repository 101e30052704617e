regolith_test(test_terrain LABEL unit DEPS regolith_terrain)
