/// @file
/// Input-shaping baselines (Singer & Seering): ZV, ZVD and EI shapers per mode, convolved over the modes, and the
/// rigid-body bang-bang torque they shape. This is what motion-control firmware does without a model of the arm
/// beyond its frequencies; flexarm's plans are compared against it (flexarm::optimization::compare_methods).
///
/// A shaper is a train of impulses A_j delta(t - t_j) with sum A_j = 1, A_j > 0; convolved with a command it
/// leaves the rigid motion's end point unchanged, lengthens the move by its duration, and multiplies the residual
/// vibration of a mode (omega, zeta) by the percentage vibration
///   V(omega, zeta) = e^(-zeta omega t_n) | sum_j A_j e^(zeta omega t_j) e^(i omega_d t_j) |,  omega_d = omega sqrt(1 - zeta^2).
/// With K = exp(-zeta pi / sqrt(1 - zeta^2)) and half a damped period t_h = pi / omega_d:
///   ZV:  A = (1, K) / (1 + K),                    t = (0, t_h)
///   ZVD: A = (1, 2K, K^2) / (1 + K)^2,            t = (0, t_h, 2 t_h)
///   EI:  A = ((1+V)/4, (1-V)/2 K, (1+V)/4 K^2)/sum, t = (0, t_h, 2 t_h)   (exact for zeta = 0: V(omega) = V at the
///        design frequency, with its maximum there and two zeros either side; an approximation for zeta > 0).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/fpclassify.hpp>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"

namespace flexarm {

enum class ShaperType { zv, zvd, ei };

inline const char* shaper_name(ShaperType type) {
  switch (type) {
    case ShaperType::zv: return "ZV";
    case ShaperType::zvd: return "ZVD";
    case ShaperType::ei: return "EI";
  }
  return "?";
}

template <class Scalar = double>
struct Impulse {
  Scalar time{0};
  Scalar amplitude{1};
};

/// A train of impulses with positive amplitudes summing to 1, sorted in time, the first at t = 0.
template <class Scalar = double>
class InputShaper {
 public:
  /// The identity: one unit impulse at 0.
  InputShaper() : impulses_{Impulse<Scalar>{Scalar(0), Scalar(1)}} {}

