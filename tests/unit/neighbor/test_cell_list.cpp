// Linked cells against brute force (style.md: Cabana's neighbour tests), on random and on
// adversarial configurations.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "brute_force.hpp"
#include "core/random.hpp"
#include "neighbor/cell_list.hpp"
#include "neighbor/grid_geometry.hpp"

namespace {
using saltation::core::ParticleState;
using saltation::core::PeriodicBox;
using saltation::core::Rng;
using saltation::core::uniform;
using saltation::neighbor::CellList;
using saltation::neighbor::PairList;
namespace nt = saltation::neighbor::testing;

constexpr double d = 200e-6;  // mean diameter [m]

ParticleState random_grains(std::size_t n, const PeriodicBox& box, Rng& rng, double zmin,
                            double zmax) {
  ParticleState s;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x(uniform(rng, 0.0, box.length_x), uniform(rng, 0.0, box.length_y),
                            uniform(rng, zmin, zmax));
    s.add_grain(x, uniform(rng, 0.7 * d, 1.3 * d), 2650.0);
  }
  return s;
}

// Runs the cell search and compares it with brute force; returns the number of pairs.
std::size_t expect_matches_brute_force(const ParticleState& s, const PeriodicBox& box, double skin,
                                       const std::string& what) {
  CellList cells;
  cells.build(s.position, box, 2.0 * s.radius.maxCoeff() + skin);
  PairList list;
  cells.find_pairs(s.position, s.radius, box, skin, list);
  bool well_formed = false;
  const nt::PairSet got = nt::as_set(list, well_formed);
  const nt::PairSet want = nt::brute_force_pairs(s, box, skin);
  EXPECT_TRUE(well_formed) << what << ": duplicate or unordered pairs";
  EXPECT_EQ(got, want) << what << ": " << got.size() << " pairs found, " << want.size()
                       << " expected";
  return want.size();
}

TEST(CellList, RandomDenseGrainsMatchBruteForce) {
  const std::uint64_t seed = 20150101;
  Rng rng(seed);
  const PeriodicBox box{.length_x = 50 * d, .length_y = 7.5 * d, .height = 400 * d};
  const ParticleState s = random_grains(1400, box, rng, 0.0, 5 * d);
  const std::size_t pairs = expect_matches_brute_force(s, box, 0.2 * d, "dense bed");
  EXPECT_GT(pairs, 1000u) << "seed " << seed << ": the test should exercise many pairs";
}

TEST(CellList, RandomDiluteGrainsAndLargeSkinMatchBruteForce) {
  Rng rng(99);
  const PeriodicBox box{.length_x = 50 * d, .length_y = 7.5 * d, .height = 400 * d};
  const ParticleState s = random_grains(600, box, rng, 0.0, 400 * d);
  expect_matches_brute_force(s, box, 3.0 * d, "dilute, skin 3 d");
}

TEST(CellList, GrainsExactlyOnCellFacesAndBoxEdges) {
  // Cell edge = box / n exactly; grains sit on every face, on the box edges x = 0 and
  // x just below L, and one per corner, so binning ties and periodic images all matter.
  // Diameters 0.999 d keep the cut-off off the lattice spacing (a distance tie would test
  // rounding, not binning) while the grid stays 6 x 3 x 4 with faces on the lattice.
  const double skin = 0.2 * d;
  const double cut = 2.0 * 0.5 * d + skin;
  const PeriodicBox box{.length_x = 6 * cut, .length_y = 3 * cut, .height = 4 * cut};
  ParticleState s;
  for (int ix = 0; ix <= 6; ++ix)
    for (int iy = 0; iy <= 3; ++iy)
      for (int iz = 0; iz <= 4; ++iz) {
        Eigen::Vector3d x(ix * cut, iy * cut, iz * cut);
        box.wrap(x);  // x = L lands on 0: a duplicate position, still a valid pair
        s.add_grain(x, 0.999 * d, 2650.0);
        s.add_grain(Eigen::Vector3d(std::nextafter(box.length_x, 0.0), x.y(), x.z()), 0.999 * d,
                    2650.0);
      }
  CellList cells;
  cells.build(s.position, box, 2.0 * s.radius.maxCoeff() + skin);
  ASSERT_EQ(cells.cell_counts(), (std::array<int, 3>{6, 3, 4}));
  expect_matches_brute_force(s, box, skin, "grains on cell faces");
}

