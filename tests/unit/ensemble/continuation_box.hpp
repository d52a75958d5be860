#pragma once
// What the tests of runs that continue saved states (the descent, the step response) share:
// the tests' small box (tests/unit/small_box.hpp) run for 0.01 s with a snapshot at its
// start, which shows where a continuation starts, and a provenance that tells configurations
// apart by what those runs change (u* and the end time).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sim/config.hpp"
#include "sim/run_files.hpp"
#include "../small_box.hpp"

namespace saltation::testing_support {

inline sim::SimulationConfig continuation_config() {
  sim::SimulationConfig c = small_box_config();
  c.time.end_time = 0.01;
  c.time.snapshot_interval = 0.01;
  return c;
}

inline sim::Provenance continuation_provenance(const sim::SimulationConfig& c) {
  sim::Provenance p;
  p.config_toml = "u* = " + std::to_string(c.wind.shear_velocity) + ", end = " + std::to_string(c.time.end_time);
  return p;
}

/// A fresh, empty scratch folder named for the running test: `<tmp>/<prefix><test name>`.
inline std::filesystem::path fresh_test_folder(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace saltation::testing_support
