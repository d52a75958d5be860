#pragma once
// A space sample's reduced file (issue 30): what the analysis and the figures read of a
// finished run file, small enough to commit sample by sample. A run file of the 4000 d box
// holds its final state (112 800 grains × 11 numbers) and some 80 series per slab and row;
// the reduced file keeps the provenance, the slabs' centres and the times, the series the
// analysis and the figures read (whole, with their bits), and every per-slab series' mean
// over the quasi-steady window, so that the counting family per slab (a per-slab transport
// base, docs/transport-base.md) can still be evaluated without the run file. A sample whose
// reduced file exists is finished, whether or not its run file is still on disk (space_run):
// an experiment that spans sessions, or machines, keeps its finished samples in git.
#include <filesystem>
#include <string>
#include <vector>

#include "ensemble/sweep.hpp"

namespace saltation::space {

/// <folder>/reduced/<label>/sample_<k>.h5 for the run file <folder>/runs/<label>/sample_<k>.h5.
[[nodiscard]] std::filesystem::path reduced_file(const std::filesystem::path& run_file);
/// reduced_file of each of the point's sample files, in sample order.
[[nodiscard]] std::vector<std::filesystem::path> reduced_files(const ensemble::SweepPlan& plan,
                                                               const ensemble::SweepPoint& point);

/// The /slabs series a reduced file keeps whole: Q, M and bed_height (the analysis's fits and
/// bed change), Q_above_1d (the near-bed flux of the space-time figure), and Q_<selection>,
/// M_<selection> when a counting selection is given.
[[nodiscard]] std::vector<std::string> kept_series(const std::string& selection);

/// Writes `reduced` (atomically) from the finished run file `run_file`:
/// - /provenance, copied;
/// - /slabs: its attributes, every 1-D dataset (x, the slabs' u*), time, and kept_series;
/// - /slabs_window_mean/<name> for every per-slab series of /slabs (rows × slabs): its mean
///   over the rows with time in [window_begin, window_end] (analysis::window_mean, the
///   analysis's own), units as the series', the window as attributes of the group.
/// Throws std::runtime_error naming the file when it has no /slabs or lacks a kept series.
void write_reduced_file(const std::filesystem::path& run_file, const std::filesystem::path& reduced,
                        const std::string& selection, double window_begin, double window_end);

}  // namespace saltation::space
