#pragma once
// Samples a running Simulation into named time series and vertical profiles
// (model.md §8; the output layout is documented in docs/output-format.md).
#include <map>
#include <string>
#include <vector>

#include "sim/measurements.hpp"
#include "sim/simulation.hpp"

namespace saltation::sim {

/// Named columns of equal length, one entry per sample. Plain data so that it can be
/// checkpointed and written as it is.
struct TimeSeries {
  std::vector<std::string> names;            ///< in recording order
  std::map<std::string, std::vector<double>> columns;
  std::map<std::string, std::string> units;  ///< per column

  void append(const std::string& name, double value, const std::string& unit);
  [[nodiscard]] std::size_t length() const;
};

/// Profiles taken at a coarser interval: rows = profile times, columns = height bins.
struct ProfileSeries {
  std::vector<double> times;                  ///< [s]
  std::vector<double> bed_heights;            ///< h at each profile time [m]
  double bin_height = 0.0;                    ///< [m]
  std::vector<std::vector<double>> density, momentum, second_moment, wind;
};

/// Several slabs (model.md §11): per sample, one value per slab of each named quantity
/// (written as /slabs/<name>, rows = sample times, columns = slabs; docs/output-format.md).
struct SlabSeries {
  double slab_length = 0.0;                ///< [m]
  std::vector<double> x;                   ///< slab centres [m]; empty: one slab, none recorded
  std::vector<double> shear_velocity;      ///< u* of each slab [m/s]
  std::vector<double> times;               ///< [s]
  std::vector<std::string> names;          ///< in recording order
  std::map<std::string, std::vector<std::vector<double>>> rows;  ///< name -> [sample][slab]
  std::map<std::string, std::string> units;

  void append(const std::string& name, std::vector<double> row, const std::string& unit);
};

/// Particle snapshots (positions, velocities, diameters) at time.snapshot_interval.
struct Snapshot {
  double time = 0.0;  ///< [s]
  core::ParticleState state;
};

class Recorder {
 public:
  explicit Recorder(const SimulationConfig& config);

  /// Records one sample of the time series (and takes the simulation's diagnostics).
  void sample(Simulation& sim);
  /// Records one set of vertical profiles.
  void sample_profiles(const Simulation& sim);
  /// Keeps a copy of the grains for the output's /snapshots (and its XDMF file).
  void sample_snapshot(const Simulation& sim) { snapshots_.push_back({sim.time(), sim.state()}); }

  [[nodiscard]] const TimeSeries& series() const { return series_; }
  [[nodiscard]] const ProfileSeries& profiles() const { return profiles_; }
  TimeSeries& series() { return series_; }
  ProfileSeries& profiles() { return profiles_; }
  [[nodiscard]] const SlabSeries& slabs() const { return slabs_; }
  SlabSeries& slabs() { return slabs_; }
  [[nodiscard]] const std::vector<Snapshot>& snapshots() const { return snapshots_; }
  /// Every selection suffix with M_, Q_, V_, Mvx2_ and grains_ series, in recording order:
  /// the four of kSelectionNames, then the counting family (written as the /timeseries
  /// attribute `selections`, docs/output-format.md).
  [[nodiscard]] const std::vector<std::string>& selections() const { return selections_; }
  std::vector<Snapshot>& snapshots() { return snapshots_; }

 private:
  void sample_slabs(Simulation& sim);

  SimulationConfig config_;
  std::size_t profile_bins_;
  TimeSeries series_;
  ProfileSeries profiles_;
  SlabSeries slabs_;
  std::vector<Snapshot> snapshots_;
  std::vector<std::string> selections_;
  std::vector<double> offsets_;  ///< the counting family's offsets [m]
};

}  // namespace saltation::sim
