// What a study must be before anything runs (issue 27): every bad input refused, naming it.
#include <gtest/gtest.h>

#include "study/study_spec.hpp"

namespace saltation::study {
namespace {

Variation variation(const std::string& name, const std::string& toml, std::size_t points) {
  Variation v;
  v.name = name;
  v.reason = name == kBaseVariation ? "" : "because";
  v.configs.resize(points);
  v.config_tomls.assign(points, toml);
  return v;
}

StudySpec good() {
  StudySpec s;
  s.name = "t";
  s.shear_velocities = {0.5, 1.2};
  s.samples = 2;
  s.end_time = 0.1;
  s.variations = {variation(kBaseVariation, "a = 1", 2), variation("other", "a = 2", 2)};
  return s;
}

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

TEST(StudySpec, AGoodStudyHasNoProblems) { EXPECT_TRUE(validate(good()).empty()); }

TEST(StudySpec, EveryBadInputIsNamed) {
  struct Case {
    const char* what;
    void (*spoil)(StudySpec&);
    const char* named;
  };
  const Case cases[] = {
      {"no u*", [](StudySpec& s) { s.shear_velocities.clear(); for (auto& v : s.variations) v.configs.clear(), v.config_tomls.clear(); }, "shear_velocities is empty"},
      {"u* not positive", [](StudySpec& s) { s.shear_velocities[0] = 0.0; }, "must be > 0"},
      {"u* not increasing", [](StudySpec& s) { s.shear_velocities = {1.2, 0.5}; }, "must increase"},
      {"one sample", [](StudySpec& s) { s.samples = 1; }, "study.samples = 1"},
      {"no end time", [](StudySpec& s) { s.end_time = 0.0; }, "study.end_time"},
      {"base not first", [](StudySpec& s) { std::swap(s.variations[0], s.variations[1]); }, "must be the base"},
      {"name twice", [](StudySpec& s) { s.variations.push_back(s.variations[1]); s.variations[2].config_tomls.assign(2, "a = 3"); }, "used twice"},
      {"bad name", [](StudySpec& s) { s.variations[1].name = ".hidden"; }, "only a-z"},
      {"no reason", [](StudySpec& s) { s.variations[1].reason.clear(); }, "reason is empty"},
      {"equal to base", [](StudySpec& s) { s.variations[1].config_tomls = s.variations[0].config_tomls; }, "equals the base"},
      {"sizes", [](StudySpec& s) { s.variations[1].configs.pop_back(); }, "1 configurations for 2 u*"},
  };
  for (const auto& c : cases) {
    StudySpec s = good();
    c.spoil(s);
    const auto problems = validate(s);
    EXPECT_TRUE(mentions(problems, c.named)) << c.what << ": expected a problem naming '" << c.named << "'";
    EXPECT_THROW(require_valid(s), std::invalid_argument) << c.what;
  }
}

TEST(StudySpec, EveryVariationLaunchesTheBaseSamples) {
  // Sample k at the i-th u* has the same run.sample (so the same launch stream) in every
  // variation: the pairing the analysis relies on.
  const StudySpec s = good();
  const auto a = variation_plan(s, "f", 0), b = variation_plan(s, "f", 1);
  const auto provenance = [](const sim::SimulationConfig&) { return sim::Provenance{}; };
  const auto ja = ensemble::sweep_jobs(a, provenance), jb = ensemble::sweep_jobs(b, provenance);
  ASSERT_EQ(ja.size(), 4u);
  ASSERT_EQ(ja.size(), jb.size());
  for (std::size_t k = 0; k < ja.size(); ++k) {
    EXPECT_EQ(ja[k].config.run.sample, jb[k].config.run.sample);
    EXPECT_NE(ja[k].output, jb[k].output);
  }
  EXPECT_EQ(a.folder, std::filesystem::path("f") / "variations" / "base");
  EXPECT_EQ(ja[1].config.run.sample, ensemble::kSamplesPerShearVelocityStride);  // the second u*'s first sample
}

}  // namespace
}  // namespace saltation::study
