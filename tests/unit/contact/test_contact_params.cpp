#include <gtest/gtest.h>

#include "contact/contact_law.hpp"
#include "contact/restitution.hpp"
#include "core/particle_state.hpp"

namespace {
using namespace saltation::contact;

TEST(ContactParams, DefaultsAreThePapersAndValid) {
  const ContactParams p;
  EXPECT_EQ(p.stiffness, 1.0);
  EXPECT_EQ(p.restitution, 0.65);
  EXPECT_EQ(p.wall_restitution, 0.5);
  EXPECT_EQ(p.dashpot_direction, DashpotDirection::FullVelocity);
  EXPECT_TRUE(p.validate().empty());
  EXPECT_TRUE(p.warnings().empty());
}

TEST(ContactParams, ValidateCollectsEveryProblem) {
  ContactParams p;
  p.stiffness = -1;
  p.wall_stiffness = 0;
  p.restitution = 1.5;
  p.wall_restitution = 0;
  p.constant_damping = -2;
  const auto problems = p.validate();
  ASSERT_EQ(problems.size(), 5u);
  EXPECT_NE(problems[0].find("stiffness = -1"), std::string::npos) << problems[0];
  EXPECT_NE(problems[2].find("(0, 1]"), std::string::npos) << problems[2];
  EXPECT_THROW((void)make_contact_law(p, 1e-6, 1e-8), std::invalid_argument);
}

TEST(ContactParams, NormalOnlyWarnsThatTheBedCanSlide) {
  ContactParams p;
  p.dashpot_direction = DashpotDirection::NormalOnly;
  ASSERT_EQ(p.warnings().size(), 1u);
  EXPECT_NE(p.warnings()[0].find("slide"), std::string::npos);
}

TEST(ContactLaw, EveryPairOfThePerPairSchemeGetsTheSameDampingRatio) {
  const double m = saltation::core::sphere_mass(200e-6, 2650.0);
  ContactParams p;
  p.calibration = Calibration::ClosedForm;
  const ContactLaw law = make_contact_law(p, 4e-6, m);
  for (double mij : {0.1 * m, 0.5 * m, 2.0 * m})
    EXPECT_NEAR(pair_damping(law, mij), damping_for_restitution_reduced_mass(1.0, mij, 0.65),
                1e-14 * pair_damping(law, mij));
  EXPECT_NEAR(wall_damping(law, m), damping_for_restitution_reduced_mass(1.0, m, 0.5), 1e-20);
}

TEST(ContactLaw, MassProportionalSchemeReproducesLammpsGammaN) {
  // params.lmp: gamma_n = 2|ln e| sqrt(kn/m_eff)/sqrt(pi^2 + ln^2 e) with m_eff = m_d/2
  // is 1.631e5 1/s for kn = 2000 N/m, e = 0.65; the wall's 1.829e5 1/s for e = 0.5.
  const double m = saltation::core::sphere_mass(200e-6, 2650.0);
  ContactParams p;
  p.stiffness = p.wall_stiffness = 2000.0;
  p.damping_scheme = DampingScheme::MassProportional;
  p.calibration = Calibration::ClosedForm;
  const ContactLaw law = make_contact_law(p, 2e-7, m);
  EXPECT_NEAR(law.pair_damping_coefficient, 1.631e5, 0.0005e5);
  EXPECT_NEAR(law.wall_damping_coefficient, 1.829e5, 0.0005e5);
}

TEST(ContactLaw, ConstantSchemeUsesTheGivenDampingForEveryPair) {
  ContactParams p;
  p.damping_scheme = DampingScheme::Constant;
  p.constant_damping = 3e-5;
  const ContactLaw law = make_contact_law(p, 4e-6, 1e-8);
  EXPECT_EQ(pair_damping(law, 1e-9), 3e-5);
  EXPECT_EQ(pair_damping(law, 1e-7), 3e-5);
}

}  // namespace
