saltation_add_unit_test(test_integrate SOURCES test_verlet.cpp test_collisions.cpp test_conservation.cpp
                        DEPS saltation::integrate)
# The bed-sliding comparison settles a bed and runs it twice: seconds in release.
saltation_add_unit_test(test_integrate_slow SOURCES test_bed_sliding.cpp DEPS saltation::integrate
                        LABELS slow)
