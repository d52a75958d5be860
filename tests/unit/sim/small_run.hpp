#pragma once
// The small box the sim tests run on, and the helpers that run it whole or interrupted.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "io/file_diff.hpp"
#include "io/h5_file.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/run.hpp"
#include "../small_box.hpp"

namespace saltation::test {

// The tests' small box (tests/unit/small_box.hpp, shared with the ensemble tests).
inline sim::SimulationConfig small_config() { return testing_support::small_box_config(); }

inline sim::Provenance provenance_for(const std::string& tag) {
  sim::Provenance p;
  p.config_toml = "test config " + tag;
  return p;
}

// Options of a run writing `output`, with a provenance tagged `tag`.
inline sim::RunOptions run_into(const std::filesystem::path& output, const std::string& tag) {
  sim::RunOptions run;
  run.output = output;
  run.provenance = provenance_for(tag);
  return run;
}

// A run stopped before its start ends at its first sample, leaving a checkpoint.
inline sim::RunOptions interrupted_run(const sim::SimulationConfig& c, const sim::PreparedBed& bed,
                                       const std::filesystem::path& output, const std::string& tag) {
  static std::atomic<bool> stop{true};
  stop = true;
  sim::RunOptions part;
  part.output = output;
  part.provenance = provenance_for(tag);
  part.stop_requested = &stop;
  EXPECT_EQ(sim::run_sample(c, bed, part), sim::RunOutcome::Interrupted);
  part.stop_requested = nullptr;
  return part;
}

// A fresh folder named after the running test.
inline std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() /
           ("saltation_test_sim_" + std::to_string(::getpid()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Every dataset and attribute of two run outputs that is not bit-identical (provenance and
// the times that differ on every run aside): empty when they are.
inline std::vector<std::string> differing_datasets(const std::filesystem::path& a,
                                                   const std::filesystem::path& b) {
  const io::DiffReport report = io::compare_files(a, b);
  std::vector<std::string> out;
  for (const auto& e : report.entries)
    if (e.status != io::DiffStatus::equal && !e.informational) out.push_back(e.path);
  return out;
}

// The simulated time [s] of a checkpoint, as its file holds it (/checkpoint/time).
inline double checkpoint_time(const std::filesystem::path& checkpoint) {
  return io::H5File::open_read(checkpoint).attribute_double("/checkpoint", "time");
}

// The times a run output records that it was resumed from (/provenance/resumed_from, in
// order); empty for a run that was never resumed.
inline std::vector<double> resumed_from(const std::filesystem::path& output) {
  const auto f = io::H5File::open_read(output);
  return f.exists("/provenance/resumed_from") ? f.read_vector("/provenance/resumed_from") : std::vector<double>{};
}

// A run interrupted at its first sample and resumed, against the same run uninterrupted.
struct ResumeComparison {
  std::filesystem::path whole, resumed;       // the two outputs
  double checkpoint_time = -1.0;              // of the checkpoint found before the resume; -1: none
  std::vector<double> resumed_from;           // what the resumed output records
  std::vector<std::string> differing;         // datasets and attributes that differ (provenance aside)
};

// Runs `c` from `bed` whole, and again interrupted at its first sample and resumed, in `dir`.
// A deterministic run restarted from t = 0 writes the same bytes, so the caller checks
// `resumed_from` against `checkpoint_time` too: that is what shows the checkpoint was used.
inline ResumeComparison resume_and_compare(const sim::SimulationConfig& c, const sim::PreparedBed& bed,
                                           const std::filesystem::path& dir) {
  ResumeComparison r;
  sim::RunOptions whole = run_into(dir / "whole.h5", "resume");
  EXPECT_EQ(sim::run_sample(c, bed, whole), sim::RunOutcome::Completed);
  sim::RunOptions part = interrupted_run(c, bed, dir / "resumed.h5", "resume");
  EXPECT_FALSE(std::filesystem::exists(part.output)) << "an interrupted run wrote its output";
  const auto checkpoint = sim::checkpoint_path(part);
  if (std::filesystem::exists(checkpoint)) r.checkpoint_time = checkpoint_time(checkpoint);
  else ADD_FAILURE() << "the interrupted run left no checkpoint";
  part.resume = true;
  EXPECT_EQ(sim::run_sample(c, bed, part), sim::RunOutcome::Completed);
  EXPECT_FALSE(std::filesystem::exists(checkpoint)) << "the checkpoint outlived the completed run";
  r.whole = whole.output;
  r.resumed = part.output;
  r.resumed_from = resumed_from(part.output);
  r.differing = differing_datasets(part.output, whole.output);
  return r;
}

// The resume started from the checkpoint (a run restarted from t = 0 would write the same
// bytes, so the bytes alone cannot show it) and wrote exactly what the uninterrupted run
// wrote: series, profiles, snapshots, final state.
inline void expect_resumed_from_checkpoint_exactly(const ResumeComparison& r) {
  EXPECT_GT(r.checkpoint_time, 0.0);
  EXPECT_EQ(r.resumed_from, std::vector<double>{r.checkpoint_time})
      << "the resumed run does not record that it started from the checkpoint's time";
  std::string names;
  for (const auto& n : r.differing) names += " " + n;
  EXPECT_TRUE(r.differing.empty()) << r.differing.size() << " datasets differ:" << names;
}

}  // namespace saltation::test
