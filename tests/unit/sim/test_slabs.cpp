// The box split into streamwise slabs (model.md §11) inside a run: one slab is today's run
// to the bit, and with several slabs each slab's h and transport are those of its own
// grains, recorded under /slabs.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "core/random.hpp"
#include "io/h5_file.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/launch.hpp"
#include "sim/recorder.hpp"
#include "sim/run.hpp"
#include "sim/simulation.hpp"
#include "small_run.hpp"

using namespace saltation;

namespace {

void two_slabs_with_a_step(sim::SimulationConfig& c) {
  c.space.slab_length_diameters = 4.0;  // the small box is 8 d long
  c.space.shear_velocity_2 = 1.2;
  c.space.stretch_begin_diameters = 4.0;
  c.space.stretch_end_diameters = 8.0;
}

}  // namespace

TEST(Slabs, OneSlabGivenExplicitlyWritesTheHomogeneousRunsBits) {
  const auto c = test::small_config();
  auto one = c;
  one.space.slab_length_diameters = c.geometry.length_x_diameters;  // the whole box
  one.space.shear_velocity_2 = 1.7;                                 // with an empty stretch: unused
  one.space.stretch_begin_diameters = one.space.stretch_end_diameters = 8.0;
  ASSERT_TRUE(sim::validate(one).empty()) << sim::validate(one).front();
  const auto bed = sim::prepare_bed(c);
  const auto dir = test::temp_dir();
  ASSERT_EQ(sim::run_sample(c, bed, test::run_into(dir / "default.h5", "a")), sim::RunOutcome::Completed);
  ASSERT_EQ(sim::run_sample(one, bed, test::run_into(dir / "one_slab.h5", "a")), sim::RunOutcome::Completed);
  EXPECT_EQ(test::differing_datasets(dir / "default.h5", dir / "one_slab.h5"), std::vector<std::string>{});
  EXPECT_FALSE(io::H5File::open_read(dir / "one_slab.h5").exists("/slabs"));
  std::filesystem::remove_all(dir);
}

TEST(Slabs, EachSlabsBedHeightAndTransportAreThoseOfItsOwnGrains) {
  auto c = test::small_config();
  two_slabs_with_a_step(c);
  ASSERT_TRUE(sim::validate(c).empty()) << sim::validate(c).front();
  const auto bed = sim::prepare_bed(c);
  core::ParticleState state = bed.state;
  core::Rng rng(core::derive_seed(c.run.seed, 1));
  sim::launch_grains(state, c, bed.bed_height, rng);
  sim::Simulation simulation(c, std::move(state), sim::Forcing::Wind);
  sim::Recorder recorder(c);
  for (int k = 0; k < 400; ++k) simulation.step();
  ASSERT_EQ(simulation.slab_count(), 2u);
  recorder.sample(simulation);
  const auto& slabs = recorder.slabs();
  ASSERT_EQ(slabs.x.size(), 2u);
  EXPECT_EQ(slabs.shear_velocity, (std::vector<double>{0.8, 1.2}));
  const double d = c.grains.sizes.mean_diameter;
  const double slab_length = 4.0 * d, area = slab_length * simulation.box().length_y;
  const auto& s = simulation.state();
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<Eigen::Index> members;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(s.size()); ++i) {
      const double x = core::PeriodicBox::wrap_1d(s.position(0, i), simulation.box().length_x);
      if (static_cast<std::size_t>(x / slab_length) == j) members.push_back(i);
    }
    ASSERT_FALSE(members.empty());
    // The h in use (the next test checks it against the slab's own solid fraction).
    EXPECT_EQ(slabs.rows.at("bed_height").back()[j], simulation.slab_bed_heights()[j]);
    // Q above the slab's h, counted by hand.
    const double h = simulation.slab_bed_heights()[j];
    double q = 0.0, m = 0.0;
    for (const Eigen::Index i : members)
      if (s.position(2, i) > h) {
        q += s.mass[i] * s.velocity(0, i);
        m += s.mass[i];
      }
    EXPECT_DOUBLE_EQ(slabs.rows.at("Q").back()[j], q / area) << "slab " << j;
    EXPECT_DOUBLE_EQ(slabs.rows.at("M").back()[j], m / area) << "slab " << j;
  }
}

TEST(Slabs, TheSlabsBedHeightIsTheSolidFractionOfItsGrainsAtEachRecomputation) {
  auto c = test::small_config();
  two_slabs_with_a_step(c);
  c.time.bed_height_interval = 1e-7;  // every step, so the h in use belongs to the current state
  const auto bed = sim::prepare_bed(c);
  sim::Simulation simulation(c, bed.state, sim::Forcing::Wind);
  for (int k = 0; k < 50; ++k) simulation.step();
  const double d = c.grains.sizes.mean_diameter;
  const auto& s = simulation.state();
  core::PeriodicBox slab_box = simulation.box();
  slab_box.length_x = 4.0 * d;
  wind::BedHeightParams bp = c.bed_height;
  bp.mean_diameter = d;
  double mean = 0.0;
  for (std::size_t j = 0; j < 2; ++j) {
    core::ParticleState own;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(s.size()); ++i)
      if (simulation.slab_partition().slab_of()[static_cast<std::size_t>(i)] == j)
        own.add_grain(s.position.col(i), 2.0 * s.radius[i], c.grains.density);
    wind::BedHeight h_own(bp, slab_box);
    (void)h_own.solid_fraction(own);
    EXPECT_EQ(simulation.slab_bed_heights()[j], h_own.solid_fraction_height()) << "slab " << j;
    mean += 0.5 * h_own.solid_fraction_height();
  }
  EXPECT_EQ(simulation.bed_height(), mean);
}

TEST(Slabs, TheRunFileHoldsOneRowPerSampleAndOneColumnPerSlab) {
  auto c = test::small_config();
  two_slabs_with_a_step(c);
  const auto bed = sim::prepare_bed(c);
  const auto dir = test::temp_dir();
  ASSERT_EQ(sim::run_sample(c, bed, test::run_into(dir / "run.h5", "a")), sim::RunOutcome::Completed);
  const auto f = io::H5File::open_read(dir / "run.h5");
  const auto times = f.read_vector("/timeseries/time");
  EXPECT_EQ(f.read_vector("/slabs/time"), times);
  EXPECT_EQ(f.read_vector("/slabs/shear_velocity"), (std::vector<double>{0.8, 1.2}));
  for (const char* name : {"bed_height", "M", "Q", "V", "Q_above_1d", "Mvz2_above_1d", "Q_faster_0.1mps",
                           "fluid_bed_stress"}) {
    const Eigen::MatrixXd m = f.read_matrix(std::string("/slabs/") + name);
    EXPECT_EQ(m.rows(), static_cast<Eigen::Index>(times.size())) << name;
    EXPECT_EQ(m.cols(), 2) << name;
  }
  // The mean of the slabs' fluid stresses is the box's (equal footprints).
  const Eigen::MatrixXd stress = f.read_matrix("/slabs/fluid_bed_stress");
  const auto box_stress = f.read_vector("/timeseries/fluid_bed_stress");
  EXPECT_DOUBLE_EQ(0.5 * (stress(0, 0) + stress(0, 1)), box_stress[0]);
  std::filesystem::remove_all(dir);
}