TEST(CellList, BoxBarelyLargerThanOneCell) {
  // One cell in x and y (box 1.05 cut-offs): -1, 0, +1 are the same cell, and the minimum
  // image picks one of two images of each pair.
  Rng rng(5);
  const double skin = 0.2 * d;
  const double cut = 1.3 * d + skin;
  for (double factor : {1.05, 1.95, 2.05, 3.01}) {
    const PeriodicBox box{.length_x = factor * cut, .length_y = factor * cut, .height = 10 * cut};
    const ParticleState s = random_grains(60, box, rng, 0.0, 10 * cut);
    CellList cells;
    cells.build(s.position, box, cut);
    EXPECT_EQ(cells.cell_counts()[0], static_cast<int>(factor));
    expect_matches_brute_force(s, box, skin, "box of " + std::to_string(factor) + " cells");
  }
}

TEST(CellList, PairsAcrossThePeriodicBoundaries) {
  const PeriodicBox box{.length_x = 20 * d, .length_y = 5 * d, .height = 20 * d};
  ParticleState s;
  s.add_grain({0.1 * d, 2.5 * d, 5 * d}, d, 2650.0);                     // 0
  s.add_grain({box.length_x - 0.2 * d, 2.5 * d, 5 * d}, d, 2650.0);      // 1: image in x
  s.add_grain({10 * d, 0.05 * d, 5 * d}, d, 2650.0);                     // 2
  s.add_grain({10 * d, box.length_y - 0.3 * d, 5.2 * d}, d, 2650.0);     // 3: image in y
  s.add_grain({0.0, 0.0, 10 * d}, d, 2650.0);                            // 4
  s.add_grain({box.length_x - 0.3 * d, box.length_y - 0.3 * d, 10 * d}, d, 2650.0);  // 5: corner
  s.add_grain({10 * d, 2.5 * d, 0.05 * d}, d, 2650.0);                   // 6: near the wall,
  s.add_grain({10 * d, 2.5 * d, 19.9 * d}, d, 2650.0);                   // 7: z is not periodic
  const std::size_t n = expect_matches_brute_force(s, box, 0.2 * d, "periodic images");
  EXPECT_EQ(n, 3u);
}

TEST(CellList, GrainsAboveTheTopAndBelowTheWallAreClampedNotLost) {
  Rng rng(17);
  const PeriodicBox box{.length_x = 30 * d, .length_y = 7.5 * d, .height = 20 * d};
  ParticleState s = random_grains(300, box, rng, -0.6 * d, 40 * d);  // half of them above H
  s.add_grain({1 * d, 1 * d, std::numeric_limits<double>::max()}, d, 2650.0);
  expect_matches_brute_force(s, box, 0.5 * d, "grains outside 0 <= z <= H");
}

// find_pairs adds each neighbour cell's periodic shift where the grid is at least
// kShiftCells across; that must be the image minimum_image_1d picks for every pair, in the
// same order with the same work, or rebuilds and force sums would change.
void expect_shifts_match_minimum_image(const ParticleState& s, const PeriodicBox& box, double skin,
                                       const std::string& what) {
  CellList cells;
  cells.build(s.position, box, 2.0 * s.radius.maxCoeff() + skin);
  ASSERT_GE(cells.cell_counts()[0], CellList::kShiftCells) << what;
  ASSERT_GE(cells.cell_counts()[1], CellList::kShiftCells) << what;
  PairList shifted, chosen;
  const std::size_t shifted_work = cells.find_pairs(s.position, s.radius, box, skin, shifted);
  const std::size_t chosen_work = cells.find_pairs_minimum_image(s.position, s.radius, box, skin, chosen);
  EXPECT_EQ(shifted.first, chosen.first) << what;
  EXPECT_EQ(shifted.second, chosen.second) << what;
  EXPECT_EQ(shifted_work, chosen_work) << what;
  expect_matches_brute_force(s, box, skin, what);
}

