// The skin list: rebuilt exactly when needed, and never missing a contact in between.
#include <gtest/gtest.h>

#include "brute_force.hpp"
#include "core/random.hpp"
#include "neighbor/verlet_list.hpp"

namespace {
using saltation::core::ParticleState;
using saltation::core::PeriodicBox;
using saltation::core::Rng;
using saltation::core::uniform;
using saltation::neighbor::VerletList;
namespace nt = saltation::neighbor::testing;

constexpr double d = 200e-6;  // [m]

TEST(VerletList, RebuildsOnlyWhenSomeGrainMovedMoreThanHalfTheSkin) {
  const PeriodicBox box{.length_x = 10 * d, .length_y = 5 * d, .height = 10 * d};
  ParticleState s;
  for (int i = 0; i < 20; ++i) s.add_grain({(i % 10 + 0.5) * d, (i / 10 + 0.5) * d, d}, d, 2650.0);
  const double skin = 0.2 * d;
  VerletList list(skin);
  EXPECT_TRUE(list.update(s, box));  // first call builds
  EXPECT_FALSE(list.update(s, box));
  s.position(0, 3) += 0.49 * skin;
  EXPECT_FALSE(list.update(s, box));
  s.position(0, 3) += 0.02 * skin;  // now 0.51 skin from where it was at the build
  EXPECT_TRUE(list.update(s, box));
  // Wrapping across the periodic boundary is not a move.
  s.position(0, 0) = 0.0;
  list.force_rebuild();
  EXPECT_TRUE(list.update(s, box));
  s.position(0, 0) = std::nextafter(box.length_x, 0.0);
  EXPECT_FALSE(list.update(s, box));
  // Adding a grain rebuilds.
  s.add_grain({5 * d, 2 * d, 3 * d}, d, 2650.0);
  EXPECT_TRUE(list.update(s, box));
  EXPECT_EQ(list.rebuild_count(), 4u);
}

TEST(VerletList, NeverMissesAContactDuringARandomWalk) {
  const std::uint64_t seed = 314;
  Rng rng(seed);
  const PeriodicBox box{.length_x = 12 * d, .length_y = 4 * d, .height = 12 * d};
  ParticleState s;
  for (int i = 0; i < 150; ++i)
    s.add_grain({uniform(rng, 0, box.length_x), uniform(rng, 0, box.length_y),
                 uniform(rng, 0, box.height)},
                uniform(rng, 0.7 * d, 1.3 * d), 2650.0);
  const double skin = 0.2 * d;
  VerletList list(skin);
  nt::PairSet listed;
  for (int step = 0; step < 150; ++step) {
    for (Eigen::Index i = 0; i < s.position.cols(); ++i) {
      for (int a = 0; a < 3; ++a) s.position(a, i) += uniform(rng, -0.08, 0.08) * skin;
      box.wrap(s.position.col(i));
    }
    if (list.update(s, box)) {  // the list changes only when rebuilt
      bool well_formed = false;
      listed = nt::as_set(list.pairs(), well_formed);
      ASSERT_TRUE(well_formed);
    }
    // Every touching pair (skin 0) must be among the candidates.
    std::size_t missing = 0;
    for (const auto& p : nt::brute_force_pairs(s, box, 0.0)) missing += listed.count(p) ? 0 : 1;
    ASSERT_EQ(missing, 0u) << "seed " << seed << " step " << step << ": pairs in contact but not listed";
  }
  EXPECT_GT(list.rebuild_count(), 5u);
  EXPECT_LT(list.rebuild_count(), 75u) << "the skin should save most rebuilds";
}

TEST(VerletList, RejectsNonPositiveSkin) {
  EXPECT_THROW(VerletList(0.0), std::invalid_argument);
  EXPECT_THROW(VerletList(-1.0), std::invalid_argument);
}

}  // namespace
