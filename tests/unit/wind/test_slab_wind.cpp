// The wind per streamwise slab (model.md §11): which slab holds a grain, the slab keys'
// checks, and SlabWind against independent references: one slab is the homogeneous wind
// bit for bit, and a box made of copies of one slab's grains gives each copy exactly the
// forces the homogeneous wind of one slab gives the original.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "wind/coupled_wind.hpp"
#include "wind/slab_params.hpp"
#include "wind/slab_partition.hpp"
#include "wind/slab_wind.hpp"
#include "wind_test_support.hpp"

namespace saltation::wind {
namespace {

using test::add_cloud;
using test::kDiameter;

// A bed layer at rest under a saltating cloud, as in the coupled-wind tests.
core::ParticleState cloud_over_bed(const core::PeriodicBox& box, std::uint64_t seed) {
  core::Rng rng(seed);
  core::ParticleState s;
  add_cloud(s, box, rng, 60, 0.5 * kDiameter, 3 * kDiameter, 0.0, 0.0, 0.0);
  add_cloud(s, box, rng, 80, 4 * kDiameter, 40 * kDiameter, 0.2, 3.0, 0.5);
  return s;
}

// `copies` copies of `s` side by side in x, copy c at indices [c n, (c + 1) n).
core::ParticleState tiled(const core::ParticleState& s, double length, int copies) {
  core::ParticleState out;
  for (int c = 0; c < copies; ++c)
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(s.size()); ++i) {
      Eigen::Vector3d at = s.position.col(i);
      at.x() += c * length;
      out.add_grain(at, 2.0 * s.radius[i], test::kGrainDensity);
      out.velocity.col(static_cast<Eigen::Index>(out.size() - 1)) = s.velocity.col(i);
    }
  return out;
}

bool same_bits(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  return a.cols() == b.cols() && std::equal(a.data(), a.data() + a.size(), b.data());
}

TEST(SlabPartition, EveryGrainIsInTheSlabHoldingItsCentreInIndexOrder) {
  const core::PeriodicBox box{40 * kDiameter, 7.5 * kDiameter, 400 * kDiameter};
  core::Rng rng(7);
  core::ParticleState s;
  add_cloud(s, box, rng, 300, 0.5 * kDiameter, 30 * kDiameter, -1.0, 1.0, 0.5);
  // Outside the box in x (a grain not yet wrapped) and exactly on the far face.
  s.position(0, 3) = -0.25 * box.length_x;
  s.position(0, 4) = box.length_x;
  SlabPartition p(box.length_x, 8);
  p.assign(s);
  std::size_t listed = 0;
  for (std::size_t j = 0; j < p.count(); ++j) {
    const auto m = p.members(j);
    EXPECT_TRUE(std::is_sorted(m.begin(), m.end())) << "slab " << j;
    for (const Eigen::Index i : m) {
      const double x = core::PeriodicBox::wrap_1d(s.position(0, i), box.length_x);
      EXPECT_GE(x, static_cast<double>(j) * p.slab_length()) << "grain " << i;
      EXPECT_LT(x, static_cast<double>(j + 1) * p.slab_length()) << "grain " << i;
      EXPECT_EQ(p.slab_of()[static_cast<std::size_t>(i)], j);
    }
    listed += m.size();
  }
  EXPECT_EQ(listed, s.size());
  EXPECT_EQ(p.slab_of()[3], 6u);  // -L/4 wraps to 3L/4: slab 6 of 8
  EXPECT_EQ(p.slab_of()[4], 0u);  // x = L is x = 0
}

TEST(SlabPartition, SortingOnlyTheGrainsAboveAHeightKeepsTheirOrderAndLeavesTheRestInNoSlab) {
  const core::PeriodicBox box{40 * kDiameter, 7.5 * kDiameter, 400 * kDiameter};
  core::Rng rng(9);
  core::ParticleState s;
  add_cloud(s, box, rng, 300, 0.5 * kDiameter, 30 * kDiameter, -1.0, 1.0, 0.5);
  const double height = 10 * kDiameter;
  SlabPartition all(box.length_x, 8), above(box.length_x, 8);
  all.assign(s);
  above.assign_above(s, height);
  EXPECT_TRUE(all.complete());
  EXPECT_FALSE(above.complete());
  std::size_t placed = 0;
  for (std::size_t j = 0; j < 8; ++j) {
    std::vector<Eigen::Index> expected;
    for (const Eigen::Index i : all.members(j))
      if (s.position(2, i) > height) expected.push_back(i);
    const auto got = above.members(j);
    EXPECT_EQ(std::vector<Eigen::Index>(got.begin(), got.end()), expected) << "slab " << j;
    placed += got.size();
  }
  ASSERT_GT(placed, 0u);
  ASSERT_LT(placed, s.size());
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(s.size()); ++i)
    EXPECT_EQ(above.slab_of()[static_cast<std::size_t>(i)],
              s.position(2, i) > height ? all.slab_of()[static_cast<std::size_t>(i)] : SlabPartition::kNoSlab);
  // A slab's wind given only the grains above its h + z_0 is the wind given all of them.
  WindParams params;
  const std::vector<double> u{1.2, 1.2, 1.2, 1.2, 1.8, 1.8, 1.8, 1.8};
  const std::vector<double> h(8, height - params.roughness_length);
  SlabWind from_all(params, u, box), from_above(params, u, box);
  Eigen::Matrix3Xd f1 = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size())), f2 = f1;
  (void)from_all.apply(s, s.velocity, h, &all, 0.0, f1);
  (void)from_above.apply(s, s.velocity, h, &above, 0.0, f2);
  EXPECT_TRUE(same_bits(f1, f2));
}

