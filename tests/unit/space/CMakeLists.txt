saltation_add_unit_test(test_space SOURCES test_space_spec.cpp test_space_analysis.cpp test_reduced_sample.cpp test_homogeneous_reference.cpp test_stretch_state.cpp
                        DEPS saltation::space saltation::sim saltation::io fmt::fmt)
target_include_directories(test_space PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/io)
