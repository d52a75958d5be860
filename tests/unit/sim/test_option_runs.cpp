// Every documented option of the dynamics in a real (short) run, each with a physical
// assertion (issue 17): the options must do what their documentation says, not merely run.
#include <gtest/gtest.h>

#include <filesystem>

#include "contact/restitution.hpp"
#include "core/random.hpp"
#include "io/h5_file.hpp"
#include "sim/launch.hpp"
#include "sim/simulation.hpp"
#include "small_run.hpp"

using namespace saltation;

namespace {
// A Simulation of the small box from its prepared bed with the launched grains.
sim::Simulation launched(const sim::SimulationConfig& c, const sim::PreparedBed& bed) {
  core::ParticleState state = bed.state;
  core::Rng rng(core::derive_seed(c.run.seed, 1 + c.run.sample));
  sim::launch_grains(state, c, bed.bed_height, rng);
  return sim::Simulation(c, std::move(state), sim::Forcing::Wind);
}

std::filesystem::path run_to_end(const sim::SimulationConfig& c, const sim::PreparedBed& bed,
                                 const std::filesystem::path& dir) {
  sim::RunOptions run;
  run.output = dir / "run.h5";
  run.provenance = test::provenance_for("options");
  EXPECT_EQ(sim::run_sample(c, bed, run), sim::RunOutcome::Completed);
  return run.output;
}
}  // namespace

TEST(OptionRuns, FixedBottomLayerGrainsDoNotMoveWhileTheOthersDo) {
  auto c = test::small_config();
  c.run.bottom_layer = sim::BottomLayer::Fixed;
  const auto bed = sim::prepare_bed(c);
  auto s = launched(c, bed);
  const Eigen::Matrix3Xd start = s.state().position;
  const double z_fix = c.run.fixed_layer_height_diameters * c.grains.sizes.mean_diameter;
  std::vector<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < bed.state.size(); ++i)
    if (bed.state.position(2, i) < z_fix) expected.push_back(i);
  ASSERT_GT(expected.size(), 5u);  // the lowest layer of the small bed
  EXPECT_EQ(s.fixed_grains(), expected);
  for (int k = 0; k < 1000; ++k) s.step();
  double moved = 0.0;  // the largest displacement of a free grain [m]
  for (Eigen::Index i = 0; i < start.cols(); ++i) {
    const bool fixed = std::find(expected.begin(), expected.end(), static_cast<std::uint32_t>(i)) != expected.end();
    if (fixed) {
      EXPECT_EQ(s.state().position.col(i), start.col(i)) << "fixed grain " << i;  // bit for bit
      EXPECT_EQ(s.state().velocity.col(i), Eigen::Vector3d::Zero()) << "fixed grain " << i;
    } else {
      moved = std::max(moved, (s.state().position.col(i) - start.col(i)).norm());
    }
  }
  EXPECT_GT(moved, c.grains.sizes.mean_diameter);  // the launched grains fly
}

TEST(OptionRuns, TheFixedSetIsKeptThroughACheckpointNotChosenAgain) {
  // A resumed run must hold the grains the run started with, even where the checkpoint's
  // positions would pick another set (a free grain sunk below the fixed height, issue 17).
  auto c = test::small_config();
  c.run.bottom_layer = sim::BottomLayer::Fixed;
  const auto bed = sim::prepare_bed(c);
  auto s = launched(c, bed);
  for (int k = 0; k < 100; ++k) s.step();
  const double z_fix = c.run.fixed_layer_height_diameters * c.grains.sizes.mean_diameter;
  core::ParticleState state = s.state();
  Eigen::Index sunk = 0;
  while (state.position(2, sunk) < z_fix) ++sunk;  // the first free bed grain
  state.position(2, sunk) = 0.5 * z_fix;
  const sim::Simulation resumed(c, std::move(state), sim::Forcing::Wind, s.resume_state());
  EXPECT_EQ(resumed.fixed_grains(), s.fixed_grains());

  // ...and the checkpoint file carries the set.
  const auto dir = test::temp_dir();
  const auto part = test::interrupted_run(c, bed, dir / "run.h5", "fixed");
  const sim::Checkpoint cp = sim::load_checkpoint(sim::checkpoint_path(part));
  EXPECT_EQ(cp.resume.fixed_grains, s.fixed_grains());
  std::filesystem::remove_all(dir);
}

