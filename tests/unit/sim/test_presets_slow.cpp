// The "thick" and "radius-reading" geometry presets in a real run (issue 17): the settled
// bed has the depth its grain count implies, and a short run of it resumes bit-identically.
// Slow: their beds have 5000 and 1400 grains (a minute or more to settle in release).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/constants.hpp"
#include "small_run.hpp"

using namespace saltation;

namespace {
// Random packings of spheres lie between loose (0.55) and close (0.64) packing.
constexpr double kLoosePacking = 0.55;
constexpr double kClosePacking = 0.64;

void check_preset(sim::GeometryPreset preset) {
  sim::SimulationConfig c;
  c.geometry.preset = preset;
  // Settled enough for a bed's depth (the small test bed's criterion), and short runs.
  c.bed_preparation.settle_kinetic_energy = 1e-3;
  c.bed_preparation.min_settle_time = 0.05;
  c.time.end_time = 0.01;
  c.launch.grains = 3;
  const sim::GeometryParams g = sim::resolve_geometry(c.geometry);
  const auto bed = sim::prepare_bed(c);
  ASSERT_EQ(bed.state.size(), static_cast<std::size_t>(g.bed_grains));
  // The bed's depth if its grains filled the footprint at a random packing [d]; h (the top
  // of the dense region by the solid fraction) lies below the loose packing's depth and
  // within the top three layers of the close packing's (the surface layers are loose).
  const double volume = g.bed_grains * core::pi / 6.0;  // [d^3]
  const double footprint = g.length_x_diameters * g.length_y_diameters;
  const double h = bed.bed_height / c.grains.sizes.mean_diameter;
  std::printf("%d grains on %g d^2: h = %.2f d (dense depths %.2f .. %.2f d)\n", g.bed_grains, footprint, h,
              volume / (footprint * kClosePacking), volume / (footprint * kLoosePacking));
  EXPECT_LT(h, volume / (footprint * kLoosePacking));
  EXPECT_GT(h, volume / (footprint * kClosePacking) - 3.0);

  const auto dir = test::temp_dir();
  test::expect_resumed_from_checkpoint_exactly(test::resume_and_compare(c, bed, dir));
  std::filesystem::remove_all(dir);
}
}  // namespace

TEST(PresetsSlow, ThickBedIsTwelveLayersDeepAndResumesExactly) { check_preset(sim::GeometryPreset::Thick); }

TEST(PresetsSlow, RadiusReadingBedIsTwelveLayersDeepAndResumesExactly) {
  check_preset(sim::GeometryPreset::RadiusReading);
}
