// End-to-end checks of one run on a small box: deterministic bed preparation, the
// launched grains, a resumed run bit-identical to an uninterrupted one, and how a run stops.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <regex>

#include <hdf5.h>

#include "io/h5_file.hpp"
#include "core/random.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/launch.hpp"
#include "sim/run.hpp"
#include "wind/coupled_wind.hpp"
#include "small_run.hpp"

using namespace saltation;

using test::interrupted_run;
using test::run_into;
using test::provenance_for;
using test::small_config;
using test::temp_dir;

namespace {
// Runs `c` from `bed` in `dir`, which must stop with an error; returns its message.
std::string stop_message(const sim::SimulationConfig& c, const sim::PreparedBed& bed, const sim::RunOptions& run) {
  try {
    (void)sim::run_sample(c, bed, run);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "the run should have stopped";
  return "";
}
}  // namespace

TEST(Run, BedPreparationIsDeterministicAndSettled) {
  const auto c = small_config();
  const auto a = sim::prepare_bed(c);
  const auto b = sim::prepare_bed(c);
  ASSERT_EQ(a.state.size(), 60u);
  EXPECT_TRUE(a.state.position == b.state.position);  // bit for bit
  EXPECT_TRUE(a.state.velocity == b.state.velocity);
  // Settled, by a kinetic energy worked out here from the velocities (prepare_bed's own
  // ratio is below the threshold by construction, so checking it would prove nothing).
  const double d = c.grains.sizes.mean_diameter;
  const double m_d = core::sphere_mass(d, c.grains.density);
  double ke = 0.0;
  for (Eigen::Index i = 0; i < a.state.position.cols(); ++i)
    ke += 0.5 * a.state.mass[i] * a.state.velocity.col(i).squaredNorm();
  const double ratio = ke / (60.0 * m_d * c.grains.gravity * d);
  EXPECT_LT(ratio, c.bed_preparation.settle_kinetic_energy);
  EXPECT_DOUBLE_EQ(a.kinetic_energy_ratio, ratio);
  EXPECT_GE(a.settle_time, c.bed_preparation.min_settle_time);
  // The settled bed is low: 60 grains over 32 d^2 are about 1.5 layers deep.
  EXPECT_LT(a.state.position.row(2).maxCoeff(), 4.0 * c.grains.sizes.mean_diameter);
  EXPECT_GT(a.bed_height, 0.0);
}

TEST(Run, ResumedRunIsBitIdenticalToUninterrupted) {
  auto c = small_config();
  c.time.snapshot_interval = 0.01;  // snapshots at 0, 10 and 20 ms: before and after the interruption (5 ms)
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  const auto r = test::resume_and_compare(c, bed, dir);
  test::expect_resumed_from_checkpoint_exactly(r);
  // Not vacuous: every kind of record continues past the checkpoint (the comparison covers
  // /timeseries, /profiles, /snapshots and /final_state).
  const auto a = io::H5File::open_read(r.whole);
  EXPECT_GT(a.read_vector("/timeseries/time").size(), 3u);
  EXPECT_GT(a.read_vector("/profiles/time").size(), 2u);
  EXPECT_GT(a.read_vector("/profiles/time").back(), r.checkpoint_time);
  EXPECT_EQ(a.list("/snapshots").size(), 3u);
  EXPECT_TRUE(test::resumed_from(r.whole).empty());  // an uninterrupted run records no resume
  std::filesystem::remove_all(dir);
}

namespace {
// Adds `delta` to element `index` of a 1-D or 2-D float dataset of an existing file.
void add_to_element(const std::filesystem::path& file, const std::string& dataset, std::size_t index, double delta) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t space = H5Dget_space(d);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  ASSERT_LT(index, n);
  std::vector<double> values(n);
  EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  values[index] += delta;
  EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}
}  // namespace

