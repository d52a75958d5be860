#include <gtest/gtest.h>

#include "config_file.hpp"

using saltation::app::parse_config;
using saltation::app::to_toml;

namespace {
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)parse_config(text, "test.toml", overrides);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ConfigFile, DefaultsRoundTripThroughTheirOwnText) {
  // The text recorded in every output must parse back to the same configuration.
  const auto defaults = parse_config("", "empty");
  const std::string text = to_toml(defaults, true);
  EXPECT_EQ(to_toml(parse_config(text, "defaults"), false), to_toml(defaults, false));
  EXPECT_NE(text.find("shear_velocity = 1.2"), std::string::npos);
  EXPECT_NE(text.find("stiffness = 1.0"), std::string::npos);
}

TEST(ConfigFile, ValuesAndOverridesAreRead) {
  const auto c = parse_config("[wind]\nshear_velocity = 0.8\ncoupling = \"time-relaxation\"\n", "t",
                              {"run.seed=7", "contact.dashpot_direction=\"normal-only\""});
  EXPECT_EQ(c.wind.shear_velocity, 0.8);
  EXPECT_EQ(c.wind.coupling, saltation::wind::Coupling::TimeRelaxation);
  EXPECT_EQ(c.run.seed, 7u);
  EXPECT_EQ(c.contact.dashpot_direction, saltation::contact::DashpotDirection::NormalOnly);
}

TEST(ConfigFile, EveryProblemIsListedAtOnceNamingTheKey) {
  const std::string e = error_of(
      "[wind]\nshear_velocty = 0.8\ncoupling = \"fast\"\n[contact]\nrestitution = 1.5\n"
      "stiffness = \"soft\"\n[time]\nsteps_per_collision = 5\n");
  EXPECT_NE(e.find("5 problems"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'wind.shear_velocity'"), std::string::npos) << e;
  EXPECT_NE(e.find("wind.coupling = \"fast\""), std::string::npos) << e;
  EXPECT_NE(e.find("contact.stiffness"), std::string::npos) << e;
  EXPECT_NE(e.find("restitution"), std::string::npos) << e;
  EXPECT_NE(e.find("time.steps_per_collision = 5"), std::string::npos) << e;
}

TEST(ConfigFile, SyntaxErrorsAndBadOverridesAreReported) {
  EXPECT_NE(error_of("[wind\nshear_velocity = 1").find("TOML syntax error"), std::string::npos);
  EXPECT_NE(error_of("", {"wind.shear_velocity"}).find("key=value"), std::string::npos);
  EXPECT_NE(error_of("", {"wind.nothing=1"}).find("unknown key 'wind.nothing'"), std::string::npos);
  EXPECT_NE(error_of("", {"run.seed=-3"}).find("must not be negative"), std::string::npos);
}
