/// @file
/// Optimised rest-to-rest profiles, beyond the paper (docs/optimization.md, Optimised profiles): the design output y_d is a
/// clamped B-spline (spline_profile.hpp) whose first and last 2 n_e + 2 control points are fixed to theta_i and
/// theta_f, so that every candidate is an exactly rest-to-rest plan of eq. (13); the torque
///   tau_d(x) = J / T^2 sum_k a_k y_d^(k+2)(x)   (a_k: mode_operator(), x = t / T)
/// is linear in the free control points, and so are its rate and the residual vibration of a plant mode of any
/// frequency, int_0^T tau_d(t) e^(-i omega t) dt (residual_vibration.hpp). Each problem below is therefore a linear program (CLP):
///   - minimum peak:  min s  subject to  -s <= tau_d(x_j) <= s on a grid refined at the peaks found,
///                    optionally |tau_d'(x_j)| <= rate limit;
///   - minimum time:  the shortest T whose minimum peak is <= tau_max (search on T to a relative tolerance);
///   - robust:        plus |residual amplitude of mode i at omega| <= V_i for omega sampled over a band around each
///                    omega_i (the complex amplitude bounded by an inscribed polygon: linear constraints).
/// Also the check of the first: the minimum peak over all piecewise-constant torques on a fine grid, with the
/// exact zero-order-hold response of the modes (final state zero), which no smooth family can beat by more than
/// the grid's resolution.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "flexarm/error.hpp"
#include "flexarm/input_shaping.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/planner.hpp"

namespace flexarm::optimization {

/// The envelope of the residual the unshaped rigid bang-bang under tau_ref leaves in an undamped mode of frequency
/// omega and input gain g, 4 tau_ref |g| / omega^2 (its residual is 4 tau_ref |g| sin^2(omega T_b / 4) / omega^2).
/// Every residual percentage is measured against it at the plant's own frequency (the percentage vibration of
/// input shaping): a plant off by e has the envelope 4 tau_ref |g| / (omega_i (1 + e))^2.
inline double unshaped_envelope(double reference_torque, double gain, double omega) {
  return 4 * reference_torque * (gain < 0 ? -gain : gain) / (omega * omega);
}

/// Frequency-robustness constraints (specified insensitivity) for every modelled mode i:
/// residual amplitude sqrt(delta_i^2 + (delta_i'/omega)^2) after T <= tolerance_at(i, omega_i, omega) for a plant
/// frequency omega at `samples` points evenly spread over omega_i (1 - band) .. omega_i (1 + band) (input gains
/// unchanged), and at the maxima the LP's scan finds between them.
struct RobustnessBand {
  double band = 0.15;
  int samples = 9;
  /// Per mode, at its nominal frequency, in the units of the modal coordinate delta_i (see
  /// unshaped_bang_bang_tolerance()).
  std::vector<double> tolerance;
  /// When `tolerance` is empty: V in (0, 1), the tolerance as V x the unshaped rigid bang-bang's envelope
  /// unshaped_envelope() (tau_ref: tau_max for minimum time, the rigid floor 4 J |dtheta| / T^2 for minimum peak),
  /// with the band B in (0, 0.5].
  std::optional<double> fraction;
  /// Sides of the inscribed polygon that bounds each complex amplitude (>= 4); its circumradius is the tolerance.
  int polygon = 12;

