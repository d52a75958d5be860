// The force loops: the law's values, Newton's third law, the dashpot's power, minimum
// images, the wall, the overlap diagnostics, and the bit-identity of the vectorised pair
// kernel variants with a plain scalar loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "contact/contact_law.hpp"
#include "contact/pair_kernel.hpp"
#include "core/random.hpp"

namespace {
using namespace saltation::contact;
using saltation::core::ParticleState;
using saltation::core::PeriodicBox;
using saltation::core::Rng;
using saltation::core::uniform;
using saltation::neighbor::PairList;

constexpr double d = 200e-6;  // [m]
// Forces are sums of a few products of O(1e-5 N) terms: relative rounding ~1e-15.
constexpr double kRounding = 1e-13;
const PeriodicBox box{.length_x = 20 * d, .length_y = 5 * d, .height = 100 * d};

ContactLaw law_with(DashpotDirection dir, AttractiveForce att, DampingScheme scheme) {
  ContactParams p;
  p.dashpot_direction = dir;
  p.attractive_force = att;
  p.damping_scheme = scheme;
  p.calibration = Calibration::ClosedForm;
  return make_contact_law(p, 4e-6, saltation::core::sphere_mass(d, 2650.0));
}

PairList all_pairs(std::size_t n) {
  PairList l;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      l.first.push_back(i);
      l.second.push_back(j);
    }
  return l;
}

ParticleState random_pile(Rng& rng, std::size_t n) {
  ParticleState s;
  for (std::size_t i = 0; i < n; ++i) {
    s.add_grain({uniform(rng, 0, box.length_x), uniform(rng, 0, box.length_y), uniform(rng, 0, 3 * d)},
                uniform(rng, 0.7 * d, 1.3 * d), 2650.0);
    s.velocity.col(static_cast<Eigen::Index>(i)) =
        Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  }
  return s;
}

TEST(ContactForces, PairForceIsSpringPlusDashpotOnTheRelativeVelocity) {
  ParticleState s;
  s.add_grain({5 * d, 2 * d, 10 * d}, d, 2650.0);
  s.add_grain({5.6 * d, 2.3 * d, 10.4 * d}, 1.2 * d, 2650.0);
  s.velocity.col(0) = Eigen::Vector3d(0.3, -0.1, 0.2);
  s.velocity.col(1) = Eigen::Vector3d(-0.2, 0.4, 0.1);
  const Eigen::Vector3d sep = s.position.col(0) - s.position.col(1);
  const Eigen::Vector3d n = sep.normalized();
  const double delta = 1.1 * d - sep.norm();
  ASSERT_GT(delta, 0.0);
  const Eigen::Vector3d v = s.velocity.col(0) - s.velocity.col(1);
  const double mij = s.mass[0] * s.mass[1] / (s.mass[0] + s.mass[1]);
  for (auto dir : {DashpotDirection::FullVelocity, DashpotDirection::NormalOnly}) {
    const ContactLaw law = law_with(dir, AttractiveForce::Kept, DampingScheme::PerPairRestitution);
    const double g = pair_damping(law, mij);
    const Eigen::Vector3d want = dir == DashpotDirection::FullVelocity
                                     ? Eigen::Vector3d(law.stiffness * delta * n - g * v)
                                     : Eigen::Vector3d((law.stiffness * delta - g * v.dot(n)) * n);
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 2);
    ContactStats stats;
    accumulate_contact_forces(s, s.velocity, all_pairs(2), box, law, f, stats);
    EXPECT_LT((f.col(0) - want).norm(), kRounding * want.norm()) << to_string(dir);
    EXPECT_EQ(f.col(1), -f.col(0));
    EXPECT_EQ(stats.contacts, 1u);
    EXPECT_NEAR(stats.max_overlap_ratio, delta / d, 1e-12);
  }
}

