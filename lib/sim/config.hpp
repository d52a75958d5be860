#pragma once
// One aggregate of every component's parameters; the defaults are the paper's Earth case
// (model.md §1). Apps fill it from a TOML file; every output records it in full.
#include <string>
#include <vector>

#include "contact/contact_params.hpp"
#include "sim/sim_params.hpp"
#include "wind/bed_height.hpp"
#include "wind/slab_params.hpp"
#include "wind/wind_params.hpp"

namespace saltation::sim {

struct SimulationConfig {
  RunParams run;
  GrainParams grains;
  GeometryParams geometry;
  contact::ContactParams contact;
  wind::WindParams wind;  ///< includes the drag law's fluid parameters
  wind::BedHeightParams bed_height;
  LaunchParams launch;
  BedPreparationParams bed_preparation;
  TimeParams time;
  MeasurementParams measurement;
  wind::SlabParams space;  ///< streamwise slabs and a stretch of u*_2 (model.md §11)
};

/// Every problem with the configuration, each message naming the field, its value and the
/// allowed range; empty when the configuration is valid. Includes the cross-field checks
/// (time step against collision time, box against neighbour cell, grains that fit).
[[nodiscard]] std::vector<std::string> validate(const SimulationConfig& config);

/// Throws std::invalid_argument listing every problem at once, if there is any.
void require_valid(const SimulationConfig& config);

}  // namespace saltation::sim