  /// @throws InvalidInput when there is no impulse, a time is negative or not finite, or an amplitude is not > 0.
  explicit InputShaper(std::vector<Impulse<Scalar>> impulses) : impulses_(std::move(impulses)) {
    detail::require(!impulses_.empty(), "impulses", 0, "at least one impulse");
    for (const auto& impulse : impulses_) {
      detail::require(boost::math::isfinite(impulse.time) && impulse.time >= 0, "impulse time", impulse.time,
                      "a finite time >= 0 [s]");
      detail::require(boost::math::isfinite(impulse.amplitude) && impulse.amplitude > 0, "impulse amplitude",
                      impulse.amplitude, "a finite value > 0");
    }
    std::sort(impulses_.begin(), impulses_.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
    // Merge coincident impulses, normalise the sum to 1.
    std::vector<Impulse<Scalar>> merged;
    Scalar total(0);
    for (const auto& impulse : impulses_) {
      total += impulse.amplitude;
      if (!merged.empty() && impulse.time - merged.back().time <= Scalar(1e-12) * (1 + impulse.time))
        merged.back().amplitude += impulse.amplitude;
      else
        merged.push_back(impulse);
    }
    for (auto& impulse : merged) impulse.amplitude /= total;
    impulses_ = std::move(merged);
  }

  const std::vector<Impulse<Scalar>>& impulses() const noexcept { return impulses_; }
  /// The time of the last impulse: how much the shaper lengthens a move.
  Scalar duration() const noexcept { return impulses_.back().time; }

  /// The shaper that applies this one and then `other` (all pairwise sums of times, products of amplitudes).
  InputShaper convolve(const InputShaper& other) const {
    std::vector<Impulse<Scalar>> product;
    for (const auto& a : impulses_)
      for (const auto& b : other.impulses_) product.push_back({a.time + b.time, a.amplitude * b.amplitude});
    return InputShaper(std::move(product));
  }

  /// Singer-Seering's percentage vibration V(omega, zeta): the residual of a shaped command relative to the
  /// unshaped one, for a mode of frequency omega [rad/s] and damping ratio zeta.
  Scalar residual_ratio(const Scalar& omega, const Scalar& zeta = Scalar(0)) const {
    using std::exp;
    using std::sqrt;
    const Scalar damped = omega * sqrt(1 - zeta * zeta);
    const Scalar end = duration();
    std::complex<Scalar> sum(0, 0);
    for (const auto& impulse : impulses_)
      sum += impulse.amplitude * exp(-zeta * omega * (end - impulse.time)) *
             std::polar(Scalar(1), damped * impulse.time);
    return std::abs(sum);
  }

 private:
  std::vector<Impulse<Scalar>> impulses_;
};

namespace detail {
template <class Scalar>
void validate_shaper_mode(const Scalar& omega, const Scalar& zeta) {
  require(boost::math::isfinite(omega) && omega > 0, "frequency", omega, "a finite value > 0 [rad/s]");
  require(boost::math::isfinite(zeta) && zeta >= 0 && zeta < 1, "damping", zeta, "[0, 1)");
}
}  // namespace detail

/// The EI shaper's usual tolerance: 5 % residual vibration at the design frequency.
constexpr double kDefaultShaperTolerance = 0.05;

/// The ZV, ZVD or EI shaper of one mode (omega [rad/s], damping ratio zeta); `tolerance` V applies to EI only.
/// @throws InvalidInput for omega not finite and > 0, zeta outside [0, 1), tolerance outside (0, 1).
template <class Scalar = double>
InputShaper<Scalar> make_shaper(ShaperType type, const Scalar& omega, const Scalar& zeta = Scalar(0),
                                const Scalar& tolerance = Scalar(kDefaultShaperTolerance)) {
  using std::exp;
  using std::sqrt;
  detail::validate_shaper_mode(omega, zeta);
  const Scalar root = sqrt(1 - zeta * zeta);
  const Scalar K = exp(-zeta * boost::math::constants::pi<Scalar>() / root);
  const Scalar half = boost::math::constants::pi<Scalar>() / (omega * root);
  switch (type) {
    case ShaperType::zv: return InputShaper<Scalar>({{Scalar(0), Scalar(1)}, {half, K}});
    case ShaperType::zvd: return InputShaper<Scalar>({{Scalar(0), Scalar(1)}, {half, 2 * K}, {2 * half, K * K}});
    case ShaperType::ei:
      detail::require(boost::math::isfinite(tolerance) && tolerance > 0 && tolerance < 1, "tolerance", tolerance,
                      "a residual fraction in (0, 1)");
      return InputShaper<Scalar>({{Scalar(0), (1 + tolerance) / 4},
                                  {half, (1 - tolerance) / 2 * K},
                                  {2 * half, (1 + tolerance) / 4 * K * K}});
  }
  throw InvalidInput("shaper", "unknown shaper type");
}

/// One shaper per mode of the model, convolved: every mode's residual is multiplied by its own shaper's V (and by
/// the others', all <= 1). The duration is the sum of the per-mode durations.
template <class Scalar, int Modes>
InputShaper<Scalar> shaper_for_modes(const ModalModel<Scalar, Modes>& model, ShaperType type,
                                     const Scalar& tolerance = Scalar(kDefaultShaperTolerance)) {
  InputShaper<Scalar> shaper;
  for (int i = 0; i < model.modes(); ++i)
    shaper = shaper.convolve(make_shaper(type, model.frequencies()(i), model.damping()(i), tolerance));
  return shaper;
}

/// A piecewise-constant torque: `levels[k]` on [times[k], times[k+1]), zero before times.front() = 0 and after
/// times.back(). The rigid bang-bang torque, its shaped versions, and the zero-order-hold LP's answer.
template <class Scalar = double>
class PiecewiseConstantTorque {
 public:
  PiecewiseConstantTorque() = default;
  /// @throws InvalidInput unless times has levels.size() + 1 finite, non-decreasing entries from 0.
  PiecewiseConstantTorque(std::vector<Scalar> times, std::vector<Scalar> levels)
      : times_(std::move(times)), levels_(std::move(levels)) {
    if (times_.size() != levels_.size() + 1)
      detail::throw_size("times", static_cast<long long>(times_.size()),
                         std::to_string(levels_.size() + 1) + " (one more than the levels)");
    detail::require(times_.front() == 0, "times[1]", times_.front(), "0");
    for (std::size_t k = 1; k < times_.size(); ++k)
      detail::require(boost::math::isfinite(times_[k]) && times_[k] >= times_[k - 1],
                      "times[" + std::to_string(k + 1) + "]", times_[k], "finite and non-decreasing");
  }