// The bytes of a resumed run cannot show that it read the checkpoint (a run restarted from
// t = 0 writes the same ones), so change the checkpoint: what the resumed run writes must
// carry the change, in the series recorded before the checkpoint and in the state after it.
TEST(Run, ResumeContinuesFromWhatTheCheckpointHolds) {
  const auto c = small_config();
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  sim::RunOptions whole = run_into(dir / "whole.h5", "a");
  ASSERT_EQ(sim::run_sample(c, bed, whole), sim::RunOutcome::Completed);
  sim::RunOptions part = interrupted_run(c, bed, dir / "resumed.h5", "a");
  const auto checkpoint = sim::checkpoint_path(part);
  ASSERT_TRUE(std::filesystem::exists(checkpoint));
  add_to_element(checkpoint, "/timeseries/M", 0, 1.0);  // the first sample, t = 0
  // The first launched grain (rows are grains, after the bed's), 1 cm/s faster along x.
  add_to_element(checkpoint, "/checkpoint/state/velocity", 3 * bed.state.size(), 0.01);
  part.resume = true;
  ASSERT_EQ(sim::run_sample(c, bed, part), sim::RunOutcome::Completed);
  const auto a = io::H5File::open_read(whole.output);
  const auto b = io::H5File::open_read(part.output);
  EXPECT_EQ(b.read_vector("/timeseries/M")[0], a.read_vector("/timeseries/M")[0] + 1.0);
  EXPECT_FALSE(b.read_matrix("/final_state/position") == a.read_matrix("/final_state/position"))
      << "the resumed run ended where the unchanged run did: it did not continue from the checkpoint's state";
  std::filesystem::remove_all(dir);
}

// docs/output-format.md: every resume is recorded, in order, through the checkpoints between.
TEST(Run, ARunResumedTwiceRecordsBothResumes) {
  const auto c = small_config();
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  sim::RunOptions part = interrupted_run(c, bed, dir / "run.h5", "a");  // stops at 5 ms
  const double first = test::checkpoint_time(sim::checkpoint_path(part));
  static std::atomic<bool> stop{true};
  part.resume = true;
  part.stop_requested = &stop;  // resumed, and stopped again at its next sample (10 ms)
  ASSERT_EQ(sim::run_sample(c, bed, part), sim::RunOutcome::Interrupted);
  const double second = test::checkpoint_time(sim::checkpoint_path(part));
  EXPECT_GT(second, first);
  part.stop_requested = nullptr;
  ASSERT_EQ(sim::run_sample(c, bed, part), sim::RunOutcome::Completed);
  EXPECT_EQ(test::resumed_from(part.output), (std::vector<double>{first, second}));
  std::filesystem::remove_all(dir);
}

TEST(Run, ResumeRefusesADifferentConfiguration) {
  const auto c = small_config();
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  sim::RunOptions part = interrupted_run(c, bed, dir / "run.h5", "a");
  part.resume = true;
  part.provenance = provenance_for("b");
  // The refusal itself, not any runtime_error (a missing bed, an unreadable file): it names
  // the checkpoint and says that the configuration differs; the checkpoint is kept.
  const auto checkpoint = sim::checkpoint_path(part);
  try {
    (void)sim::run_sample(c, bed, part);
    ADD_FAILURE() << "a checkpoint of another configuration was resumed";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(checkpoint.string()), std::string::npos) << what;
    EXPECT_NE(what.find("different configuration"), std::string::npos) << what;
  }
  EXPECT_TRUE(std::filesystem::exists(checkpoint));
  EXPECT_FALSE(std::filesystem::exists(dir / "run.h5"));
  std::filesystem::remove_all(dir);
}

