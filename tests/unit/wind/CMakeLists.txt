saltation_add_unit_test(test_wind SOURCES test_drag.cpp test_wind_profile.cpp
                        DEPS saltation::wind)
