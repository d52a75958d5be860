#pragma once
// The ensemble's vertical profiles (model.md §8.1: "record them every profile interval,
// average them over samples and over the plateau"): at every profile time the sample mean
// and spread of ρ, ρ⟨v_x⟩, ρ⟨v_x²⟩ and u, and one saturated profile, each sample's profiles
// averaged over the plateau window first, then over the samples, with the spread of the
// per-sample averages. Layout: docs/output-format.md (Ensemble).
#include <filesystem>
#include <vector>

#include "io/h5_file.hpp"

namespace saltation::ensemble {

/// The late fraction of the series (by points) the saturated profile averages: the late
/// part of the plateau averages M_s, V_s, Q_s (analysis::PlateauOptions::tail_fraction; a
/// test keeps the two equal, the ensemble component does not depend on the analysis).
inline constexpr double kSaturatedTailFraction = 1.0 / 3.0;

/// The first series time of the late part: time[n - ceil(fraction * n)], as the plateau.
[[nodiscard]] double plateau_begin_time(const std::vector<double>& series_time,
                                        double tail_fraction = kSaturatedTailFraction);

/// Writes into `out` /profiles/{z, time, bed_height} (bin_height as the first file has it),
/// /profiles_std/bed_height and, when at least one profile time is at or after
/// `plateau_begin`, /profiles_saturated and /profiles_saturated_std over the profile times in
/// [plateau_begin, end]; into `time_resolved` the mean matrices at every profile time
/// (/profiles/<quantity>) and their sample standard deviations (/profiles_std/<quantity>,
/// n − 1; zero for one sample). `files` are the open sample files in summation order.
/// Throws std::runtime_error naming the file whose profile times or shape differ from the
/// first one's.
void reduce_profiles(const std::vector<io::H5File>& files, const std::vector<std::filesystem::path>& names,
                     io::H5File& out, io::H5File& time_resolved, double plateau_begin);

}  // namespace saltation::ensemble