TEST(OptionRuns, WindAndGeometricBedHeightsDriveTheDynamics) {
  for (const auto definition : {wind::BedHeightDefinition::Wind, wind::BedHeightDefinition::Geometric}) {
    auto c = test::small_config();
    c.bed_height.definition = definition;
    c.time.bed_height_interval = c.time.sample_interval;  // h fresh at every sample step
    const auto bed = sim::prepare_bed(c);
    const auto dir = test::temp_dir();
    const auto f = io::H5File::open_read(run_to_end(c, bed, dir));
    const std::string name = definition == wind::BedHeightDefinition::Wind ? "wind" : "geometric";
    const auto used = f.read_vector("/timeseries/bed_height");
    const auto by_definition = f.read_vector("/timeseries/bed_height_" + name);
    const auto solid = f.read_vector("/timeseries/bed_height_solid_fraction");
    const auto top = f.read_matrix("/final_state/position").col(2).maxCoeff();
    if (definition == wind::BedHeightDefinition::Geometric) {
      // The dynamics use the chosen h, bit for bit, at every sample on the bed-height
      // schedule; the run's final sample (end_time is not a whole number of sample steps)
      // holds the h of the last update, less than one interval old.
      ASSERT_GE(used.size(), 3u);
      for (std::size_t k = 0; k + 1 < used.size(); ++k) EXPECT_EQ(used[k], by_definition[k]) << name << " sample " << k;
      EXPECT_NEAR(used.back(), by_definition.back(), 0.1 * c.grains.sizes.mean_diameter) << name;
    } else {
      // The wind-based h depends on the grains' velocities, which the dynamics see at the
      // half step and the sample at the full step: equal at t = 0, close afterwards.
      EXPECT_EQ(used.front(), by_definition.front()) << name;
      for (std::size_t k = 0; k < used.size(); ++k)
        EXPECT_NEAR(used[k], by_definition[k], 0.1 * c.grains.sizes.mean_diameter) << name << " sample " << k;
    }
    // ...which is not the default's: at every sample the chosen h and the solid-fraction h lie
    // further apart than the comparison above allows, so that each sample's check tells the two
    // apart (the geometric h bit for bit: by 0.0007 d to 0.064 d; the wind-based h: 0.30 d to
    // 0.38 d below it, against 0.1 d allowed).
    for (std::size_t k = 0; k + 1 < used.size(); ++k) {
      if (definition == wind::BedHeightDefinition::Geometric)
        EXPECT_NE(by_definition[k], solid[k]) << name << " sample " << k;
      else
        EXPECT_GT(solid[k] - by_definition[k], 0.1 * c.grains.sizes.mean_diameter) << name << " sample " << k;
    }
    for (const double h : used) {
      EXPECT_GT(h, 0.0) << name;  // inside the bed: above the floor...
      EXPECT_LT(h, top) << name;  // ...and below the launched grains
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(OptionRuns, TransportBaseBedHeightDrivesTheDynamics) {
  // bed_height.definition = "transport-base" (docs/transport-base.md): the dynamics' h is the
  // solid-fraction h raised by transport_base_offset_diameters, bit for bit at every sample on
  // the bed-height schedule (the final sample holds the h of the last update).
  auto c = test::small_config();
  c.bed_height.definition = wind::BedHeightDefinition::TransportBase;
  c.bed_height.transport_base_offset_diameters = 1.5;  // not the default (2)
  c.time.bed_height_interval = c.time.sample_interval;
  const double d = c.grains.sizes.mean_diameter;
  const auto bed = sim::prepare_bed(c);
  const auto dir = test::temp_dir();
  const auto f = io::H5File::open_read(run_to_end(c, bed, dir));
  const auto used = f.read_vector("/timeseries/bed_height");
  const auto solid = f.read_vector("/timeseries/bed_height_solid_fraction");
  ASSERT_GE(used.size(), 3u);
  for (std::size_t k = 0; k + 1 < used.size(); ++k) EXPECT_EQ(used[k], solid[k] + 1.5 * d) << "sample " << k;
  EXPECT_NEAR(used.back(), solid.back() + 1.5 * d, 0.1 * d);
  std::filesystem::remove_all(dir);
}

TEST(OptionRuns, ClosedFormCalibrationRunsWithTheContinuousTimeDamping) {
  // contact.calibration = "closed-form" (model.md §2): the simulation's pair and wall damping
  // are the damped oscillator's, gamma = 2 sqrt(k m)|ln e|/sqrt(pi^2 + ln^2 e) for the mean
  // pair (m = m_d/2) and the mean grain on the wall (m = m_d), not the numerical calibration's;
  // with the real integrator at the run's step that damping returns e only to a few per cent
  // (why "numerical" is the default), and a run with it goes to the end.
  auto c = test::small_config();
  c.contact.calibration = contact::Calibration::ClosedForm;
  const auto bed = sim::prepare_bed(c);
  const auto s = launched(c, bed);
  const contact::ContactLaw& law = s.contact_law();
  const double m = law.mean_grain_mass;
  const double e = c.contact.restitution, e_w = c.contact.wall_restitution;
  EXPECT_DOUBLE_EQ(law.mean_pair_damping, contact::damping_for_restitution_reduced_mass(c.contact.stiffness, m / 2, e));
  EXPECT_DOUBLE_EQ(law.mean_wall_damping,
                   contact::damping_for_restitution_reduced_mass(c.contact.wall_stiffness, m, e_w));
  const auto numerical = launched(test::small_config(), bed);
  EXPECT_GT(std::abs(numerical.contact_law().mean_pair_damping / law.mean_pair_damping - 1.0), 1e-3);
  const double stepped = contact::restitution_for_damping_numerical_reduced_mass(
      c.contact.stiffness, m / 2, law.mean_pair_damping, s.time_step(), c.contact.attractive_force);
  EXPECT_GT(std::abs(stepped - e), 1e-3 * e) << stepped;
  EXPECT_LT(std::abs(stepped - e), 0.1 * e) << stepped;

  const auto dir = test::temp_dir();
  const auto f = io::H5File::open_read(run_to_end(c, bed, dir));
  const auto M = f.read_vector("/timeseries/M_solid_fraction");
  EXPECT_GT(M.back(), 0.0);  // the launched grains are still aloft at the end
  std::filesystem::remove_all(dir);
}

TEST(OptionRuns, UpdateIntervalHoldsTheProfileForTheWholeInterval) {
  auto c = test::small_config();
  c.wind.update_interval = 1.0;  // beyond the run: the profile of t = 0 is kept throughout
  const auto bed = sim::prepare_bed(c);
  const auto dir = test::temp_dir();
  const auto f = io::H5File::open_read(run_to_end(c, bed, dir));
  const Eigen::MatrixXd wind = f.read_matrix("/profiles/wind");
  ASSERT_GE(wind.rows(), 3);
  for (Eigen::Index r = 1; r < wind.rows(); ++r) EXPECT_EQ(wind.row(r), wind.row(0)) << "profile " << r;
  // With the default (every step) the launched grains change the profile.
  const auto default_dir = test::temp_dir() / "default";
  std::filesystem::create_directories(default_dir);
  const auto g = io::H5File::open_read(run_to_end(test::small_config(), bed, default_dir));
  const Eigen::MatrixXd every_step = g.read_matrix("/profiles/wind");
  EXPECT_NE(every_step.row(every_step.rows() - 1), every_step.row(0));
  std::filesystem::remove_all(dir);
}

TEST(OptionRuns, ExplicitCouplingIsStoppedAsUnstable) {
  // model.md §5: the explicit pass is kept to show that its instability is detected.
  auto c = test::small_config();
  c.wind.coupling = wind::Coupling::Explicit;
  const auto bed = sim::prepare_bed(c);
  const auto dir = test::temp_dir();
  sim::RunOptions run;
  run.output = dir / "run.h5";
  run.provenance = test::provenance_for("explicit");
  try {
    (void)sim::run_sample(c, bed, run);
    FAIL() << "the explicit coupling ran to the end";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wind coupling 'explicit' is unstable"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(OptionRuns, RelaxedWindConvergesToTheRootFindProfileOnAFrozenState) {
  // A state from a real run (10 ms after the launch), frozen: the relaxed field's fixed point
  // is the consistent profile the root find solves for (same cells, same stress definition).
  auto c = test::small_config();
  const auto bed = sim::prepare_bed(c);
  auto s = launched(c, bed);
  for (int k = 0; k < 2000; ++k) s.step();
  const auto& state = s.state();
  wind::WindParams relaxed_params = c.wind;
  relaxed_params.coupling = wind::Coupling::TimeRelaxation;
  relaxed_params.relaxation_weight = 1e-3;  // w R' < 2 (test_relaxation_feedback.cpp)
  wind::CoupledWind root(c.wind, s.box()), relaxed(relaxed_params, s.box());
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, state.position.cols());
  const auto r = root.apply(state, state.velocity, s.bed_height(), 0.0, f);
  ASSERT_TRUE(r.converged);
  ASSERT_GT(r.grains_aloft, 0u);
  for (int k = 0; k < 40000; ++k) {
    f.setZero();
    (void)relaxed.apply(state, state.velocity, s.bed_height(), 0.0, f);
  }
  const double scale = c.wind.drag.fluid_density * c.wind.shear_velocity * c.wind.shear_velocity;
  // After 40000 steps of e -> (1 - w R') e (w R' >= 1e-3) the error is below e^-40 of the start.
  EXPECT_NEAR(relaxed.last_report().bed_particle_stress, r.bed_particle_stress, 10 * c.wind.tolerance * scale);
  const double d = c.grains.sizes.mean_diameter;
  for (const double zd : {0.5, 1.0, 5.0, 20.0, 50.0}) {
    const double z = s.bed_height() + zd * d;
    EXPECT_NEAR(relaxed.wind_speed(z), root.wind_speed(z), 1e-4 * root.wind_speed(z)) << zd << " d";
  }
}
