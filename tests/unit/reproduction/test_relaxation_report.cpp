// The relaxation report (issue 12 §5) on synthetic ensembles whose answer is known:
// M = M_s (1 − e^{−λ_M t}) from below, V = V_s (1 + e^{−λ_V t}/2) from above, Q = M V.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/random.hpp"
#include "reproduction/relaxation_report.hpp"

using namespace saltation;
using nlohmann::json;

namespace {

std::vector<analysis::TransportSeries> ensemble(double lambda_m, double lambda_v, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<analysis::TransportSeries> out(10);
  for (auto& s : out)
    for (int i = 0; i * 0.005 <= 2.0 + 1e-12; ++i) {
      const double t = i * 0.005;
      const double m = 0.1 * (1.0 - std::exp(-lambda_m * t));
      const double v = 2.0 * (1.0 + 0.5 * std::exp(-lambda_v * t));
      s.time.push_back(t);
      // 3 % white noise per point and sample on the measured M and Q.
      s.mass.push_back(m * (1.0 + 0.03 * core::standard_normal(rng)));
      s.flux.push_back(m * v * (1.0 + 0.03 * core::standard_normal(rng)));
    }
  return out;
}

analysis::BootstrapOptions bootstrap() {
  analysis::BootstrapOptions b;
  b.replicates = 100;  // a fast test; the reproduction uses 1000
  return b;
}

}  // namespace

TEST(RelaxationReport, NamesTheSlowerQuantityAndTheApproachFromAbove) {
  const json r = reproduction::analyse_relaxation(ensemble(5.0, 12.0, 21), bootstrap());
  EXPECT_EQ(r["samples"], 10);
  EXPECT_EQ(r["slower_rate"], "M");
  EXPECT_EQ(r["later_within_band"], "M");  // ln 10 / 5 = 0.46 s against ln 5 / 12 = 0.13 s
  EXPECT_EQ(r["M"]["from"], "below");
  EXPECT_EQ(r["V"]["from"], "above");
  for (const auto& [q, lambda] : {std::pair{"M", 5.0}, std::pair{"V", 12.0}}) {
    const json& rate = r[q]["rate"];
    EXPECT_EQ(rate["status"], "ok") << q;
    EXPECT_LT(rate["bootstrap_low"].get<double>(), lambda) << q;
    EXPECT_GT(rate["bootstrap_high"].get<double>(), lambda) << q;
    // The fit's own interval, named apart from the bootstrap's (fits.json format 2).
    EXPECT_LE(rate["fit_ci_low"].get<double>(), rate["value"].get<double>()) << q;
    EXPECT_GE(rate["fit_ci_high"].get<double>(), rate["value"].get<double>()) << q;
    for (const json& interval : {rate, r[q]["entry_time"]})
      for (const char* old : {"low", "high", "median", "ci_low", "ci_high"})
        EXPECT_FALSE(interval.contains(old)) << q << ": format 1 name " << old;
  }
  EXPECT_NEAR(r["M"]["entry_time"]["value"].get<double>(), std::log(10.0) / 5.0, 0.05);
  EXPECT_NEAR(r["V"]["entry_time"]["value"].get<double>(), std::log(5.0) / 12.0, 0.05);
  // The other way round: V relaxing at 2 1/s is the slower (and later: ln 5 / 2 = 0.8 s).
  const json slow_v = reproduction::analyse_relaxation(ensemble(12.0, 2.0, 22), bootstrap());
  EXPECT_EQ(slow_v["slower_rate"], "V");
  EXPECT_EQ(slow_v["later_within_band"], "V");
}

TEST(RelaxationReport, EqualRatesAreUnresolvedAndTheTableHasARowPerShearVelocity) {
  // M and V at the same rate: neither is called slower.
  const json same = reproduction::analyse_relaxation(ensemble(6.0, 6.0, 4), bootstrap());
  EXPECT_EQ(same["slower_rate"], "unresolved");
  const json known = reproduction::analyse_relaxation(ensemble(5.0, 12.0, 21), bootstrap());
  json fits{{"tables", json::array({json{{"selection", "solid_fraction"},
                                          {"points", json::array({json{{"shear_velocity", 0.8}, {"relaxation", same}},
                                                                  json{{"shear_velocity", 1.2}, {"relaxation", known}}})}}})}};
  std::ostringstream md;
  reproduction::write_relaxation_markdown(md, fits);
  const std::string text = md.str();
  EXPECT_NE(text.find("### \"Above the bed\" = solid_fraction"), std::string::npos) << text;
  const auto row12 = text.find("| 1.20 |");
  ASSERT_NE(row12, std::string::npos) << text;
  const std::string line = text.substr(row12, text.find('\n', row12) - row12);
  EXPECT_NE(line.find("↓"), std::string::npos) << line;  // V from above
  EXPECT_NE(line.find("| M | M |"), std::string::npos) << line;
  ASSERT_NE(text.find("| 0.80 |"), std::string::npos) << text;
  // The same numbers survive fits.json: NaN becomes null and is printed as –.
  const json reread = json::parse(fits.dump());
  std::ostringstream md2;
  reproduction::write_relaxation_markdown(md2, reread);
  EXPECT_EQ(md2.str(), text);
}