TEST(CellList, ShiftedImagesAreTheMinimumImagesInTheSameOrder) {
  Rng rng(41);
  const double skin = 0.2 * d;
  // The default box's footprint (34 x 5 cells), a dense bed and grains up to 60 d.
  const PeriodicBox paper{.length_x = 50 * d, .length_y = 7.5 * d, .height = 400 * d};
  ParticleState bed = random_grains(1400, paper, rng, 0.0, 5 * d);
  const ParticleState aloft = random_grains(200, paper, rng, 5 * d, 60 * d);
  for (std::size_t i = 0; i < aloft.size(); ++i) bed.add_grain(aloft.position.col(i), aloft.radius[i], 2650.0);
  expect_shifts_match_minimum_image(bed, paper, skin, "paper box");
  // Exactly kShiftCells cells across, grains crowded at the periodic edges x, y = 0 and
  // just below L, where every pair of the edge cells is across the boundary.
  const double cut = 2.0 * 0.65 * d + skin;
  const PeriodicBox tight{.length_x = (CellList::kShiftCells + 0.01) * cut, .length_y = (CellList::kShiftCells + 0.01) * cut,
                          .height = 6 * cut};
  ParticleState edges;
  for (int k = 0; k < 300; ++k) {
    auto edge = [&](double length) {
      const double u = uniform(rng, 0.0, 0.6 * cut);
      return k % 2 == 0 ? u : std::nextafter(length - u, 0.0);
    };
    const Eigen::Vector3d x(k % 3 == 0 ? uniform(rng, 0.0, tight.length_x) : edge(tight.length_x),
                            k % 5 == 0 ? uniform(rng, 0.0, tight.length_y) : edge(tight.length_y),
                            uniform(rng, 0.0, 6 * cut));
    edges.add_grain(x, uniform(rng, 0.7 * d, 1.3 * d), 2650.0);
  }
  edges.add_grain(Eigen::Vector3d(0.0, 0.0, cut), 1.3 * d, 2650.0);
  edges.add_grain(Eigen::Vector3d(std::nextafter(tight.length_x, 0.0), std::nextafter(tight.length_y, 0.0), cut),
                  1.3 * d, 2650.0);
  expect_shifts_match_minimum_image(edges, tight, skin, "5 x 5 cells, grains at the edges");
}

TEST(CellList, RejectsBadCellSize) {
  CellList cells;
  const PeriodicBox box{.length_x = 1, .length_y = 1, .height = 1};
  EXPECT_THROW(cells.build(Eigen::Matrix3Xd(3, 0), box, 0.0), std::invalid_argument);
  EXPECT_THROW(cells.build(Eigen::Matrix3Xd(3, 0), PeriodicBox{}, 0.1), std::invalid_argument);
}

}  // namespace

TEST(CellList, ForEachNearVisitsEveryGrainWithinACellAndNoneHighAbove) {
  // The contract MoverAwareVerletList relies on: every grain whose binned position is
  // closer to the point than the cell size is visited, wherever the point is (inside the
  // bed, just above its top, above the box); a point a full cell above the highest grain
  // visits nothing.
  Rng rng(31);
  const PeriodicBox box{.length_x = 9 * d, .length_y = 4.5 * d, .height = 60 * d};
  const ParticleState s = random_grains(120, box, rng, 0.5 * d, 4 * d);
  const double cell = 1.5 * d;
  CellList cells;
  cells.build(s.position, box, cell);
  const double top = s.position.row(2).maxCoeff();
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d p(uniform(rng, -box.length_x, 2 * box.length_x), uniform(rng, 0.0, box.length_y),
                            k % 4 == 0 ? uniform(rng, top, top + 1.2 * cell) : uniform(rng, -d, 70 * d));
    std::vector<int> visits(s.size(), 0);
    cells.for_each_near(p, box, [&](std::uint32_t j) { ++visits[j]; });
    for (std::uint32_t j = 0; j < s.size(); ++j) {
      EXPECT_LE(visits[j], 1) << "grain " << j << " visited twice";
      if (box.minimum_image(p - s.position.col(j)).norm() < cell) {
        EXPECT_EQ(visits[j], 1) << "missed grain " << j;
      }
    }
    if (p.z() - top >= cell) {
      EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), 0) << "z = " << p.z() / d << " d";
    }
  }
}