TEST(SlabParams, TheDefaultIsOneSlabWithoutAStretch) {
  const SlabParams p;
  EXPECT_TRUE(p.validate(50).empty());
  EXPECT_EQ(p.slab_count(50), 1u);
  EXPECT_EQ(p.slab_shear_velocities(1.2, 50), std::vector<double>{1.2});
}

TEST(SlabParams, EachSlabGetsTheShearVelocityOfWhereItsCentreLies) {
  SlabParams p{.slab_length_diameters = 25, .shear_velocity_2 = 1.8, .stretch_begin_diameters = 50,
               .stretch_end_diameters = 100};
  ASSERT_TRUE(p.validate(200).empty());
  EXPECT_EQ(p.slab_count(200), 8u);
  EXPECT_EQ(p.slab_shear_velocities(1.6, 200),
            (std::vector<double>{1.6, 1.6, 1.8, 1.8, 1.6, 1.6, 1.6, 1.6}));
}

// Every message names the key and what is allowed.
void expect_problem(const SlabParams& p, double box, const std::string& key, const std::string& allowed) {
  const auto problems = p.validate(box);
  const bool found = std::any_of(problems.begin(), problems.end(), [&](const std::string& m) {
    return m.find(key) != std::string::npos && m.find(allowed) != std::string::npos;
  });
  EXPECT_TRUE(found) << key << " / " << allowed << " not among " << problems.size() << " problems"
                     << (problems.empty() ? "" : ": " + problems.front());
}

TEST(SlabParams, BadValuesAreRefusedNamingTheKeyAndTheAllowedRange) {
  expect_problem({.slab_length_diameters = 30}, 200, "space.slab_length_diameters = 30", "L/n");
  expect_problem({.slab_length_diameters = 400}, 200, "space.slab_length_diameters", "L/n");
  expect_problem({.shear_velocity_2 = 0.0}, 200, "space.shear_velocity_2", "positive");
  expect_problem({.slab_length_diameters = 25, .stretch_begin_diameters = -5, .stretch_end_diameters = 100}, 200,
                 "space.stretch_begin_diameters = -5", "[0, 200]");
  expect_problem({.slab_length_diameters = 25, .stretch_begin_diameters = 0, .stretch_end_diameters = 250}, 200,
                 "space.stretch_end_diameters = 250", "[0, 200]");
  expect_problem({.slab_length_diameters = 25, .stretch_begin_diameters = 100, .stretch_end_diameters = 50}, 200,
                 "space.stretch_end_diameters = 50", "[stretch_begin_diameters, 200]");
  expect_problem({.slab_length_diameters = 25, .stretch_begin_diameters = 60, .stretch_end_diameters = 100}, 200,
                 "space.stretch_begin_diameters = 60", "slab boundary");
  // 37.5 d slabs divide 150 d: quotients of decimal lengths that are whole up to round-off.
  EXPECT_TRUE(SlabParams({.slab_length_diameters = 37.5}).validate(150).empty());
}

TEST(SlabWind, OneSlabIsTheHomogeneousWindBitForBit) {
  const core::PeriodicBox box = test::paper_box();
  core::ParticleState s = cloud_over_bed(box, 11);
  WindParams params;
  const double u = params.shear_velocity;
  CoupledWind homogeneous(params, box);
  SlabWind slabs(params, std::span<const double>(&u, 1), box);
  const double h = 3 * kDiameter;
  // Several steps, the grains moving between them, so the warm start, the remembered slope
  // and the previous step's order all take part.
  for (int step = 0; step < 5; ++step) {
    Eigen::Matrix3Xd f1 = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size())), f2 = f1;
    const WindStepReport r1 = homogeneous.apply(s, s.velocity, h, step * 1e-5, f1);
    const WindStepReport r2 = slabs.apply(s, s.velocity, std::span<const double>(&h, 1), nullptr, step * 1e-5, f2);
    EXPECT_TRUE(same_bits(f1, f2)) << "step " << step;
    EXPECT_EQ(r1.sweeps, r2.sweeps);
    EXPECT_EQ(r1.bed_particle_stress, r2.bed_particle_stress);
    EXPECT_EQ(homogeneous.save_state(), slabs.save_state());
    s.position.row(2).array() += 0.01 * kDiameter * s.velocity.row(2).array();
  }
}

