// MoverAwareVerletList against brute force: after every update, every pair that touches
// (minimum image) must be in the list, whatever the mix of slow and fast grains.
#include <gtest/gtest.h>

#include <set>

#include "core/random.hpp"
#include "neighbor/mover_aware_list.hpp"

using namespace saltation;

namespace {
constexpr double kD = 200e-6;

std::set<std::pair<std::uint32_t, std::uint32_t>> touching_pairs(const core::ParticleState& s,
                                                                 const core::PeriodicBox& box) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.size(); ++j) {
      const Eigen::Vector3d d = box.minimum_image(s.position.col(i) - s.position.col(j));
      if (d.norm() < s.radius[i] + s.radius[j]) out.insert({i, j});
    }
  return out;
}

void expect_contains_all_contacts(const neighbor::MoverAwareVerletList& list, const core::ParticleState& s,
                                  const core::PeriodicBox& box, int step) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  const auto& p = list.pairs();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto key = std::make_pair(std::min(p.first[k], p.second[k]), std::max(p.first[k], p.second[k]));
    ASSERT_NE(p.first[k], p.second[k]);
    ASSERT_TRUE(listed.insert(key).second) << "pair listed twice at step " << step;
  }
  for (const auto& c : touching_pairs(s, box))
    ASSERT_TRUE(listed.count(c)) << "missed contact " << c.first << "-" << c.second << " at step " << step;
}
}  // namespace

TEST(MoverAwareVerletList, FindsEveryContactWithSlowAndFastGrains) {
  const std::uint64_t seed = 2024;
  SCOPED_TRACE("seed " + std::to_string(seed));
  core::Rng rng(seed);
  const core::PeriodicBox box{.length_x = 10 * kD, .length_y = 4 * kD, .height = 60 * kD};
  core::ParticleState s;
  // A dense, overlapping "bed" (soft contacts overlap) and grains flying through it.
  for (int i = 0; i < 160; ++i)
    s.add_grain(Eigen::Vector3d(core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
                                core::uniform(rng, 0.5 * kD, 4 * kD)),
                kD * core::uniform(rng, 0.7, 1.3), 2650);
  neighbor::MoverAwareVerletList list(0.2 * kD);
  std::uint64_t rebuilds = 0;
  for (int step = 0; step < 400; ++step) {
    rebuilds += list.update(s, box);
    expect_contains_all_contacts(list, s, box, step);
    // Slow creep for all, fast flight for a few (up to 0.4 d per step), also across the
    // periodic boundaries and down into the bed.
    for (std::uint32_t i = 0; i < s.size(); ++i) {
      const double amp = (i % 23 == 0) ? 0.4 * kD : 0.004 * kD;
      Eigen::Vector3d step_vec(core::uniform(rng, -amp, amp), core::uniform(rng, -amp, amp),
                               core::uniform(rng, -amp, amp));
      s.position.col(i) += step_vec;
      s.position(2, i) = std::clamp(s.position(2, i), 0.3 * kD, 10 * kD);
      box.wrap(s.position.col(i));
    }
  }
  // The point of the list: fast grains do not force a rebuild every step.
  EXPECT_LT(rebuilds, 100u);
}

TEST(MoverAwareVerletList, RebuildFromReferenceReproducesThePairs) {
  core::Rng rng(7);
  const core::PeriodicBox box{.length_x = 8 * kD, .length_y = 4 * kD, .height = 40 * kD};
  core::ParticleState s;
  for (int i = 0; i < 80; ++i)
    s.add_grain(Eigen::Vector3d(core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
                                core::uniform(rng, 0.5 * kD, 3 * kD)), kD, 2650);
  auto move = [&](core::ParticleState& state, int step) {
    // A third of the grains drift by 0.02-0.05 d per step: they become movers one by one,
    // and their queries add up to a rebuild by query work within the 120 steps.
    for (std::uint32_t i = 0; i < state.size(); i += 3) state.position(0, i) += (0.02 + 0.01 * (i % 4)) * kD;
    state.position(2, static_cast<Eigen::Index>(step % state.size())) += 0.001 * kD;
    for (std::uint32_t i = 0; i < state.size(); ++i) box.wrap(state.position.col(i));
  };
  // Movers up to half the grains, so that builds come from the query work.
  neighbor::MoverAwareVerletList a(0.2 * kD, 0.5);
  // Stop where a has movers and query work since its last build, i.e. mid-way.
  int step = 0;
  for (; step < 60 || a.mover_count() == 0 || a.query_work() == 0; ++step) {
    ASSERT_LT(step, 300) << "never reached a state with movers";
    move(s, step);
    (void)a.update(s, box);
  }
  // "Resume" b from a's saved reference and query work, then run both on.
  core::ParticleState t = s;
  neighbor::MoverAwareVerletList b(0.2 * kD, 0.5);
  b.rebuild_from(a.reference_positions(), a.query_work(), t, box);
  (void)b.update(t, box);
  EXPECT_EQ(a.pairs().first, b.pairs().first);
  EXPECT_EQ(a.pairs().second, b.pairs().second);
  const std::uint64_t a_builds = a.rebuild_count(), b_builds = b.rebuild_count();
  for (const int stop = step + 120; step < stop; ++step) {
    move(s, step);
    move(t, step);
    const bool ra = a.update(s, box), rb = b.update(t, box);
    ASSERT_EQ(ra, rb) << "rebuild decisions differ at step " << step;
    ASSERT_EQ(a.pairs().first, b.pairs().first) << "step " << step;
    ASSERT_EQ(a.pairs().second, b.pairs().second) << "step " << step;
  }
  EXPECT_GT(a.rebuild_count() - a_builds, 0u);  // the continuation did rebuild
  EXPECT_EQ(a.rebuild_count() - a_builds, b.rebuild_count() - b_builds);
}

TEST(MoverAwareVerletList, FindsContactsAmongGrainsHighAboveTheBed) {
  // A dense cloud of fast grains far above the bed (and partly above the box top), where
  // the bed's cells end: their contacts come from the mover grid alone; others dive into
  // the bed's surface.
  core::Rng rng(99);
  const core::PeriodicBox box{.length_x = 12 * kD, .length_y = 5 * kD, .height = 30 * kD};
  core::ParticleState s;
  for (int i = 0; i < 150; ++i)
    s.add_grain(Eigen::Vector3d(core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
                                core::uniform(rng, 0.5 * kD, 3 * kD)),
                kD * core::uniform(rng, 0.7, 1.3), 2650);
  for (int i = 0; i < 40; ++i)
    s.add_grain(Eigen::Vector3d(core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, 2 * kD),
                                core::uniform(rng, 26 * kD, 32 * kD)),
                kD * core::uniform(rng, 0.7, 1.3), 2650);
  neighbor::MoverAwareVerletList list(0.2 * kD, 0.5);
  std::size_t most_movers = 0;
  for (int step = 0; step < 200; ++step) {
    (void)list.update(s, box);
    most_movers = std::max(most_movers, list.mover_count());
    expect_contains_all_contacts(list, s, box, step);
    for (std::uint32_t i = 150; i < s.size(); ++i) {
      // The cloud drifts in x at 0.3 d per step and sinks slowly towards the bed.
      s.position(0, i) += 0.3 * kD;
      s.position(2, i) -= (i % 2 == 0 ? 0.15 : 0.02) * kD;
      s.position(1, i) += core::uniform(rng, -0.05, 0.05) * kD;
      box.wrap(s.position.col(i));
    }
  }
  EXPECT_GE(most_movers, 40u);  // the cloud really was handled as movers
}