TEST(Run, ResumeRefusesACheckpointOfAnOlderWindStateLayoutByName) {
  const auto c = small_config();
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  sim::RunOptions part = interrupted_run(c, bed, dir / "run.h5", "a");
  const auto checkpoint = sim::checkpoint_path(part);
  EXPECT_EQ(io::H5File::open_read(checkpoint).attribute_int("/checkpoint", "wind_state_layout"),
            wind::CoupledWind::kStateLayout);
  // A checkpoint written before the layout was recorded (layout 1: no remembered slope).
  {
    const hid_t file = H5Fopen(checkpoint.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_GE(H5Adelete_by_name(file, "/checkpoint", "wind_state_layout", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  part.resume = true;
  const std::string what = stop_message(c, bed, part);
  EXPECT_NE(what.find("layout 1"), std::string::npos) << what;
  EXPECT_NE(what.find("delete the checkpoint"), std::string::npos) << what;
  std::filesystem::remove_all(dir);
}

TEST(Run, LaunchedGrainsStartAloftWithTheConfiguredVelocity) {
  auto c = small_config();
  c.launch.velocity_x = 1.5;  // unlike the z component, so that a swap shows
  c.launch.velocity_z = 0.7;
  const auto bed = sim::prepare_bed(c);
  core::ParticleState state = bed.state;
  core::Rng rng(core::derive_seed(c.run.seed, 1));
  sim::launch_grains(state, c, bed.bed_height, rng);
  const auto n_bed = static_cast<Eigen::Index>(bed.state.size());
  ASSERT_EQ(state.position.cols(), n_bed + c.launch.grains);
  const double d = c.grains.sizes.mean_diameter;
  const double low = bed.bed_height + c.launch.min_height_diameters * d;
  const double high = bed.bed_height + c.launch.max_height_diameters * d;
  for (Eigen::Index i = n_bed; i < state.position.cols(); ++i) {
    EXPECT_GE(state.position(2, i), low) << "launched grain " << i;
    EXPECT_LE(state.position(2, i), high) << "launched grain " << i;
    EXPECT_EQ(state.velocity.col(i), Eigen::Vector3d(1.5, 0.0, 0.7)) << "launched grain " << i;
  }
  // No bed grain is that high or that fast: the grains aloft at t = 0 are the launched ones.
  EXPECT_LT(bed.state.position.row(2).maxCoeff(), low);
  EXPECT_LT(bed.state.velocity.cwiseAbs().maxCoeff(), 0.1);
}

TEST(Run, EverySelectionOfTheCountingFamilyIsRecordedAndListed) {
  // The default configuration's family: the analysis enumerates the selections from the
  // file's `selections` attribute, so each listed one must have its series.
  const auto c = small_config();
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  const sim::RunOptions part = interrupted_run(c, bed, dir / "run.h5", "a");
  const auto f = io::H5File::open_read(sim::checkpoint_path(part));
  const std::string listed = f.attribute_string("/timeseries", "selections");
  EXPECT_EQ(listed,
            "solid_fraction,wind,geometric,fast,above_0d,above_0.5d,above_1d,above_1.5d,above_2d,above_2.5d,"
            "above_3d,above_4d,above_5d,faster_0.1mps,faster_0.5mps");
  std::size_t start = 0;
  while (start < listed.size()) {
    const auto end = listed.find(',', start);
    const std::string sel = listed.substr(start, end == std::string::npos ? end : end - start);
    for (const char* prefix : {"M_", "Q_", "V_", "Mvx2_", "grains_"})
      EXPECT_TRUE(f.exists("/timeseries/" + std::string(prefix) + sel)) << prefix << sel;
    if (sel.rfind("above_", 0) == 0) {
      EXPECT_TRUE(f.exists("/timeseries/Mvz2_" + sel)) << sel;
      EXPECT_TRUE(f.exists("/timeseries/Mz_" + sel)) << sel;
    }
    start = end == std::string::npos ? listed.size() : end + 1;
  }
  // Offset 0 is "above the dynamics' h": the unsuffixed M.
  // Summed by slabs, so equal up to the summation order.
  const auto m0 = f.read_vector("/timeseries/M_above_0d"), m = f.read_vector("/timeseries/M");
  ASSERT_EQ(m0.size(), m.size());
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_NEAR(m0[i], m[i], 1e-12 * m[i]);
  std::filesystem::remove_all(dir);
}

TEST(Run, SnapshotsAreWrittenWithAnXdmfFileBeside) {
  auto c = small_config();
  c.time.snapshot_interval = 0.01;
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  sim::RunOptions run = run_into(dir / "run.h5", "a");
  ASSERT_EQ(sim::run_sample(c, bed, run), sim::RunOutcome::Completed);
  const auto f = io::H5File::open_read(run.output);
  const auto names = f.list("/snapshots");
  ASSERT_EQ(names.size(), 3u);  // t = 0, 0.01, 0.02 s
  // Samples fall on whole steps, so their times are multiples of the step, not of 10 ms.
  const double dt = f.attribute_double("/", "time_step");
  EXPECT_NEAR(f.attribute_double("/snapshots/" + names[1], "time"), 0.01, dt);
  const auto d = f.read_vector("/snapshots/" + names[1] + "/diameter");
  const auto r = f.read_vector("/final_state/radius");
  ASSERT_EQ(d.size(), r.size());
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_EQ(d[i], 2.0 * r[i]);
  EXPECT_TRUE(std::filesystem::exists(dir / "run.xdmf"));
  std::filesystem::remove_all(dir);
}

TEST(Run, BlowUpStopsWithTheGrainTheTimeAndACause) {
  auto c = small_config();
  // A launch far faster than any wind: the sanity check must stop the run at once.
  c.launch.velocity_x = 500.0;
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  const auto run = run_into(dir / "run.h5", "a");
  const std::string what = stop_message(c, bed, run);
  // The first launched grain: the grains after the 60 of the bed (whole number matched).
  const std::regex grain("grain ([0-9]+) moves at");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(what, match, grain)) << what;
  EXPECT_EQ(match[1].str(), std::to_string(bed.state.size())) << what;
  EXPECT_NE(what.find("t = 0.0000"), std::string::npos) << what;  // the first step
  EXPECT_NE(what.find("likely cause"), std::string::npos) << what;
  EXPECT_FALSE(std::filesystem::exists(run.output));  // no half-written output in its place
  std::filesystem::remove_all(dir);
}

// Each cause the sanity check names, for a grain in the middle of the list (the check's quick
// pass must not let one through to the next step).
TEST(Run, TheSanityCheckNamesANonFiniteVelocityARunawayAndAGrainAboveTheBox) {
  const auto c = small_config();
  const auto bed = sim::prepare_bed(c);
  const double height = c.geometry.height_diameters * c.grains.sizes.mean_diameter;
  const auto message_after_one_step = [&](auto&& spoil) {
    core::ParticleState state = bed.state;
    spoil(state, static_cast<Eigen::Index>(state.size() / 2));
    sim::Simulation s(c, std::move(state), sim::Forcing::GravityOnly);
    try {
      s.step();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string grain = "grain " + std::to_string(bed.state.size() / 2) + " ";
  const std::string nan = message_after_one_step(
      [](core::ParticleState& s, Eigen::Index i) { s.velocity(1, i) = std::nan(""); });
  EXPECT_NE(nan.find(grain + "has a non-finite position or velocity"), std::string::npos) << nan;
  const std::string fast = message_after_one_step(
      [](core::ParticleState& s, Eigen::Index i) { s.velocity(2, i) = 150.0; });
  EXPECT_NE(fast.find(grain + "moves at 1"), std::string::npos) << fast;  // ~150 m/s after a step
  const std::string above = message_after_one_step(
      [&](core::ParticleState& s, Eigen::Index i) { s.position(2, i) = 1.01 * height; });
  EXPECT_NE(above.find(grain + "left the box through the top"), std::string::npos) << above;
  const std::string none = message_after_one_step(
      [](core::ParticleState& s, Eigen::Index i) { s.velocity(0, i) = 99.0; });  // fast, not runaway
  EXPECT_EQ(none, "no error");
}

TEST(Run, ARunStoppedByTheSanityCheckKeepsItsLastCheckpoint) {
  auto c = small_config();
  // Launched straight up at 4 m/s, a grain passes the 200 d (40 mm) box top after about
  // 9 ms (drag and gravity take less than a metre per second off in that time), after the
  // checkpoint at 5 ms.
  c.launch.velocity_x = 0.0;
  c.launch.velocity_z = 4.0;
  c.time.checkpoint_interval = 0.005;
  c.time.end_time = 0.03;
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  const auto run = run_into(dir / "run.h5", "a");
  const std::string what = stop_message(c, bed, run);
  EXPECT_NE(what.find("left the box through the top"), std::string::npos) << what;
  EXPECT_FALSE(std::filesystem::exists(run.output));
  ASSERT_TRUE(std::filesystem::exists(sim::checkpoint_path(run)));
  const sim::Checkpoint cp = sim::load_checkpoint(sim::checkpoint_path(run));
  // At least the first checkpoint was taken (samples fall on whole steps: 5 ms to a step).
  EXPECT_GE(cp.resume.time, 0.005 - sim::time_step_of(c));
  EXPECT_LT(cp.resume.time, 0.03);          // ...and it is not the end of the run
  // The checkpoint is the state before the grain left: every grain is still in the box.
  EXPECT_LT(cp.state.position.row(2).maxCoeff(), c.geometry.height_diameters * c.grains.sizes.mean_diameter);
  std::filesystem::remove_all(dir);
}

TEST(Run, TheRunFileHoldsTheDocumentedProvenance) {
  // docs/output-format.md: /provenance/config and the attributes of /provenance, nothing else.
  const auto c = small_config();
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  sim::RunOptions run;
  run.output = dir / "run.h5";
  run.provenance = sim::Provenance{.config_toml = "[run]\nseed = 5\n", .version = "9.8.7",
                                   .git_commit = "0123abc-dirty", .compiler = "gcc 99",
                                   .build_type = "Release", .compile_flags = "-O2",
                                   .command_line = "saltation run x.toml",
                                   .start_time = "2026-01-02T03:04:05Z", .end_time = "",
                                   .resumed_from = {}};
  ASSERT_EQ(sim::run_sample(c, bed, run), sim::RunOutcome::Completed);
  const auto f = io::H5File::open_read(run.output);
  EXPECT_EQ(f.read_string("/provenance/config"), "[run]\nseed = 5\n");
  EXPECT_EQ(f.attribute_string("/provenance", "version"), "9.8.7");
  EXPECT_EQ(f.attribute_string("/provenance", "git_commit"), "0123abc-dirty");
  EXPECT_EQ(f.attribute_string("/provenance", "compiler"), "gcc 99");
  EXPECT_EQ(f.attribute_string("/provenance", "build_type"), "Release");
  EXPECT_EQ(f.attribute_string("/provenance", "compile_flags"), "-O2");
  EXPECT_EQ(f.attribute_string("/provenance", "command_line"), "saltation run x.toml");
  // The run stamps its own start and end (issue 28 §4: a sample's wall time is its own run's,
  // not its wait in the queue): ISO 8601 UTC, after the time it was given, start <= end.
  const std::regex iso("[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z");
  const std::string start = f.attribute_string("/provenance", "start_time");
  const std::string end = f.attribute_string("/provenance", "end_time");
  EXPECT_TRUE(std::regex_match(start, iso)) << start;
  EXPECT_TRUE(std::regex_match(end, iso)) << end;
  EXPECT_GT(start, std::string("2026-01-02T03:04:05Z"));
  EXPECT_LE(start, end);
  EXPECT_EQ(f.list("/provenance"), (std::vector<std::string>{"config"}));
  auto attributes = f.list_attributes("/provenance");
  std::sort(attributes.begin(), attributes.end());
  EXPECT_EQ(attributes, (std::vector<std::string>{"build_type", "command_line", "compile_flags", "compiler",
                                                  "end_time", "git_commit", "hostname", "seed", "start_time",
                                                  "version", "wall_time"}));
  EXPECT_EQ(f.attribute_string("/", "kind"), "saltation-run");
  std::filesystem::remove_all(dir);
}

// Issue 12 §1: with the default intervals a run took one profile (t = 0) and wrote no
// checkpoint until asked to stop. The small box has the default time step, so the default
// profile interval is the bug's case; 0.0123 s checkpoints do not divide 5 ms samples.
TEST(Run, DefaultProfileIntervalAndAnOddCheckpointIntervalAreAllTaken) {
  auto c = small_config();
  const sim::TimeParams defaults;
  c.time.profile_interval = defaults.profile_interval;  // 0.05 s
  c.time.checkpoint_interval = 0.0123;
  c.time.end_time = 0.115;
  const auto bed = sim::prepare_bed(c);
  const auto dir = temp_dir();
  sim::RunOptions run = run_into(dir / "run.h5", "a");
  std::vector<double> checkpoint_times;
  run.checkpointed = [&](double time) {
    checkpoint_times.push_back(time);
    // On disk when announced, holding the state of that time.
    const auto f = io::H5File::open_read(sim::checkpoint_path(run));
    EXPECT_EQ(f.attribute_double("/checkpoint", "time"), time);
  };
  ASSERT_EQ(sim::run_sample(c, bed, run), sim::RunOutcome::Completed);

  const auto f = io::H5File::open_read(run.output);
  const double dt = f.attribute_double("/", "time_step");
  // Rounded to whole samples: off by at most half a sample interval and a step.
  const double tol = 0.5 * c.time.sample_interval + dt;
  const auto profile_times = f.read_vector("/profiles/time");
  ASSERT_EQ(profile_times.size(), 3u);  // 0, 0.05, 0.10 s
  EXPECT_EQ(profile_times[0], 0.0);
  EXPECT_NEAR(profile_times[1], 0.05, tol);
  EXPECT_NEAR(profile_times[2], 0.10, tol);
  EXPECT_EQ(f.read_matrix("/profiles/density").rows(), 3);
  // 0.0123 s is 2 samples (10 ms): checkpoints at 10, 20, ..., 110 ms; the first one after
  // the first interval.
  ASSERT_EQ(checkpoint_times.size(), 11u);
  EXPECT_NEAR(checkpoint_times.front(), 0.0123, tol);
  // The series ends where the final state is, even though 0.11 s is not a whole number
  // of 1084-step samples.
  const auto times = f.read_vector("/timeseries/time");
  EXPECT_EQ(times.back(), f.attribute_double("/final_state", "time"));
  EXPECT_NEAR(times.back(), c.time.end_time, dt);
  std::filesystem::remove_all(dir);
}
