saltation_add_unit_test(test_ensemble
  SOURCES test_profile_reduction.cpp test_descent.cpp test_step_response.cpp test_reduction.cpp test_job_threads.cpp
          test_launcher.cpp test_rank_share.cpp test_ranked_jobs.cpp test_output_conflicts.cpp
  DEPS saltation::ensemble saltation::analysis saltation::sim saltation::io)
target_include_directories(test_ensemble PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/io ${PROJECT_SOURCE_DIR}/tests/unit/sim)

# The session of a build without MPI, compiled here from its source in every build (an MPI
# build links the MPI session into saltation::ensemble): it refuses several ranks.
saltation_add_unit_test(test_serial_session
  SOURCES test_serial_session.cpp ${PROJECT_SOURCE_DIR}/lib/ensemble/parallel_session_serial.cpp
          ${PROJECT_SOURCE_DIR}/lib/ensemble/launcher.cpp
  DEPS fmt::fmt)
target_include_directories(test_serial_session PRIVATE ${PROJECT_SOURCE_DIR}/lib)