  const std::vector<Scalar>& times() const noexcept { return times_; }
  const std::vector<Scalar>& levels() const noexcept { return levels_; }
  Scalar duration() const noexcept { return times_.empty() ? Scalar(0) : times_.back(); }

  /// tau(t) [N m]; zero outside [0, duration()).
  Scalar operator()(const Scalar& t) const noexcept {
    if (levels_.empty() || !(t >= 0 && t < times_.back())) return Scalar(0);
    const auto k = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
    return levels_[static_cast<std::size_t>(k)];
  }

  Scalar peak() const noexcept {
    using std::abs;
    Scalar peak(0);
    for (const auto& level : levels_) peak = std::max(peak, Scalar(abs(level)));
    return peak;
  }

  /// sqrt(1/duration int tau^2 dt).
  Scalar rms() const noexcept {
    using std::sqrt;
    Scalar sum(0);
    for (std::size_t k = 0; k < levels_.size(); ++k) sum += levels_[k] * levels_[k] * (times_[k + 1] - times_[k]);
    return duration() > 0 ? Scalar(sqrt(sum / duration())) : Scalar(0);
  }

  /// The same command convolved with a shaper: sum_j A_j tau(t - t_j).
  PiecewiseConstantTorque shaped(const InputShaper<Scalar>& shaper) const {
    std::vector<Scalar> times;
    for (const auto& impulse : shaper.impulses())
      for (const auto& t : times_) times.push_back(t + impulse.time);
    std::sort(times.begin(), times.end());
    std::vector<Scalar> unique{times.front()};
    for (const auto& t : times)
      if (t - unique.back() > Scalar(1e-12) * (1 + t)) unique.push_back(t);
    std::vector<Scalar> levels;
    for (std::size_t k = 0; k + 1 < unique.size(); ++k) {
      const Scalar middle = (unique[k] + unique[k + 1]) / 2;
      Scalar level(0);
      for (const auto& impulse : shaper.impulses()) level += impulse.amplitude * (*this)(middle - impulse.time);
      levels.push_back(level);
    }
    return PiecewiseConstantTorque(std::move(unique), std::move(levels));
  }

 private:
  std::vector<Scalar> times_;
  std::vector<Scalar> levels_;
};

/// 2 sqrt(J |theta_f - theta_i| / tau_max): the shortest rest-to-rest time of the rigid body under |tau| <= tau_max.
/// @throws InvalidInput when tau_max is not finite and > 0 or J is not finite and > 0.
template <class Scalar>
Scalar rigid_bang_bang_time(const Scalar& inertia, const Scalar& travel, const Scalar& torque_limit) {
  using std::abs;
  using std::sqrt;
  detail::require(boost::math::isfinite(torque_limit) && torque_limit > 0, "torque_limit", torque_limit,
                  "a finite value > 0 [N m]");
  detail::require(boost::math::isfinite(inertia) && inertia > 0, "total_inertia", inertia, "a finite value > 0");
  detail::require(boost::math::isfinite(travel), "travel", travel, "a finite angle [rad]");
  return 2 * sqrt(inertia * abs(travel) / torque_limit);
}

/// The rigid body's time-optimal torque: +tau_max for half of rigid_bang_bang_time(), then -tau_max (signs follow
/// the travel). It leaves every flexible mode vibrating.
template <class Scalar>
PiecewiseConstantTorque<Scalar> rigid_bang_bang(const Scalar& inertia, const Scalar& travel,
                                                const Scalar& torque_limit) {
  const Scalar T = rigid_bang_bang_time(inertia, travel, torque_limit);
  const Scalar level = travel >= 0 ? torque_limit : -torque_limit;
  if (travel == 0) return PiecewiseConstantTorque<Scalar>({Scalar(0)}, {});
  return PiecewiseConstantTorque<Scalar>({Scalar(0), T / 2, T}, {level, -level});
}

/// The rigid bang-bang torque under tau_max shaped by one `type` shaper per mode of the model (convolved):
/// peak tau_max, rest-to-rest for the rigid body, each modelled mode left at V_i(omega_i) of the unshaped residual.
template <class Scalar, int Modes>
PiecewiseConstantTorque<Scalar> shaped_bang_bang(const ModalModel<Scalar, Modes>& model, const Scalar& travel,
                                                 const Scalar& torque_limit, ShaperType type,
                                                 const Scalar& tolerance = Scalar(kDefaultShaperTolerance)) {
  return rigid_bang_bang(model.total_inertia(), travel, torque_limit)
      .shaped(shaper_for_modes(model, type, tolerance));
}

}  // namespace flexarm