TEST(ContactForces, ClippingRemovesOnlyTheAttractiveNormalForce) {
  ParticleState s;
  s.add_grain({5 * d, 2 * d, 10 * d}, d, 2650.0);
  s.add_grain({5.99 * d, 2 * d, 10 * d}, d, 2650.0);  // tiny overlap
  s.velocity.col(0) = Eigen::Vector3d(-1.0, 0.5, 0.0);  // separating fast, sliding in y
  const double mij = 0.5 * s.mass[0];
  for (auto att : {AttractiveForce::Kept, AttractiveForce::Clipped}) {
    const ContactLaw law = law_with(DashpotDirection::FullVelocity, att, DampingScheme::PerPairRestitution);
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 2);
    ContactStats stats;
    accumulate_contact_forces(s, s.velocity, all_pairs(2), box, law, f, stats);
    const double g = pair_damping(law, mij);
    const double fn = law.stiffness * 0.01 * d - g * 1.0;  // n = -e_x, v.n = +1 m/s
    ASSERT_LT(fn, 0.0);
    EXPECT_NEAR(f(0, 0), att == AttractiveForce::Kept ? -fn : 0.0, kRounding * std::abs(fn));
    EXPECT_NEAR(f(1, 0), -g * 0.5, kRounding * g);  // tangential drag is not clipped
  }
}

TEST(ContactForces, NewtonsThirdLawOnARandomPile) {
  const std::uint64_t seed = 42;
  Rng rng(seed);
  const ParticleState s = random_pile(rng, 150);
  const PairList pairs = all_pairs(s.size());
  for (auto scheme : {DampingScheme::PerPairRestitution, DampingScheme::MassProportional, DampingScheme::Constant})
    for (auto dir : {DashpotDirection::FullVelocity, DashpotDirection::NormalOnly})
      for (auto att : {AttractiveForce::Kept, AttractiveForce::Clipped}) {
        const ContactLaw law = law_with(dir, att, scheme);
        Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(s.size()));
        ContactStats stats;
        accumulate_contact_forces(s, s.velocity, pairs, box, law, f, stats);
        ASSERT_GT(stats.contacts, 100u) << "seed " << seed;
        const double scale = f.colwise().norm().sum();
        EXPECT_LT(f.rowwise().sum().norm(), kRounding * scale) << "seed " << seed;
      }
}

TEST(ContactForces, DashpotNeverAddsEnergy) {
  // Power of the dashpot alone (law minus the same law undamped) is -sum gamma |v_ij|^2
  // (or v_n^2) over contacts: never positive, for every option.
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const ParticleState s = random_pile(rng, 80);
    const PairList pairs = all_pairs(s.size());
    for (auto dir : {DashpotDirection::FullVelocity, DashpotDirection::NormalOnly})
      for (auto att : {AttractiveForce::Kept, AttractiveForce::Clipped}) {
        const ContactLaw law = law_with(dir, att, DampingScheme::PerPairRestitution);
        ContactLaw undamped = law;
        undamped.pair_damping_coefficient = 0.0;
        undamped.wall_damping_coefficient = 0.0;
        const auto n = static_cast<Eigen::Index>(s.size());
        Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, n), f0 = Eigen::Matrix3Xd::Zero(3, n);
        ContactStats stats;
        accumulate_contact_forces(s, s.velocity, pairs, box, law, f, stats);
        accumulate_wall_forces(s, s.velocity, box, law, f, stats);
        accumulate_contact_forces(s, s.velocity, pairs, box, undamped, f0, stats);
        accumulate_wall_forces(s, s.velocity, box, undamped, f0, stats);
        const double power = (f - f0).cwiseProduct(s.velocity).sum();
        // Clipping only ever removes an attractive dashpot part, which cannot make the
        // power positive either: the clipped force lies between the spring and the full law.
        EXPECT_LE(power, 0.0) << "trial " << trial << " " << to_string(dir) << " " << to_string(att);
      }
  }
}

