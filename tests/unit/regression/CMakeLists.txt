# The regression component (lib/regression): the physics tier's rule matching and the
# cases' rule tables. The cases themselves run as regression.* (tests/regression).
saltation_add_unit_test(test_regression SOURCES test_regression_compare.cpp
                        DEPS saltation::regression saltation::io)
