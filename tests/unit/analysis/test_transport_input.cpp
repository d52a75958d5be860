#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/saturation_fit.hpp"
#include "analysis/transport_input.hpp"

using namespace saltation;

namespace {
// A saturating transport series Q = Q_s (1 - exp(-t / tau)) with M = Q / V at constant V,
// whose first `zeros` rows have no grain above the bed (M = Q = 0).
std::filesystem::path write_csv(const std::string& name, int zeros) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream out(path);
  out << "# t, M, Q\nt,M,Q\n";
  for (int i = 0; i < 200; ++i) {
    const double t = 0.01 * i;
    const double q = i < zeros ? 0.0 : 0.02 * (1.0 - std::exp(-t / 0.3));
    out << t << "," << q / 2.0 << "," << q << "\n";
  }
  return path;
}
}  // namespace

TEST(FitInput, RowsWithoutMassAreDroppedAndCounted) {
  std::vector<analysis::TransportSeries> samples{analysis::read_transport_csv(write_csv("fit_zero_a.csv", 3)),
                                                 analysis::read_transport_csv(write_csv("fit_zero_b.csv", 5))};
  ASSERT_EQ(samples[0].time.size(), 200u);
  const auto dropped = analysis::drop_rows_without_mass(samples);
  // Row 0 of the series is Q = 0 by construction too: rows 0..4 go from both samples alike.
  EXPECT_EQ(dropped.count, 5u);
  EXPECT_DOUBLE_EQ(dropped.first_time, 0.0);
  EXPECT_DOUBLE_EQ(dropped.last_time, 0.04);
  for (const auto& s : samples) {
    EXPECT_EQ(s.time.size(), 195u);
    EXPECT_DOUBLE_EQ(s.time.front(), 0.05);
    for (double m : s.mass) EXPECT_GT(m, 0.0);
  }
  // What remains fits: V = Q/M is defined everywhere, and Q_s is the series' plateau.
  const auto fit = analysis::fit_saturation(analysis::average_samples(samples), {});
  EXPECT_NEAR(fit.saturated_flux.value, 0.02, 0.02 * 0.02);  // 2 %: the window ends before full saturation
}

TEST(FitInput, NothingIsDroppedWhenEveryRowHasMass) {
  auto s = analysis::read_transport_csv(write_csv("fit_zero_none.csv", 0));
  // Only row 0 (t = 0, Q = 0) has no mass.
  std::vector<analysis::TransportSeries> one{s};
  EXPECT_EQ(analysis::drop_rows_without_mass(one).count, 1u);
  std::vector<analysis::TransportSeries> again{one[0]};
  EXPECT_EQ(analysis::drop_rows_without_mass(again).count, 0u);
}