TEST(ContactForces, PairAcrossThePeriodicBoundaryActsLikeTheInteriorPair) {
  const ContactLaw law = law_with(DashpotDirection::FullVelocity, AttractiveForce::Kept,
                                  DampingScheme::PerPairRestitution);
  auto force_on_first = [&](double x0, double x1) {
    ParticleState s;
    s.add_grain({x0, 2 * d, 10 * d}, d, 2650.0);
    s.add_grain({x1, 2.2 * d, 10.1 * d}, d, 2650.0);
    s.velocity.col(0) = Eigen::Vector3d(0.1, 0.2, -0.3);
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 2);
    ContactStats stats;
    accumulate_contact_forces(s, s.velocity, all_pairs(2), box, law, f, stats);
    return Eigen::Vector3d(f.col(0));
  };
  const Eigen::Vector3d inside = force_on_first(10.1 * d, 9.3 * d);
  const Eigen::Vector3d across = force_on_first(0.1 * d, box.length_x - 0.7 * d);
  ASSERT_GT(inside.norm(), 0.0);
  EXPECT_LT((inside - across).norm(), 1e-9 * inside.norm());  // positions differ by rounding
}

TEST(ContactForces, WallPushesUpAndDampsTheFullVelocity) {
  ParticleState s;
  s.add_grain({3 * d, 2 * d, 0.4 * d}, d, 2650.0);   // overlaps the wall by 0.1 d
  s.add_grain({6 * d, 2 * d, 0.6 * d}, d, 2650.0);   // clear of it
  s.velocity.col(0) = Eigen::Vector3d(0.5, -0.2, -0.1);
  for (auto dir : {DashpotDirection::FullVelocity, DashpotDirection::NormalOnly}) {
    const ContactLaw law = law_with(dir, AttractiveForce::Kept, DampingScheme::PerPairRestitution);
    const double g = wall_damping(law, s.mass[0]);
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 2);
    ContactStats stats;
    accumulate_wall_forces(s, s.velocity, box, law, f, stats);
    const double tangential = dir == DashpotDirection::FullVelocity ? 1.0 : 0.0;
    EXPECT_NEAR(f(2, 0), law.wall_stiffness * 0.1 * d + g * 0.1, kRounding * 1e-4);
    EXPECT_NEAR(f(0, 0), -tangential * g * 0.5, kRounding * 1e-4);
    EXPECT_NEAR(f(1, 0), tangential * g * 0.2, kRounding * 1e-4);
    EXPECT_EQ(f.col(1).norm(), 0.0);
    EXPECT_EQ(stats.wall_contacts, 1u);
    EXPECT_NEAR(stats.max_overlap_ratio, 0.1, 1e-12);
  }
}

TEST(ContactForces, CountsOverlapsDeeperThanTheSmallerDiameter) {
  const ContactLaw law = law_with(DashpotDirection::FullVelocity, AttractiveForce::Kept,
                                  DampingScheme::PerPairRestitution);
  ParticleState s;
  s.add_grain({5 * d, 2 * d, 10 * d}, 1.2 * d, 2650.0);
  s.add_grain({5.05 * d, 2 * d, 10 * d}, 0.8 * d, 2650.0);  // delta = 0.95 d > 0.8 d
  s.add_grain({9 * d, 2 * d, 10 * d}, d, 2650.0);
  s.add_grain({9.5 * d, 2 * d, 10 * d}, d, 2650.0);         // delta = 0.5 d
  s.add_grain({15 * d, 2 * d, -0.6 * d}, d, 2650.0);        // wall: delta = 1.1 d > d
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, 5);
  ContactStats stats;
  accumulate_contact_forces(s, s.velocity, all_pairs(5), box, law, f, stats);
  EXPECT_EQ(stats.deep_overlaps, 1u);
  EXPECT_NEAR(stats.max_overlap_ratio, 0.95 / 0.8, 1e-9);
  accumulate_wall_forces(s, s.velocity, box, law, f, stats);
  EXPECT_EQ(stats.deep_overlaps, 2u);
  EXPECT_NEAR(stats.max_overlap_ratio, 0.95 / 0.8, 1e-9);
}

// ---- Every pair kernel variant gives the bits of the plain scalar loop ----

using saltation::contact::detail::PairKernel;

