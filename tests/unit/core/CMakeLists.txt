saltation_add_unit_test(test_core SOURCES test_periodic_box.cpp test_random.cpp test_particle_state.cpp
                        DEPS saltation::core)
