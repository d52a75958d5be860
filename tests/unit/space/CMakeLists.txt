saltation_add_unit_test(test_space SOURCES test_space_spec.cpp test_space_analysis.cpp DEPS saltation::space saltation::sim)
