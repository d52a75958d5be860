# Google Benchmark kernels of the DEM core (not tests: run by hand, compare before/after).
#   build/<dir>/bench/saltation_kernels [--benchmark_filter=Contact]
# The state is ../shared/bench/lammps/bench.data (override: SALTATION_BENCH_DATA=path).
add_executable(saltation_kernels kernels.cpp cbrt.cpp ${PROJECT_SOURCE_DIR}/apps/lammps_data.cpp
                                 ${PROJECT_SOURCE_DIR}/apps/bench_state.cpp)
target_include_directories(saltation_kernels PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(saltation_kernels PRIVATE saltation::integrate saltation::wind fmt::fmt benchmark::benchmark)
target_compile_definitions(saltation_kernels PRIVATE
  SALTATION_DEFAULT_BENCH_DATA="${PROJECT_SOURCE_DIR}/../shared/bench/lammps/bench.data")
