#pragma once
// Whether a sample still transports sand at the end of its run (issue 13, model.md §9: "measure
// directly where the simulation stops transporting").
//
// The criterion, argued before any low-wind run was looked at:
//  - What counts: grains in motion, i.e. above the bed height and faster than the "fast"
//    threshold (0.1 m/s; the run files' grains_fast column). All grains above h would not do:
//    the dense surface layer (model.md §8.1) creeps at mm/s above h whatever the wind, so
//    every run would "sustain" it.
//  - The floor: on average at least one grain in motion over the last `window` of the run.
//    One grain is the least transport the box can hold (the launch itself is ten); a time
//    mean below one means the box has no grain in flight for most of the window. In mass, one
//    mean grain over the 50 d x 7.5 d footprint is (π/6) ρ_p d³/(375 d²) = 7.4e-4 kg/m², i.e.
//    0.07 ρ_f u*²/g at u* = 0.3 m/s and 0.02 at 0.6 m/s: a saturated state of order
//    ρ_f (u*² − u_t²)/(μ g) lies well above it, a state that is dying falls through it.
//  - The window: 0.25 s by default, several hop times at low wind (a hop of vertical launch
//    speed w lasts 2 w/g ≈ 0.05 s for w ≈ 0.25 m/s), so that one grain resting between two
//    hops decides nothing, yet short enough to describe the end of the run.
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace saltation::analysis {

struct SustainOptions {
  double floor_grains = 1.0;  ///< [-] least time-mean number of grains in motion
  double window = 0.25;       ///< [s] the late part of the run that is averaged

  [[nodiscard]] std::vector<std::string> validate() const;
};

struct SustainVerdict {
  bool sustained = false;
  double mean_grains = 0.0;     ///< [-] time mean of grains in motion over the window
  double fraction_empty = 0.0;  ///< [-] of the window's samples with no grain in motion
  double window_begin = 0.0;    ///< [s] first time in the window
  int points = 0;               ///< [-] samples in the window
  std::string message;
};

/// The verdict on one sample's series of grains in motion (sampled times increasing). When
/// the run is shorter than the window, the whole run is the window. Throws
/// std::invalid_argument for invalid options or series of different lengths or no points.
[[nodiscard]] SustainVerdict sustains_transport(std::span<const double> time,
                                                std::span<const double> grains_in_motion,
                                                const SustainOptions& options = {});

/// Per shear velocity: how many of its samples sustain transport.
struct SustainCount {
  double shear_velocity = 0.0;  ///< [m/s]
  int samples = 0;
  int sustained = 0;
};

/// The lowest u* from which every higher u* in `counts` has all its samples sustaining
/// transport (NaN when the highest does not): "the lowest u* at which they all do", read
/// as a threshold, so that one lucky low u* below a failing one does not count.
[[nodiscard]] double lowest_all_sustained(std::span<const SustainCount> counts);

/// The lowest u* in `counts` with at least one sample sustaining transport, counted down
/// from the highest and stopping at the first u* where none does (NaN if the highest has none).
[[nodiscard]] double lowest_any_sustained(std::span<const SustainCount> counts);

/// The cessation threshold as the lowest u* at which at least half of the samples sustain
/// transport (issue 27 §5; model.md §9: in this model family u_t is where saturated transport
/// stops under hysteresis), read from the highest u* down as lowest_all_sustained, with an
/// interval from the sustaining fractions' Wilson score intervals (95 %): `low` is where the
/// top run of u* whose interval's upper end is >= 1/2 ends (half could still sustain there),
/// `high` where the run whose lower end is >= 1/2 ends (half do sustain, beyond the noise of
/// the sample count). low <= value <= high; NaN where the highest u* already fails the test.
struct HalfSustainedThreshold {
  double value = 0.0, low = 0.0, high = 0.0;  ///< [m/s]
};
[[nodiscard]] HalfSustainedThreshold half_sustained_threshold(std::span<const SustainCount> counts,
                                                              double z = 1.959963984540054);

/// The Wilson score interval of k successes in n trials at normal quantile z: {lower, upper}.
[[nodiscard]] std::pair<double, double> wilson_interval(int successes, int trials, double z = 1.959963984540054);

}  // namespace saltation::analysis