TEST(CellList, ForEachNearVisitsInTheOrderOfAPerCellWalk) {
  // The movers' contacts enter the force loop in visit order, so the bits of a run depend
  // on it. Reference: the layers below, at and above p's, rows dy = -1, 0, 1, cells
  // dx = -1, 0, 1 (the distinct ones in a narrow box), each cell's grains by index.
  namespace g = saltation::neighbor::grid;
  for (const double cells_x : {1.5, 2.5, 3.5, 9.5}) {
    const PeriodicBox box{.length_x = cells_x * 1.5 * d, .length_y = 4.5 * d, .height = 60 * d};
    Rng rng(41);
    const ParticleState s = random_grains(250, box, rng, 0.0, 8 * d);
    CellList cells;
    cells.build(s.position, box, 1.5 * d);
    const auto shape = g::shape_for(box.length_x, box.length_y, box.height, 1.5 * d);
    const int layers = cells.cell_counts()[2];
    auto cell_of = [&](const Eigen::Vector3d& p) {
      return std::array<int, 3>{
          g::clamp_cell(PeriodicBox::wrap_1d(p.x(), box.length_x) * shape.nx / box.length_x, shape.nx),
          g::clamp_cell(PeriodicBox::wrap_1d(p.y(), box.length_y) * shape.ny / box.length_y, shape.ny),
          g::clamp_cell(p.z() * shape.nz / box.height, layers)};
    };
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d p(uniform(rng, -box.length_x, 2 * box.length_x), uniform(rng, 0.0, box.length_y),
                              uniform(rng, -d, 8 * d));
      const auto c = cell_of(p);
      std::vector<std::uint32_t> want, got;
      for (int dz = -1; dz <= 1; ++dz)
        for (const int dy : g::unique_offsets(shape.ny))
          for (const int dx : g::unique_offsets(shape.nx)) {
            const std::array<int, 3> n{g::wrap_cell(c[0] + dx, shape.nx), g::wrap_cell(c[1] + dy, shape.ny), c[2] + dz};
            for (std::uint32_t j = 0; j < s.size(); ++j)
              if (cell_of(s.position.col(j)) == n) want.push_back(j);
          }
      cells.for_each_near(p, box, [&](std::uint32_t j) { got.push_back(j); });
      EXPECT_EQ(got, want) << cells_x << " cells across, point " << k;
    }
  }
}

TEST(CellList, ForEachNearSkippingVisitsTheOtherLayersAndCountsTheSkippedGrains) {
  // MoverAwareVerletList skips layers that hold only movers and counts their grains as query
  // work; its rebuilds (and so the pair order) stay as they were only if `skipped` is exactly
  // what visiting them would have counted.
  Rng rng(37);
  const PeriodicBox box{.length_x = 9 * d, .length_y = 4.5 * d, .height = 60 * d};
  const ParticleState s = random_grains(300, box, rng, 0.5 * d, 12 * d);
  CellList cells;
  cells.build(s.position, box, 1.5 * d);
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d p(uniform(rng, 0.0, box.length_x), uniform(rng, 0.0, box.length_y),
                            uniform(rng, 0.0, 14 * d));
    const int skip_parity = k % 2;
    const auto skip = [&](int layer) { return layer % 2 == skip_parity; };
    std::vector<std::uint32_t> all, kept;
    cells.for_each_near(p, box, [&](std::uint32_t j) { all.push_back(j); });
    std::uint64_t skipped = 0;
    cells.for_each_near_skipping(p, box, skip, skipped, [&](std::uint32_t j) { kept.push_back(j); });
    std::vector<std::uint32_t> expected;
    for (const std::uint32_t j : all)
      if (!skip(cells.layer_of(j))) expected.push_back(j);
    EXPECT_EQ(kept, expected);  // the same grains in the same order
    EXPECT_EQ(skipped + kept.size(), all.size());
  }
  std::vector<std::uint32_t> per_layer(cells.layer_counts().size(), 0);
  for (std::uint32_t j = 0; j < s.size(); ++j) ++per_layer[static_cast<std::size_t>(cells.layer_of(j))];
  EXPECT_EQ(per_layer, cells.layer_counts());
}
