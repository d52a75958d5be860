saltation_add_unit_test(test_wind SOURCES test_drag.cpp test_wind_profile.cpp test_profile_table.cpp test_coupled_wind.cpp
                        test_coupling_schemes.cpp test_bed_height.cpp test_fast_cbrt.cpp test_slab_wind.cpp
                        DEPS saltation::wind)
saltation_add_unit_test(test_wind_slow SOURCES test_coupling_long.cpp DEPS saltation::wind LABELS slow)
# Timing of the coupled wind per DEM step; run by hand, not registered with ctest.
add_executable(bench_wind bench_wind.cpp)
target_link_libraries(bench_wind PRIVATE saltation::wind)
