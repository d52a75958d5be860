saltation_add_unit_test(test_wind SOURCES test_drag.cpp test_wind_profile.cpp test_coupled_wind.cpp test_coupling_schemes.cpp test_bed_height.cpp
                        DEPS saltation::wind)
