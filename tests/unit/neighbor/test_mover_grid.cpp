// MoverGrid against brute force: every pair closer than the cell size is visited exactly
// once (i < j), in tall, narrow and periodic boxes, with grains above the top and below 0,
// and rebinning a different set empties the old cells.
#include <gtest/gtest.h>

#include <set>

#include "core/random.hpp"
#include "neighbor/mover_grid.hpp"

using namespace saltation;

namespace {
constexpr double kCell = 300e-6;  // [m] min cell size

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet visited_pairs(const neighbor::MoverGrid& grid) {
  PairSet out;
  grid.for_each_pair([&](std::uint32_t i, std::uint32_t j) {
    EXPECT_LT(i, j);
    EXPECT_TRUE(out.insert({i, j}).second) << "pair " << i << "-" << j << " visited twice";
  });
  return out;
}

void check_box(const core::PeriodicBox& box, std::uint64_t seed) {
  SCOPED_TRACE("box " + std::to_string(box.length_x / kCell) + " x " + std::to_string(box.length_y / kCell) +
               " cells, seed " + std::to_string(seed));
  core::Rng rng(seed);
  Eigen::Matrix3Xd pos(3, 300);
  for (Eigen::Index i = 0; i < pos.cols(); ++i)
    pos.col(i) << core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
        // Clustered in a few slabs so that pairs exist, some above the top and below 0.
        core::uniform(rng, -0.5, 1.5) * box.height * (i % 3 == 0 ? 1.0 : 0.01);
  neighbor::MoverGrid grid;
  grid.configure(box, kCell);
  for (int round = 0; round < 3; ++round) {
    std::vector<std::uint32_t> grains;
    for (std::uint32_t i = 0; i < pos.cols(); ++i)
      if (core::uniform(rng, 0, 1) < 0.5) grains.push_back(i);
    grid.bin(grains, pos, box);
    const PairSet visited = visited_pairs(grid);
    const std::set<std::uint32_t> in(grains.begin(), grains.end());
    for (const auto& [i, j] : visited) EXPECT_TRUE(in.count(i) && in.count(j)) << "unbinned grain visited";
    for (std::size_t a = 0; a < grains.size(); ++a)
      for (std::size_t b = a + 1; b < grains.size(); ++b) {
        const auto i = grains[a], j = grains[b];
        if (box.minimum_image(pos.col(i) - pos.col(j)).norm() < kCell) {
          EXPECT_TRUE(visited.count({std::min(i, j), std::max(i, j)})) << "missed " << i << "-" << j;
        }
      }
  }
}
}  // namespace

TEST(MoverGrid, VisitsEveryClosePairOnceInWideBoxes) {
  check_box({.length_x = 10.5 * kCell, .length_y = 4.2 * kCell, .height = 40 * kCell}, 1);
}

TEST(MoverGrid, VisitsEveryClosePairOnceInNarrowBoxes) {
  // One and two cells across: offsets -1 and +1 name the same cell.
  check_box({.length_x = 1.5 * kCell, .length_y = 2.5 * kCell, .height = 30 * kCell}, 2);
  check_box({.length_x = 2.2 * kCell, .length_y = 1.1 * kCell, .height = 20 * kCell}, 3);
}

TEST(MoverGrid, RejectsANonPositiveCellSize) {
  neighbor::MoverGrid grid;
  EXPECT_THROW(grid.configure({.length_x = 1, .length_y = 1, .height = 1}, 0.0), std::invalid_argument);
}