TEST(SlabWind, EachCopyOfASlabFeelsExactlyTheWindOfThatSlabAlone) {
  // Four slabs holding copies of the same grains, each slab with its own u* and its own h:
  // slab j must give its copy the forces a homogeneous wind over one slab's footprint, at
  // u*_j and h_j, gives the original, to the bit (the same grains, in the same order).
  const core::PeriodicBox one{50 * kDiameter, 7.5 * kDiameter, 400 * kDiameter};
  constexpr int kSlabs = 4;  // a power of two: L/4 of the long box is the short box's length exactly
  core::PeriodicBox box = one;
  box.length_x = kSlabs * one.length_x;
  core::ParticleState base = cloud_over_bed(one, 23);
  const core::ParticleState s = tiled(base, one.length_x, kSlabs);
  const std::vector<double> u{1.0, 1.2, 1.8, 0.8};
  const std::vector<double> h{3.0 * kDiameter, 3.1 * kDiameter, 2.9 * kDiameter, 3.0 * kDiameter};
  WindParams params;
  SlabWind slabs(params, u, box);
  SlabPartition partition(box.length_x, kSlabs);
  partition.assign(s);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size()));
  const WindStepReport sum = slabs.apply(s, s.velocity, h, &partition, 0.0, f);
  const auto n = static_cast<Eigen::Index>(base.size());
  std::size_t aloft = 0;
  for (int j = 0; j < kSlabs; ++j) {
    WindParams pj = params;
    pj.shear_velocity = u[static_cast<std::size_t>(j)];
    CoupledWind alone(pj, one);
    Eigen::Matrix3Xd fj = Eigen::Matrix3Xd::Zero(3, n);
    aloft += alone.apply(base, base.velocity, h[static_cast<std::size_t>(j)], 0.0, fj).grains_aloft;
    EXPECT_TRUE(same_bits(fj, f.middleCols(j * n, n))) << "slab " << j;
    EXPECT_EQ(alone.save_state(), slabs.slab(static_cast<std::size_t>(j)).save_state()) << "slab " << j;
  }
  EXPECT_EQ(sum.grains_aloft, aloft);
  // The checkpoint holds every slab's memory and restores it.
  SlabWind restored(params, u, box);
  restored.restore_state(slabs.save_state());
  EXPECT_EQ(restored.save_state(), slabs.save_state());
}

TEST(SlabWind, AGrainThatCrossesIntoTheNextSlabIsDraggedByThatSlabOnly) {
  const core::PeriodicBox one{50 * kDiameter, 7.5 * kDiameter, 400 * kDiameter};
  core::PeriodicBox box = one;
  box.length_x = 2 * one.length_x;
  core::ParticleState s = tiled(cloud_over_bed(one, 5), one.length_x, 2);
  // A grain high up in slab 0, so that it is in slab 0's order from the first call on.
  const Eigen::Index g = 70;
  s.position(2, g) = 30 * kDiameter;
  const std::vector<double> u{1.2, 0.4};
  const std::vector<double> h{3 * kDiameter, 3 * kDiameter};
  SlabWind slabs(WindParams{}, u, box);
  SlabPartition partition(box.length_x, 2);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size()));
  partition.assign(s);
  (void)slabs.apply(s, s.velocity, h, &partition, 0.0, f);
  const std::size_t before0 = slabs.slab(0).last_report().grains_aloft;
  const std::size_t before1 = slabs.slab(1).last_report().grains_aloft;
  s.position(0, g) = 1.5 * one.length_x;  // into slab 1
  partition.assign(s);
  f.setZero();
  (void)slabs.apply(s, s.velocity, h, &partition, 1e-5, f);
  EXPECT_EQ(slabs.slab(0).last_report().grains_aloft, before0 - 1);
  EXPECT_EQ(slabs.slab(1).last_report().grains_aloft, before1 + 1);
  // Its drag is that of slab 1's weaker wind: the same as that of a copy placed there from the start.
  SlabWind fresh(WindParams{}, u, box);
  Eigen::Matrix3Xd f_fresh = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size()));
  (void)fresh.apply(s, s.velocity, h, &partition, 1e-5, f_fresh);
  EXPECT_LT(std::abs(f(0, g) - f_fresh(0, g)), 1e-3 * std::abs(f_fresh(0, g)))
      << "the warm starts differ, the roots agree within the tolerance";
}

}  // namespace
}  // namespace saltation::wind
