regolith_test(test_harness LABEL unit DEPS regolith_scenarios)
