/// @file
/// flexarm's profiles and the input-shaping baselines side by side on one arm and one move (docs/optimization.md, flexarm against
/// input shaping): per method, the move time under a torque limit tau_max (or the peak torque for a given T), the
/// RMS torque, the ratio of the peak to the rigid floor 4 J |dtheta| / T^2, and the residual vibration after the
/// move on the nominal plant and with every plant frequency off by a relative error (input gains unchanged).
///
/// Residual vibration of mode i: the amplitude A_i = sqrt(delta_i^2 + (delta_i' / omega)^2) after the move, by the
/// exact (Duhamel) response of the undamped mode, |phi_i'(0)| |int tau(t) e^(-i omega t) dt| / omega
/// (residual_vibration.hpp, on 400 panels that end at every breakpoint: relative error ~1e-13). It is reported as a
/// percentage of the envelope of what the unshaped rigid bang-bang under tau_ref leaves on the same plant,
/// 4 tau_ref |phi_i'(0)| / omega^2 at the plant's own frequency omega = omega_i (1 + e) (unshaped_envelope():
/// Singer-Seering's percentage vibration), worst mode; tau_ref = tau_max, or 4 J |dtheta| / T^2 for a given T. The model's damping is not used in the residual (the paper's arm is undamped).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/bang_coast_bang.hpp"
#include "flexarm/input_shaping.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/optimization/minimum_peak.hpp"

namespace flexarm::optimization {

/// The methods compare_methods() sets side by side.
enum class ComparedMethod {
  polynomial,           ///< the paper's plan, degree 4 n_e + 7 (19 for n_e = 3)
  low_degree,           ///< the paper's plan, degree 4 n_e + 5
  robust_polynomial,    ///< the paper's robust plan, m = 2
  bang_coast_bang,      ///< plan_bang_coast_bang() with its defaults
  minimum_peak,         ///< minimum_peak_plan() at T (for tau_max: the same LP as minimum_time)
  minimum_time,         ///< minimum_time_plan() (for a given T: the same LP as minimum_peak)
  robust_minimum_time,  ///< minimum_time_plan() (minimum_peak_plan() for a given T) with CompareOptions::band
  zv,
  zvd,
  ei  ///< the shaped rigid bang-bang (shaped_bang_bang())
};

/// The ten methods in the table's order.
const std::vector<ComparedMethod>& all_methods();
/// "polynomial", "low-degree", "robust-m2", "bang-coast-bang", "minimum-peak", "minimum-time",
/// "robust-minimum-time", "zv", "zvd", "ei".
std::string method_key(ComparedMethod method);
/// A label for people, with the degree for n_e modes ("19th-degree polynomial").
std::string method_label(ComparedMethod method, int modes);
/// @throws flexarm::InvalidInput for an unknown key.
ComparedMethod method_from_key(const std::string& key);

struct CompareOptions {
  std::optional<double> torque_limit;  ///< tau_max [N m]: each method's shortest move under it
  std::optional<double> duration;      ///< T [s]: each method's peak for a move of this duration (exactly one of two)
  std::vector<ComparedMethod> methods = all_methods();
  /// The table's frequency errors (each reported as the worse of +e and -e).
  std::vector<double> frequency_errors{0.05, 0.10, 0.20};
  /// The curves' frequency errors (default -30 % .. +30 % in steps of 1 %).
  std::vector<double> curve_errors;
  /// The family the three optimised methods are sought in (smooth: the grid LP on 32 intervals, docs/optimization.md's
  /// numbers; steps: the torque held over each period of control_rate [Hz], docs/optimal_profiles.md) and their
  /// limits; its robustness is not read: minimum peak and minimum time take none, robust minimum time the band and
  /// tolerance below.
  SearchOptions search = [] {
    SearchOptions s;
    s.family.method = SmoothMethod::grid;
    s.family.intervals = 32;
    return s;
  }();
  /// Robust minimum time: band and tolerance, the latter as a fraction of the unshaped bang-bang's envelope under
  /// tau_ref (unshaped_bang_bang_tolerance()).
  double band = 0.15;
  double tolerance = 0.05;
  int band_samples = 9;
  BangCoastBangOptions bang_coast_bang;
  double shaper_tolerance = kDefaultShaperTolerance;  ///< EI's V
};

struct MethodResult {
  ComparedMethod method = ComparedMethod::polynomial;
  std::string key, label;
  double duration = 0;     ///< T [s]
  double peak = 0;         ///< max |tau| [N m]
  double rms = 0;          ///< sqrt(1/T int tau^2) [N m]
  double floor_ratio = 0;  ///< peak / (4 J |dtheta| / T^2)
  double residual = 0;     ///< nominal plant [% of the unshaped envelope, worst mode]
  std::vector<double> residual_at;  ///< per CompareOptions::frequency_errors (worse sign) [%]
  std::vector<double> curve;        ///< per Comparison::curve_errors [%]
  int lp_solves = 0;
  double seconds = 0;  ///< time spent computing this method [s]
};

struct Comparison {
  bool given_torque = true;    ///< true: tau_max given, durations compared; false: T given, peaks compared
  double torque_limit = 0;     ///< tau_max (given_torque) [N m]
  double duration = 0;         ///< T (!given_torque) [s]
  double reference_torque = 0; ///< tau_ref of the residual percentages [N m]
  double travel = 0;           ///< theta_f - theta_i [rad]
  double rigid_time = 0;       ///< 2 sqrt(J |dtheta| / tau_max) (given_torque)
  std::vector<double> frequency_errors, curve_errors;
  std::vector<MethodResult> methods;
};

/// The comparison on `model` for the move (of each method's own duration under CompareOptions::torque_limit, or of
/// CompareOptions::duration).
/// @throws flexarm::InvalidInput for bad options (neither or both of torque_limit and duration, a non-positive
///         value, equal angles); InfeasibleLimits when an optimised method cannot meet its limits (e.g. a T shorter
///         than a shaper's own duration is reported by that method only: see MethodResult); LpError from CLP.
Comparison compare_methods(const ModalModel<double>& model, const Travel<double>& move,
                           const CompareOptions& options);

/// The residual (percent of the unshaped envelope under reference_torque, worst mode) of a torque history on
/// [0, duration] on the plant with every frequency scaled by (1 + frequency_error).
double residual_percent(const ModalModel<double>& model, const std::function<double(double)>& torque,
                        double duration, const std::vector<double>& breaks, double reference_torque,
                        double frequency_error);

/// "Equal robustness" (docs/optimization.md, flexarm against input shaping): the band the shaped bang-bang achieves on this arm,
/// the largest +-band (to 0.1 %) over which its residual stays <= `tolerance` (fraction of the unshaped envelope)
/// in every mode, and the robust minimum-time move with that band and tolerance.
struct MatchedRobustness {
  ShaperType shaper = ShaperType::zvd;
  double band = 0;              ///< the shaper's band (relative frequency error)
  double tolerance = 0;         ///< fraction of the unshaped envelope
  double shaper_duration = 0;   ///< the shaped bang-bang's move time [s]
  double robust_duration = 0;   ///< the robust minimum-time move's [s]
  double robust_worst = 0;      ///< its worst residual over the band on a dense check [fraction of the envelope]
  int lp_solves = 0;
};

/// For the move under torque_limit; the shaper sees its travel only.
/// @throws as minimum_time_plan().
MatchedRobustness matched_robustness(const ModalModel<double>& model, const Travel<double>& move,
                                     double torque_limit, ShaperType shaper,
                                     const ProfileFamily& family = CompareOptions{}.search.family,
                                     double tolerance = 0.05, int band_samples = 9);

}  // namespace flexarm::optimization
