# MPI_COMM_WORLD or one process (parallel_session.hpp): one of the two files is compiled.
if(SALTATION_HAVE_MPI)
  set(ensemble_session parallel_session_mpi.cpp)
  set(ensemble_mpi MPI::MPI_C)
else()
  set(ensemble_session parallel_session_serial.cpp)
  set(ensemble_mpi "")
endif()
saltation_add_component(ensemble
  SOURCES job_runner.cpp reduction.cpp profile_reduction.cpp sweep.cpp descent.cpp step_response.cpp launcher.cpp rank_share.cpp rank_threads.cpp ranked_jobs.cpp ${ensemble_session}
  PUBLIC_DEPS saltation::sim PRIVATE_DEPS saltation::io fmt::fmt Threads::Threads ${ensemble_mpi})
if(SALTATION_HAVE_MPI)
  # Open MPI's and MPICH's C++ bindings are not used (the C API is).
  target_compile_definitions(saltation_ensemble PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
