#pragma once
// What the flux profile is made of (issue 30): per stretch of a space run, the mass aloft M,
// the flux Q and the mean speed V = Q/M over its slabs and the window, to be put beside the
// homogeneous M_s, Q_s, V_s at the stretch's u*; and whether the window is steady for each of
// them (the box's mean in the window's second half minus its first half). The first 4000 d
// sample showed why both are needed: its Q(x) was steady while the box's M fell and its V rose,
// and V was near the 1.2 m/s state on both sides while M was near the 1.0 m/s state.
#include <vector>

#include "space/space_analysis.hpp"

namespace saltation::space {

/// A mean over samples and its standard error (sample standard deviation / √n; NaN for n < 2).
struct SampleMean {
  double mean = 0.0, standard_error = 0.0;
};

/// Per sample: Q and M averaged over the slabs whose centre lies in [begin, end) [m] and over
/// the window's rows; V = Q/M of those averages. Then their mean over samples.
struct StretchState {
  double begin = 0.0, end = 0.0;  ///< [m]
  SampleMean flux, mass, velocity;  ///< [kg/(m s)], [kg/m²], [m/s]
};
[[nodiscard]] StretchState stretch_state(const std::vector<SlabRecord>& samples, double window_begin,
                                         double window_end, double begin, double end);

/// Per sample: the box's mean Q, M and V = Q/M over the window's second half minus over its
/// first half (split at its middle time; a row at that time counts in both). Then their mean
/// over samples.
struct WindowDrift {
  SampleMean flux, mass, velocity;
};
[[nodiscard]] WindowDrift window_drift(const std::vector<SlabRecord>& samples, double window_begin, double window_end);

}  // namespace saltation::space
