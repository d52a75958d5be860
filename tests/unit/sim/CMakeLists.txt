saltation_add_unit_test(test_sim
  SOURCES test_measurements.cpp test_placement.cpp test_config.cpp test_run.cpp test_run_schedule.cpp test_run_from_state.cpp
          test_results_folder.cpp test_resume_options.cpp test_relaxation_feedback.cpp test_option_runs.cpp
          test_slabs.cpp
  DEPS saltation::sim saltation::io hdf5::hdf5)  # hdf5: a test edits a checkpoint as an older build wrote it
saltation_add_unit_test(test_sim_presets_slow SOURCES test_presets_slow.cpp
  DEPS saltation::sim saltation::io LABELS slow)
