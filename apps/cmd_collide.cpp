// `saltation collide`: for the configured contact parameters, the damping used, the
// collision time, and the restitution measured in simulated grain-grain collisions and
// wall bounces (real force loops and integrator), so anyone can check the calibration.
#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "contact/contact_law.hpp"
#include "contact/restitution.hpp"
#include "core/particle_state.hpp"
#include "integrate/collision_check.hpp"
#include "integrate/verlet.hpp"

namespace {
using namespace saltation;

struct CollideOptions {
  contact::ContactParams contact;
  int steps_per_collision = 30;
  double mean_diameter = 200e-6;   // [m]
  double min_diameter_ratio = 0.7;  // smallest grain / d: sets the time step (model.md §1)
  double density = 2650.0;         // [kg/m^3]
  double time_step = 0.0;          // [s]; 0 = derive from steps_per_collision
  int phases = 16;
  bool json = false;
};

struct Spread {
  double mean = 0.0, min = 1e300, max = -1e300, contact_time = 0.0, max_overlap = 0.0;
};

template <class Measure>
Spread over_phases(int phases, Measure measure) {
  Spread s;
  for (int k = 0; k < phases; ++k) {
    const integrate::MeasuredCollision c = measure((k + 0.5) / phases);
    s.mean += c.restitution / phases;
    s.contact_time += c.contact_time / phases;
    s.min = std::min(s.min, c.restitution);
    s.max = std::max(s.max, c.restitution);
    s.max_overlap = std::max(s.max_overlap, c.max_overlap_ratio);
  }
  return s;
}

void run_collide(const CollideOptions& o) {
  const double m_mean = core::sphere_mass(o.mean_diameter, o.density);
  const double m_min = core::sphere_mass(o.min_diameter_ratio * o.mean_diameter, o.density);
  const double dt = o.time_step > 0.0 ? o.time_step
                                      : integrate::time_step_for(o.contact, m_min, o.steps_per_collision);
  const contact::ContactLaw law = contact::make_contact_law(o.contact, dt, m_mean);
  const double m_pair = 0.5 * m_mean;
  const double tc_pair = contact::collision_time_reduced_mass(o.contact.stiffness, m_pair, law.mean_pair_damping);
  const double tc_wall = contact::collision_time_reduced_mass(o.contact.wall_stiffness, m_mean, law.mean_wall_damping);
  const double d = o.mean_diameter;
  const Spread pair = over_phases(o.phases, [&](double phase) {
    return integrate::measure_binary_collision(law, dt, d, d, o.density, Eigen::Vector3d::UnitZ(), 1.0, phase);
  });
  const Spread wall = over_phases(o.phases, [&](double phase) {
    return integrate::measure_wall_bounce(law, dt, d, o.density, 1.0, phase);
  });
  const Spread small_large = over_phases(o.phases, [&](double phase) {
    return integrate::measure_binary_collision(law, dt, o.min_diameter_ratio * d,
                                               (2.0 - o.min_diameter_ratio) * d, o.density,
                                               Eigen::Vector3d::UnitZ(), 1.0, phase);
  });
  const double closed_pair = contact::damping_for_restitution_reduced_mass(o.contact.stiffness, m_pair, o.contact.restitution);
  const double closed_wall = contact::damping_for_restitution_reduced_mass(o.contact.wall_stiffness, m_mean, o.contact.wall_restitution);
  const auto& c = o.contact;
  if (o.json) {
    auto spread = [](const Spread& s) {
      return nlohmann::json{{"mean", s.mean}, {"min", s.min}, {"max", s.max},
                            {"contact_time_s", s.contact_time}, {"max_overlap_ratio", s.max_overlap}};
    };
    nlohmann::json j{
        {"contact", {{"stiffness_N_per_m", c.stiffness}, {"restitution", c.restitution},
                     {"wall_stiffness_N_per_m", c.wall_stiffness}, {"wall_restitution", c.wall_restitution},
                     {"dashpot_direction", contact::to_string(c.dashpot_direction)},
                     {"damping_scheme", contact::to_string(c.damping_scheme)},
                     {"attractive_force", contact::to_string(c.attractive_force)},
                     {"calibration", contact::to_string(c.calibration)}}},
        {"time_step_s", dt},
        {"mean_grain_mass_kg", m_mean},
        {"pair_damping_mean_pair_kg_per_s", law.mean_pair_damping},
        {"pair_damping_closed_form_kg_per_s", closed_pair},
        {"wall_damping_mean_grain_kg_per_s", law.mean_wall_damping},
        {"wall_damping_closed_form_kg_per_s", closed_wall},
        {"pair_damping_coefficient", law.pair_damping_coefficient},
        {"wall_damping_coefficient", law.wall_damping_coefficient},
        {"collision_time_mean_pair_s", tc_pair},
        {"collision_time_wall_s", tc_wall},
        {"steps_per_mean_pair_collision", tc_pair / dt},
        {"phases", o.phases},
        {"restitution_mean_pair", spread(pair)},
        {"restitution_smallest_largest_pair", spread(small_large)},
        {"restitution_wall", spread(wall)},
        {"warnings", c.warnings()}};
    fmt::print("{}\n", j.dump(2));
    return;
  }
  for (const auto& w : c.warnings()) fmt::print("warning: {}\n", w);
  fmt::print("contact law: k = {} N/m, e = {}, k_w = {} N/m, e_w = {}; dashpot {}, damping {}, "
             "attractive force {}, calibration {}\n",
             c.stiffness, c.restitution, c.wall_stiffness, c.wall_restitution,
             contact::to_string(c.dashpot_direction), contact::to_string(c.damping_scheme),
             contact::to_string(c.attractive_force), contact::to_string(c.calibration));
  fmt::print("time step: {:.4g} s ({:.1f} steps per mean-pair collision)\n", dt, tc_pair / dt);
  fmt::print("damping, mean pair:  {:.6g} kg/s (closed form {:.6g}, ratio {:.6f})\n",
             law.mean_pair_damping, closed_pair, law.mean_pair_damping / closed_pair);
  fmt::print("damping, wall:       {:.6g} kg/s (closed form {:.6g}, ratio {:.6f})\n",
             law.mean_wall_damping, closed_wall, law.mean_wall_damping / closed_wall);
  fmt::print("collision time:      mean pair {:.4g} s, wall {:.4g} s (closed form at that damping)\n",
             tc_pair, tc_wall);
  auto line = [&](const char* what, const Spread& s, double target) {
    fmt::print("{:<28} e = {:.5f} (target {:.4f}; over {} entry phases {:.5f} .. {:.5f}); "
               "contact {:.4g} s, max overlap {:.3f} d\n",
               what, s.mean, target, o.phases, s.min, s.max, s.contact_time, s.max_overlap);
  };
  line("grain-grain, mean pair:", pair, c.restitution);
  line(fmt::format("grain-grain, {:.2f} d + {:.2f} d:", o.min_diameter_ratio, 2.0 - o.min_diameter_ratio).c_str(),
       small_large, c.restitution);
  line("wall bounce, mean grain:", wall, c.wall_restitution);
  fmt::print("(simulated head-on at 1 m/s with the real force loops and kick-drift-kick; the\n"
             " spread over entry phases is the step's discreteness, ~zeta omega dt (1+e))\n");
}

void register_collide(CLI::App& parent) {
  auto* cmd = parent.add_subcommand("collide", "Check the restitution calibration: damping, "
                                               "collision time and simulated restitution");
  auto o = std::make_shared<CollideOptions>();
  auto& c = o->contact;
  cmd->add_option("--stiffness", c.stiffness, "k [N/m]")->capture_default_str();
  cmd->add_option("--restitution", c.restitution, "e, grain-grain")->capture_default_str();
  cmd->add_option("--wall-stiffness", c.wall_stiffness, "k_w [N/m]")->capture_default_str();
  cmd->add_option("--wall-restitution", c.wall_restitution, "e_w")->capture_default_str();
  cmd->add_option("--steps-per-collision", o->steps_per_collision,
                  "time step = shortest collision time / this (>= 10)")->capture_default_str();
  cmd->add_option("--time-step", o->time_step, "explicit time step [s] (overrides --steps-per-collision)");
  cmd->add_option("--diameter", o->mean_diameter, "mean grain diameter d [m]")->capture_default_str();
  cmd->add_option("--density", o->density, "grain density [kg/m^3]")->capture_default_str();
  cmd->add_option("--phases", o->phases, "entry phases averaged over")->capture_default_str()
      ->check(CLI::Range(1, 100000));
  const std::map<std::string, contact::DashpotDirection> dashpots{
      {"full-velocity", contact::DashpotDirection::FullVelocity},
      {"normal-only", contact::DashpotDirection::NormalOnly}};
  cmd->add_option("--dashpot", c.dashpot_direction, "full-velocity | normal-only")
      ->transform(CLI::CheckedTransformer(dashpots, CLI::ignore_case));
  const std::map<std::string, contact::DampingScheme> schemes{
      {"per-pair-restitution", contact::DampingScheme::PerPairRestitution},
      {"mass-proportional", contact::DampingScheme::MassProportional},
      {"constant", contact::DampingScheme::Constant}};
  cmd->add_option("--damping", c.damping_scheme, "per-pair-restitution | mass-proportional | constant")
      ->transform(CLI::CheckedTransformer(schemes, CLI::ignore_case));
  cmd->add_option("--constant-damping", c.constant_damping, "gamma for --damping constant [kg/s] (0: calibrate)");
  const std::map<std::string, contact::AttractiveForce> attractive{
      {"kept", contact::AttractiveForce::Kept}, {"clipped", contact::AttractiveForce::Clipped}};
  cmd->add_option("--attractive-force", c.attractive_force, "kept | clipped")
      ->transform(CLI::CheckedTransformer(attractive, CLI::ignore_case));
  const std::map<std::string, contact::Calibration> calibrations{
      {"numerical", contact::Calibration::Numerical}, {"closed-form", contact::Calibration::ClosedForm}};
  cmd->add_option("--calibration", c.calibration, "numerical | closed-form")
      ->transform(CLI::CheckedTransformer(calibrations, CLI::ignore_case));
  cmd->add_flag("--json", o->json, "Print as JSON");
  cmd->callback([o] { run_collide(*o); });
}
const saltation::app::CommandRegistration reg{"collide", register_collide};
}  // namespace