// The pair law one pair at a time, in list order, with the expressions of
// accumulate_contact_forces (contact_law.hpp gives the law; the bits also depend on how
// it is written: one division for 1/r and 1/(m_i + m_j), so m_ij = m_i m_j (q r)).
void reference_pair_forces(const ParticleState& s, const PairList& pairs, const ContactLaw& law,
                           Eigen::Matrix3Xd& f, ContactStats& stats, std::size_t& attractive) {
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const Eigen::Index i = pairs.first[p], j = pairs.second[p];
    const double dx = PeriodicBox::minimum_image_1d(s.position(0, i) - s.position(0, j), box.length_x);
    const double dy = PeriodicBox::minimum_image_1d(s.position(1, i) - s.position(1, j), box.length_y);
    const double dz = s.position(2, i) - s.position(2, j);
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double rsum = s.radius[i] + s.radius[j];
    if (r2 == 0.0) ++stats.coincident_pairs;
    if (!(r2 < rsum * rsum && r2 > 0.0)) continue;
    ++stats.contacts;
    const double r = std::sqrt(r2);
    const double mi = s.mass[i], mj = s.mass[j], msum = mi + mj;
    const double q = 1.0 / (r * msum);
    const double inv_r = q * msum;
    const double nx = dx * inv_r, ny = dy * inv_r, nz = dz * inv_r;
    const double delta = s.radius[i] + s.radius[j] - r;
    const double gamma = pair_damping(law, mi * mj * (q * r));
    const Eigen::Vector3d v = s.velocity.col(i) - s.velocity.col(j);
    const double vn = v.x() * nx + v.y() * ny + v.z() * nz;
    double fn = law.stiffness * delta - gamma * vn;
    if (fn < 0.0) ++attractive;
    if (law.attractive_force == AttractiveForce::Clipped) fn = std::max(fn, 0.0);
    Eigen::Vector3d fi(fn * nx, fn * ny, fn * nz);
    if (law.dashpot_direction == DashpotDirection::FullVelocity) {
      const double a = fn + gamma * vn;
      fi = Eigen::Vector3d(a * nx - gamma * v.x(), a * ny - gamma * v.y(), a * nz - gamma * v.z());
    }
    for (int c = 0; c < 3; ++c) {
      f(c, i) += fi[c];
      f(c, j) -= fi[c];
    }
    const double dmin = 2.0 * std::min(s.radius[i], s.radius[j]);
    if (delta > stats.max_overlap_ratio * dmin)
      stats.max_overlap_ratio = std::max(stats.max_overlap_ratio, delta / dmin);
    if (delta > dmin) ++stats.deep_overlaps;
  }
}

// 300 grains of mixed sizes and densities at about half the packing fraction of a
// random close packing, so most grains overlap several others (some deeper than the
// smaller diameter) and many pairs meet across the periodic sides; two grains coincide and
// two more sit almost on top of others.
ParticleState dense_mixed_packing(Rng& rng) {
  ParticleState s;
  for (int g = 0; g < 300; ++g) {
    const Eigen::Vector3d at(uniform(rng, 0, box.length_x), uniform(rng, 0, box.length_y),
                             uniform(rng, 0, 3 * d));
    s.add_grain(at, uniform(rng, 0.6 * d, 1.4 * d), uniform(rng, 1000.0, 5000.0));
    s.velocity.col(g) = Eigen::Vector3d(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
  }
  s.add_grain(s.position.col(7), 0.9 * d, 2650.0);
  s.add_grain(s.position.col(8) + Eigen::Vector3d(0.02 * d, 0.0, 0.01 * d), 1.1 * d, 2650.0);
  s.add_grain(s.position.col(9) + Eigen::Vector3d(0.0, -0.03 * d, 0.0), 0.7 * d, 4000.0);
  for (Eigen::Index g = 300; g < 303; ++g) s.velocity.col(g) = Eigen::Vector3d(0.1, 0.2, -0.3);
  return s;
}

// Every pair once, in shuffled order, so that each grain's forces are sums in an order the
// kernel must keep.
PairList shuffled_pairs(Rng& rng, std::size_t n) {
  PairList all = all_pairs(n);
  std::vector<std::size_t> order(all.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), rng);
  PairList l;
  for (std::size_t k : order) {
    l.first.push_back(all.first[k]);
    l.second.push_back(all.second[k]);
  }
  return l;
}

class PairKernelVariant : public ::testing::TestWithParam<PairKernel> {};

