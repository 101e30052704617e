regolith_test(test_scenarios WHOLE LABEL scenario DEPS regolith_scenarios)
