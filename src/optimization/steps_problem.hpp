// The steps family: the torque constant over each control period (zero-order hold, torque_steps.hpp). The modes
// are discretised exactly over a step, so the LP over the levels is the exact optimum for that controller. It is
// solved in its feasibility form: with u = tau~ t (tau~ the normalised torque tau T^2 / (J travel)),
//   maximise t  subject to  A u = t b (2 n_e + 2 rows: the move, rest at the end),  -1 <= u_k <= 1,
// so that the peak of tau~ = u / t is 1 / t: the |tau_k| <= tau_max bounds are column bounds, not rows. A rate
// limit adds |u_(k+1) - u_k| <= c t, a robustness band |S(u)| <= beta t (S the spectrum) by cutting planes at the
// maxima a dense scan finds above the bound.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/modal_model.hpp"
#include "flexarm/optimization/linear_program.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::optimization::internal {

/// The limits of one steps LP, in physical units.
struct StepsLimits {
  std::optional<double> rate_limit;          ///< [N m / s]
  std::optional<RobustnessBand> robustness;  ///< tolerances resolved (absolute, per mode)
  int* iterations_left = nullptr;            ///< simplex iterations still allowed, spent by each LP (none: no bound)
};

/// The normalised optimum at `steps` steps of a move of duration T.
struct StepsOptimum {
  bool feasible = false;
  std::string why;             ///< the limits that cannot be met, when infeasible
  std::vector<double> levels;  ///< tau~ per step (peak |tau~| = bound)
  double bound = 0;            ///< the peak of tau~
  int solves = 0;
  int samples = 0;             ///< band cuts in the last LP
};

/// A cut of the band: mode i's spectrum at omega, along the direction `phase` (kept from one LP to the next: a
/// search over T starts from the cuts the last LP needed).
struct BandCut {
  int mode = 0;
  double omega = 0;  ///< [rad/s]
  double phase = 0;  ///< arg S where it exceeded the bound
};

/// The minimum peak over torques constant on `steps` equal steps of [0, T] (cuts added until the band holds on a
/// dense scan: Kelley's cutting planes), started from the signs of `guess` (levels on any number of equal steps;
/// none: the rigid bang-bang). The refinement stops early once the peak exceeds `give_up_above` (a search that
/// only asks whether the peak is within a limit: the answer is already no).
/// @throws LpError when CLP fails, or stops on limits.iterations_left (naming CLP's status).
StepsOptimum solve_steps(const ModalModel<double>& model, int steps, double T, double travel,
                         const StepsLimits& limits, std::vector<BandCut>* cuts = nullptr,
                         const std::vector<double>* guess = nullptr, double give_up_above = kUnbounded);

/// int_0^1 tau~(x) e^(-i lambda x) dx of normalised levels on equal steps, exactly (runs of equal levels summed at
/// once).
std::complex<double> steps_spectrum(const std::vector<double>& levels, double lambda);

}  // namespace flexarm::optimization::internal
