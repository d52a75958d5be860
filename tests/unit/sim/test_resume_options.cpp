// Resume is bit-identical under every option that changes the dynamics (issue 17): for each
// row of the option table, a short run interrupted at its first sample and resumed must
// start from the checkpoint's time and write exactly the file an uninterrupted run writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "sim/bed_preparation.hpp"
#include "sim/run.hpp"
#include "small_run.hpp"

using namespace saltation;

namespace {

struct OptionCase {
  std::string name;
  std::function<void(sim::SimulationConfig&)> set;
};

// One row per value that differs from the default, for every option of the dynamics.
// The geometry presets are in test_option_runs_slow.cpp (their beds take seconds to prepare).
std::vector<OptionCase> option_table() {
  using sim::SimulationConfig;
  return {
      {"Defaults", [](SimulationConfig&) {}},
      {"DashpotNormalOnly",
       [](SimulationConfig& c) { c.contact.dashpot_direction = contact::DashpotDirection::NormalOnly; }},
      {"DampingMassProportional",
       [](SimulationConfig& c) { c.contact.damping_scheme = contact::DampingScheme::MassProportional; }},
      {"DampingConstant",
       // constant_damping = 0: the gamma calibrated for the mean pair.
       [](SimulationConfig& c) { c.contact.damping_scheme = contact::DampingScheme::Constant; }},
      {"AttractiveForceClipped",
       [](SimulationConfig& c) { c.contact.attractive_force = contact::AttractiveForce::Clipped; }},
      {"CouplingTimeRelaxation",
       [](SimulationConfig& c) {
         c.wind.coupling = wind::Coupling::TimeRelaxation;
         c.wind.relaxation_weight = 1e-3;  // validation refuses the default 0.1 with it
       }},
      {"ImaginaryRootZero",
       [](SimulationConfig& c) { c.wind.imaginary_root = wind::ImaginaryRoot::Zero; }},
      {"DragOnAllGrains",
       [](SimulationConfig& c) { c.wind.drag_application = wind::DragApplication::AllGrains; }},
      // 3 ms: the interruption at the first sample (5 ms) falls between two updates.
      {"WindUpdateInterval", [](SimulationConfig& c) { c.wind.update_interval = 0.003; }},
      {"RelaxedWindUpdateInterval",
       [](SimulationConfig& c) {
         c.wind.coupling = wind::Coupling::TimeRelaxation;
         c.wind.relaxation_weight = 1e-3;
         c.wind.update_interval = 0.003;
       }},
      {"BedHeightWind",
       [](SimulationConfig& c) { c.bed_height.definition = wind::BedHeightDefinition::Wind; }},
      {"BedHeightGeometric",
       [](SimulationConfig& c) { c.bed_height.definition = wind::BedHeightDefinition::Geometric; }},
      {"BottomLayerFixed", [](SimulationConfig& c) { c.run.bottom_layer = sim::BottomLayer::Fixed; }},
      // Every sample: one snapshot is taken at the interruption's step itself, in the checkpoint.
      {"SnapshotInterval", [](SimulationConfig& c) { c.time.snapshot_interval = 0.005; }},
      // Saturation in space (model.md §11): two slabs, u*_2 over the second; every slab's wind
      // memory and h are in the checkpoint.
      {"TwoSlabsWithAStep",
       [](SimulationConfig& c) {
         c.space.slab_length_diameters = 4.0;
         c.space.shear_velocity_2 = 1.0;
         c.space.stretch_begin_diameters = 4.0;
         c.space.stretch_end_diameters = 8.0;
       }},
  };
}

// gtest prints the row by its name instead of its bytes.
[[maybe_unused]] void PrintTo(const OptionCase& row, std::ostream* os) { *os << row.name; }

class ResumeUnderOption : public ::testing::TestWithParam<OptionCase> {};

}  // namespace

TEST_P(ResumeUnderOption, ResumedRunIsBitIdenticalToUninterrupted) {
  auto c = test::small_config();
  GetParam().set(c);
  ASSERT_TRUE(sim::validate(c).empty()) << sim::validate(c).front();
  const auto bed = sim::prepare_bed(c);
  const auto dir = test::temp_dir();

  test::expect_resumed_from_checkpoint_exactly(test::resume_and_compare(c, bed, dir));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(OptionTable, ResumeUnderOption, ::testing::ValuesIn(option_table()),
                         [](const auto& row) { return row.param.name; });