  /// Mode i's bound on a plant of frequency omega: tolerance[i] (omega_i / omega)^2, the same fraction of that
  /// plant's own envelope as tolerance[i] is of the nominal one.
  double tolerance_at(int i, double nominal, double omega) const {
    const double ratio = nominal / omega;
    return tolerance[static_cast<std::size_t>(i)] * ratio * ratio;
  }
};

/// fraction x 4 tau_max |phi_i'(0)| / omega_i^2: `fraction` of the envelope of the residual the unshaped rigid
/// bang-bang under tau_max leaves in mode i (its residual is 4 tau_max |phi_i'(0)| sin^2(omega_i T_b / 4) / omega_i^2).
std::vector<double> unshaped_bang_bang_tolerance(const ModalModel<double>& model, double torque_limit,
                                                 double fraction = 0.05);

/// How the smooth family's LP places its knots and bounds the peak.
enum class SmoothMethod {
  /// Knots crowded at the switches of the steps optimum at a coarse rate, the peak bounded on every knot interval by
  /// the Bernstein coefficients of the torque (a bound that holds everywhere). Without a rate limit or a robustness
  /// band; with either, `grid` is used.
  refined,
  /// `intervals` uniform (or graded) knot intervals, the peak held on a grid refined at the peaks it missed.
  grid
};

/// The spline family and the LP grid.
struct ProfileFamily {
  SmoothMethod method = SmoothMethod::refined;
  /// Knot intervals: the uniform ones beside the crowded knots (refined; when absent 96, 1.6 % above the
  /// piecewise-constant optimum on the paper's example), or all of them (grid; when absent 64, within 4 %).
  std::optional<int> intervals;
  /// refined: the shortest knot interval at a switch, as a fraction of T (knots at +-1, 2, 4, ... of it; finer ones
  /// make the LP's rows ill-conditioned, as the torque's terms grow as 1 / (omega_n T h)^(2 n_e)).
  double finest = 4e-3;
  /// Spline degree (when absent: 2 n_e + 4 for grid, the torque rate continuous; 2 n_e + 8 for refined).
  std::optional<int> degree;
  int grid = 12;       ///< torque constraint points per interval (peaks between them are added by refinement)
  int refinements = 6; ///< rounds of adding the peaks the grid missed
  /// Knot grading a in [0, 1): breakpoints x_k = u - a sin(4 pi u) / (4 pi), u = k / intervals, so that the
  /// knots crowd (spacing 1 - a of uniform) at the start, the middle and the end, where the optimal torque
  /// switches. 0: uniform.
  double grading = 0;
};

/// The breakpoints of the family's knots.
std::vector<double> family_breakpoints(const ProfileFamily& family);

/// The families an optimum is sought in.
enum class TorqueFamily {
  smooth,  ///< a clamped B-spline design output (ProfileFamily): torque and torque rate continuous
  steps    ///< the torque held over each period of the control rate (zero-order hold, torque_steps.hpp)
};

/// The residual an optimal plan leaves when every plant frequency is off by `error` (relative), worst mode, as a
/// percentage of the perturbed plant's own unshaped envelope 4 tau_ref |phi_i'(0)| / (omega_i (1 + error))^2
/// (unshaped_envelope(), compare.hpp).
struct FrequencyResidual {
  double error = 0;
  double percent = 0;
};

/// The frequency errors every optimal result reports: -20, -10, -5, +5, +10, +20 %.
const std::vector<double>& reported_frequency_errors();

/// What minimum peak and minimum time share: the family searched, its limits and the LPs' budget.
struct SearchOptions {
  TorqueFamily torque_family = TorqueFamily::smooth;
  double control_rate = 1000;  ///< steps family: the control rate [Hz]; T is a whole number of periods
  ProfileFamily family;        ///< smooth family: the spline and its LP grid
  std::optional<double> rate_limit;          ///< |d tau_d / dt| <= rate_limit [N m / s]
  std::optional<RobustnessBand> robustness;  ///< specified-insensitivity constraints
  /// steps family: the most simplex iterations its LPs may take together (over a minimum-time search: all of
  /// them), a bound on the solve time (none: no bound); spent, the search throws LpError naming CLP's status.
  std::optional<int> iteration_limit;
};

struct MinimumPeakOptions {
  SearchOptions search;
  std::optional<double> torque_limit;  ///< when given: throw InfeasibleLimits if the optimum exceeds it
};

struct MinimumPeakResult {
  Plan<double> plan;        ///< the optimal profile as a plan (its peak_torque() is the true peak)
  double peak = 0;          ///< plan.peak_torque() [N m]
  double lp_bound = 0;      ///< the LP's peak on its (refined) grid [N m]: <= peak
  double rigid_floor = 0;   ///< 4 J |theta_f - theta_i| / T^2
  int lp_solves = 0;
  int grid_points = 0;      ///< torque constraint points in the last LP (steps family: the steps)
  double reference_torque = 0;  ///< tau_ref of the residuals [N m]
  std::vector<FrequencyResidual> residuals;  ///< at reported_frequency_errors()
};

/// Limits no move of the requested kind can meet.
class InfeasibleLimits : public StandardError<std::runtime_error> {
 public:
  InfeasibleLimits(const std::string& message, std::optional<double> smallest_feasible_duration)
      : StandardError(Status::infeasible_limits, message), smallest_feasible_duration_(smallest_feasible_duration) {}
  /// The smallest duration that meets the limits [s], when it is known.
  std::optional<double> smallest_feasible_duration() const noexcept { return smallest_feasible_duration_; }

 private:
  std::optional<double> smallest_feasible_duration_;
};

/// The rest-to-rest plan of duration move.duration with the lowest peak torque in the chosen family: the smooth
/// spline family, or the steps family (the exact optimum for a controller at control_rate).
/// @throws flexarm::InvalidInput for a bad move, family or limit; InfeasibleLimits when the rate limit, the
///         robustness band or the torque limit cannot be met (with the smallest feasible T for a torque/rate
///         limit); LpError when CLP fails.
MinimumPeakResult minimum_peak_plan(const ModalModel<double>& model, const RestToRest<double>& move,
                                    const MinimumPeakOptions& requested = {});

struct PiecewiseConstantOptimum {
  PiecewiseConstantTorque<double> torque;
  double peak = 0;  ///< [N m]
};

/// The lowest peak over all torques constant on `steps` equal steps of [0, T] that bring the rigid body and every
/// modelled mode (exact zero-order hold, with damping) from rest to rest. A lower bound for every smooth family
/// as steps grows.
/// @throws flexarm::InvalidInput for a bad move or steps < 2 n_e + 2; LpError when CLP fails.
PiecewiseConstantOptimum minimum_peak_piecewise_constant(const ModalModel<double>& model,
                                                         const RestToRest<double>& move, int steps);

struct MinimumTimeOptions {
  double torque_limit = 1;            ///< tau_max [N m], > 0
  SearchOptions search;
  double relative_tolerance = 1e-3;   ///< on T
  double longest = 1e3;               ///< give up above this T [s]
};

struct MinimumTimeResult {
  MinimumPeakResult best;      ///< the plan at the shortest feasible T found
  double duration = 0;         ///< that T [s]
  double shortest_infeasible = 0;  ///< the bracket's lower end: T is within relative_tolerance of it
  double rigid_time = 0;       ///< 2 sqrt(J |theta_f - theta_i| / tau_max)
  int lp_solves = 0;
};

/// The shortest rest-to-rest move under |tau_d| <= tau_max (and the optional rate limit and robustness band),
/// in the smooth family to relative_tolerance on T, or in the steps family exactly (the fewest control periods).
/// @throws flexarm::InvalidInput for tau_max <= 0, equal angles or other bad input; InfeasibleLimits when no T up
///         to `longest` meets the limits (e.g. an unmeetable band or tolerance); LpError when CLP fails.
MinimumTimeResult minimum_time_plan(const ModalModel<double>& model, const Travel<double>& move,
                                    const MinimumTimeOptions& requested);

}  // namespace flexarm::optimization
