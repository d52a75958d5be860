saltation_add_unit_test(test_analysis SOURCES test_nonlinear_fit.cpp test_saturation_fit.cpp test_saturation_from_above.cpp test_threshold_fits.cpp test_transport_sustained.cpp test_plateau_sweep.cpp test_transport_input.cpp test_point_fit.cpp
                        test_bootstrap_threads.cpp test_relaxation.cpp test_saturation_alternatives.cpp test_production_base.cpp
                        test_spatial_saturation.cpp test_periodic_relaxation.cpp test_estimate_json.cpp test_point_fit_report.cpp
                        DEPS saltation::analysis Threads::Threads fmt::fmt)
target_compile_definitions(test_analysis PRIVATE
                           SALTATION_ANALYSIS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
saltation_add_unit_test(test_analysis_slow SOURCES test_bootstrap_coverage_slow.cpp
                        DEPS saltation::analysis LABELS slow)
# The transport base is tested on states built with lib/sim's counting family too. Labelled
# slow: its ballistic-gas states hold 120,000 grains, 0.1 s in release but over 3 minutes
# each under the sanitizers, so the sanitizer run skips it (the release run keeps it).
saltation_add_unit_test(test_transport_base SOURCES test_transport_base.cpp
                        DEPS saltation::analysis saltation::sim LABELS slow)