TEST_P(PairKernelVariant, GivesTheBitsOfTheScalarLoopForEveryOption) {
  const PairKernel kernel = GetParam();
  if (!saltation::contact::detail::pair_kernel_supported(kernel))
    GTEST_SKIP() << to_string(kernel) << " is not available on this CPU or build";
  Rng rng(2024);
  const ParticleState s = dense_mixed_packing(rng);
  const PairList pairs = shuffled_pairs(rng, s.size());
  const auto n = static_cast<Eigen::Index>(s.size());
  // Forces already present (as from the wind), so that a changed summation order shows.
  Eigen::Matrix3Xd start(3, n);
  for (Eigen::Index g = 0; g < n; ++g)
    for (int c = 0; c < 3; ++c) start(c, g) = uniform(rng, -1e-3, 1e-3);
  std::uint64_t crossing = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const double raw = s.position(0, pairs.first[p]) - s.position(0, pairs.second[p]);
    crossing += PeriodicBox::minimum_image_1d(raw, box.length_x) != raw;
  }
  ASSERT_GT(crossing, 1000u);
  for (auto scheme : {DampingScheme::PerPairRestitution, DampingScheme::MassProportional, DampingScheme::Constant})
    for (auto dir : {DashpotDirection::FullVelocity, DashpotDirection::NormalOnly})
      for (auto att : {AttractiveForce::Kept, AttractiveForce::Clipped}) {
        SCOPED_TRACE(std::string(to_string(scheme)) + " " + to_string(dir) + " " + to_string(att));
        const ContactLaw law = law_with(dir, att, scheme);
        ContactStats want_stats{.max_overlap_ratio = 0.05, .deep_overlaps = 3, .contacts = 10,
                                .wall_contacts = 4, .coincident_pairs = 1};
        ContactStats got_stats = want_stats;
        Eigen::Matrix3Xd want = start, got = start;
        std::size_t attractive = 0;
        reference_pair_forces(s, pairs, law, want, want_stats, attractive);
        ASSERT_GT(want_stats.contacts, 10u + 500u);
        ASSERT_GE(want_stats.deep_overlaps, 3u + 2u);
        ASSERT_EQ(want_stats.coincident_pairs, 2u);
        ASSERT_GT(attractive, 20u);  // so clipping matters
        saltation::contact::detail::accumulate_pair_forces(kernel, s, s.velocity, pairs, box, law,
                                                           got, got_stats);
        int shown = 0;  // the first few differing components, not thousands
        for (Eigen::Index g = 0; g < n && shown < 5; ++g)
          for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(got(c, g)), std::bit_cast<std::uint64_t>(want(c, g)))
                << "grain " << g << " component " << c << ": " << got(c, g) << " vs " << want(c, g);
            shown += got(c, g) != want(c, g) || std::signbit(got(c, g)) != std::signbit(want(c, g));
          }
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got_stats.max_overlap_ratio),
                  std::bit_cast<std::uint64_t>(want_stats.max_overlap_ratio));
        EXPECT_EQ(got_stats.deep_overlaps, want_stats.deep_overlaps);
        EXPECT_EQ(got_stats.contacts, want_stats.contacts);
        EXPECT_EQ(got_stats.wall_contacts, want_stats.wall_contacts);
        EXPECT_EQ(got_stats.coincident_pairs, want_stats.coincident_pairs);
      }
}

INSTANTIATE_TEST_SUITE_P(ContactForces, PairKernelVariant,
                         ::testing::Values(PairKernel::Portable, PairKernel::Avx2, PairKernel::Avx512),
                         [](const auto& test) { return std::string(to_string(test.param)); });

TEST(ContactForces, PublicLoopUsesTheFastestSupportedKernel) {
  const PairKernel fastest = saltation::contact::detail::fastest_pair_kernel();
  EXPECT_TRUE(saltation::contact::detail::pair_kernel_supported(fastest));
  for (auto k : {PairKernel::Avx2, PairKernel::Avx512})
    if (saltation::contact::detail::pair_kernel_supported(k)) {
      EXPECT_GE(fastest, k) << to_string(k);
    }
}

}  // namespace
