// MoverGrid against brute force: every pair closer than the cell size is visited exactly
// once (i < j), in tall, narrow and periodic boxes, with grains above the top and below 0,
// and rebinning a different set empties the old cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

#include "core/random.hpp"
#include "neighbor/grid_geometry.hpp"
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

namespace {
// The order of the visits decides the order of the movers' pairs in the force loop, and so
// the bits of a run: it must be the plain stencil walk's, whatever shortcuts the walk takes.
// Reference: each grain's cell as the binning computes it; a cell lists its grains last
// binned first (linked lists grow at the head); grain k pairs with the grains binned before
// it in its own cell, then with every grain of its 13 forward cells, in stencil order.
std::vector<std::pair<std::uint32_t, std::uint32_t>> stencil_walk_order(const std::vector<std::uint32_t>& grains,
                                                                       const Eigen::Matrix3Xd& pos,
                                                                       const core::PeriodicBox& box) {
  namespace g = neighbor::grid;
  const auto shape = g::shape_for(box.length_x, box.length_y, box.height, kCell);
  std::vector<std::array<int, 3>> at;
  for (const std::uint32_t i : grains)
    at.push_back({g::clamp_cell(core::PeriodicBox::wrap_1d(pos(0, i), box.length_x) * shape.nx / box.length_x, shape.nx),
                  g::clamp_cell(core::PeriodicBox::wrap_1d(pos(1, i), box.length_y) * shape.ny / box.length_y, shape.ny),
                  g::clamp_cell(pos(2, i) * shape.nz / box.height, shape.nz)});
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  auto in_cell = [&](const std::array<int, 3>& c, std::size_t before, std::uint32_t i) {
    for (std::size_t m = before; m-- > 0;)
      if (at[m] == c) out.emplace_back(std::min(i, grains[m]), std::max(i, grains[m]));
  };
  for (std::size_t k = 0; k < grains.size(); ++k) {
    in_cell(at[k], k, grains[k]);
    for (const auto& o : g::kForwardStencil) {
      const int cz = at[k][2] + o[2];
      if (cz >= shape.nz) continue;
      in_cell({g::wrap_cell(at[k][0] + o[0], shape.nx), g::wrap_cell(at[k][1] + o[1], shape.ny), cz},
              grains.size(), grains[k]);
    }
  }
  return out;
}
}  // namespace

TEST(MoverGrid, VisitsInTheOrderOfThePlainStencilWalk) {
  // 3 cells across (every neighbour offset wraps at one edge or the other) and 10; grains
  // in the top layer (no layer above) and clamped from above it.
  for (const double cells_x : {3.5, 10.5}) {
    const core::PeriodicBox box{.length_x = cells_x * kCell, .length_y = 4.2 * kCell, .height = 8 * kCell};
    core::Rng rng(11);
    Eigen::Matrix3Xd pos(3, 200);
    for (Eigen::Index i = 0; i < pos.cols(); ++i)
      pos.col(i) << core::uniform(rng, 0, box.length_x), core::uniform(rng, 0, box.length_y),
          core::uniform(rng, -0.1, 1.2) * box.height;
    std::vector<std::uint32_t> grains;
    for (std::uint32_t i = 0; i < pos.cols(); ++i)
      if (core::uniform(rng, 0, 1) < 0.7) grains.push_back(i);
    std::reverse(grains.begin() + 20, grains.begin() + 60);  // binned out of index order too
    neighbor::MoverGrid grid;
    grid.configure(box, kCell);
    grid.bin(grains, pos, box);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> got;
    grid.for_each_pair([&](std::uint32_t i, std::uint32_t j) { got.emplace_back(i, j); });
    const auto want = stencil_walk_order(grains, pos, box);
    EXPECT_GT(want.size(), 100u) << "the test should exercise many pairs";
    EXPECT_EQ(got, want) << cells_x << " cells across";
  }
}

TEST(MoverGrid, RejectsANonPositiveCellSize) {
  neighbor::MoverGrid grid;
  EXPECT_THROW(grid.configure({.length_x = 1, .length_y = 1, .height = 1}, 0.0), std::invalid_argument);
}
