#pragma once
// Configuration of the mixing-length wind of the paper's Eq. (1) and of its coupling to the
// grains (model.md §5). Defaults are the paper's Earth case and the spec's named defaults.
#include <string>
#include <vector>

#include "wind/drag.hpp"

namespace saltation::wind {

/// How the wind and the drag are made consistent within one step (model.md §5).
enum class Coupling {
  RootFind,        ///< default: one unknown (the bed particle stress), bracketing root finder
  TimeRelaxation,  ///< the particle-stress field moves a fraction w per step (response time dt/w)
  Explicit,        ///< drag from the last profile, then the new profile; unstable, kept for tests
};

/// What Eq. (1)'s square root does where tau_p > rho_f u*^2 (model.md §5).
enum class ImaginaryRoot {
  NegativeRoot,  ///< default: S = -sqrt(tau_p/(rho_f u*^2) - 1), with u kept >= 0
  Zero,          ///< S = 0: the wind is held constant across such cells
};

/// Which grains feel the drag (model.md §5).
enum class DragApplication {
  AboveBed,   ///< default: grains whose centre is above h + z_0
  AllGrains,  ///< every grain; those below h + z_0 sit in still air (u = 0)
};

struct WindParams {
  double shear_velocity = 1.2;             ///< u* [m/s] (swept, model.md §1)
  double von_karman = 0.4;                 ///< kappa [-]
  double roughness_length = 200e-6 / 30;   ///< z_0 = d/30 [m]
  /// Cell height of the vertical grid on which tau_p is held constant [m]. d/4: a grain's
  /// drag is physically spread over its diameter, so finer cells only sharpen the
  /// point-force idealisation, while coarser cells smear one grain's momentum sink over
  /// more than its size. RootFind sweeps visit only occupied cells, so the choice costs
  /// nothing there; TimeRelaxation/Explicit cost O(cells) per step.
  double grid_spacing = 200e-6 / 4;
  Coupling coupling = Coupling::RootFind;
  ImaginaryRoot imaginary_root = ImaginaryRoot::NegativeRoot;
  DragApplication drag_application = DragApplication::AboveBed;
  double update_interval = 0.0;    ///< [s] recompute the profile this often; 0 = every step
  double relaxation_weight = 0.1;  ///< w [-] of TimeRelaxation (Explicit is w = 1)
  double tolerance = 1e-6;         ///< |R| < tolerance * rho_f u*^2 ends the root find [-]
  /// Sweeps per step before RootFind reports non-convergence: bisection from a bracket of
  /// ~1e4 rho_f u*^2 down to round-off takes ~70, which near-discontinuous R needs.
  int max_sweeps = 100;
  /// Explicit/TimeRelaxation stop with an error after this many consecutive steps in which
  /// the bed-stress mismatch alternated in sign without decaying (the instability of §5).
  int instability_steps = 5;
  /// ...and only while that mismatch exceeds this fraction of rho_f u*^2 [-].
  double instability_threshold = 0.01;
  DragParams drag;

  /// Every problem found, each naming the field, its value and the allowed range.
  [[nodiscard]] std::vector<std::string> validate() const;
};

[[nodiscard]] const char* to_string(Coupling c);
[[nodiscard]] const char* to_string(ImaginaryRoot r);
[[nodiscard]] const char* to_string(DragApplication a);

}  // namespace saltation::wind
