/// @file
/// A rest-to-rest plan of the two-link arm (docs/two_link.md): the joints' trajectories (T7), the forearm's
/// deflection integrated along them on the nonlinear model (T5) (or on its linearisation at one elbow angle), and
/// the torques by inverse dynamics, all as functions of time.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>

#include "flexarm/two_link/joint_profile.hpp"
#include "flexarm/two_link/model.hpp"

namespace flexarm::two_link {

/// Everything the plan says at one instant (SI units, angles in rad).
template <class Scalar = double>
struct TwoLinkPlanSample {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
  Scalar time{0};
  Vector2 torque{Vector2::Zero()};                             ///< (tau1, tau2)
  Vector2 angles{Vector2::Zero()};                             ///< (theta1, theta2)
  Vector2 angle_rates{Vector2::Zero()};                        ///< their rates
  Vector2 angle_accelerations{Vector2::Zero()};                ///< their accelerations
  Scalar elbow_clamped_angle{0}, elbow_clamped_angle_rate{0};  ///< theta2 + sum phi_i'(0) delta_i: the elbow motor
  Vector deflection, deflection_rate;                          ///< delta, delta'
  Vector2 tip{Vector2::Zero()};                                ///< the tip's (x, y) [m], (T1)
};

/// The joints' profiles and the deflection along them, integrated by the classical Runge-Kutta method on a uniform
/// grid fine enough that omega_n h <= 0.02 (~1e-11 of the peak deflection over the moves of docs/two_link.md),
/// delta between the nodes by quintic Hermite interpolation of delta, delta', delta''.
template <class Scalar = double>
class TwoLinkPlan {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// Integrates the deflection from rest along the profiles; `linearized_elbow`: on (T5) linearised there.
  TwoLinkPlan(const TwoLinkModel<Scalar>& model, Scalar duration, const std::array<JointProfile<Scalar>, 2>& joints,
              const std::optional<Scalar>& linearized_elbow = std::nullopt)
      : model_(model), duration_(duration), joints_(joints), linearized_elbow_(linearized_elbow) {
    using std::ceil;
    const int n = model.modes();
    const Scalar omega_max = model.frequencies()(n - 1);
    steps_ = std::max(200, static_cast<int>(ceil(omega_max * duration / Scalar(0.02))));
    step_ = duration / steps_;
    nodes_ = Matrix::Zero(3 * n, steps_ + 1);  // rows: delta, delta', delta''
    Vector x = Vector::Zero(2 * n);
    const auto rate = [&](const Scalar& t, const Vector& state) {
      Vector derivative(2 * n);
      derivative.head(n) = state.tail(n);
      derivative.tail(n) = dynamics(t, state.head(n), state.tail(n)).deflection_acceleration;
      return derivative;
    };
    for (int k = 0; k <= steps_; ++k) {
      const Scalar t = k * step_;
      const Vector slope = rate(t, x);
      nodes_.col(k) << x, slope.tail(n);
      if (k == steps_) break;
      const Vector k2 = rate(t + step_ / 2, x + step_ / 2 * slope);
      const Vector k3 = rate(t + step_ / 2, x + step_ / 2 * k2);
      const Vector k4 = rate(t + step_, x + step_ * k3);
      x += step_ / 6 * (slope + 2 * k2 + 2 * k3 + k4);
    }
  }

  Scalar duration() const noexcept { return duration_; }
  const TwoLinkModel<Scalar>& model() const noexcept { return model_; }
  const std::array<JointProfile<Scalar>, 2>& joints() const noexcept { return joints_; }
  /// The elbow angle of the linearised model the plan was made on; empty: the nonlinear model.
  const std::optional<Scalar>& linearized_elbow() const noexcept { return linearized_elbow_; }
  int integration_steps() const noexcept { return steps_; }
  /// delta(T) and delta'(T), what the planner drives to zero.
  Vector end_deflection() const { return nodes_.col(steps_).head(model_.modes()); }
  Vector end_deflection_rate() const { return nodes_.col(steps_).segment(model_.modes(), model_.modes()); }
  /// max over the grid of omega_i |delta_i|: the scale of the end conditions.
  Scalar peak_modal_velocity_scale() const {
    const int n = model_.modes();
    return (nodes_.topRows(n).cwiseAbs().array().colwise() * model_.frequencies().array()).maxCoeff();
  }
  /// Newton's iterations on the nonlinear end conditions (0 for a plan on the linearised model) and the final
  /// relative residual, set by the planner.
  int newton_iterations() const noexcept { return iterations_; }
  Scalar end_residual() const noexcept { return residual_; }
  void set_convergence(int iterations, Scalar residual) {
    iterations_ = iterations;
    residual_ = residual;
  }

  /// The plan at time t; outside [0, T] the rest state at the nearer end, with zero torque.
  TwoLinkPlanSample<Scalar> evaluate(Scalar t) const {
    TwoLinkPlanSample<Scalar> s;
    s.time = t;
    const int n = model_.modes();
    const Scalar inside = t < 0 ? Scalar(0) : (t > duration_ ? duration_ : t);
    for (int j = 0; j < 2; ++j) {
      const auto joint = joints_[static_cast<std::size_t>(j)].evaluate(inside);
      s.angles(j) = joint[0];
      s.angle_rates(j) = joint[1];
      s.angle_accelerations(j) = joint[2];
    }
    interpolate(inside, s.deflection, s.deflection_rate);
    if (t > 0 && t < duration_) s.torque = dynamics(t, s.deflection, s.deflection_rate).torque;
    Vector q(n + 2), qdot(n + 2);
    q << s.angles, s.deflection;
    qdot << s.angle_rates, s.deflection_rate;
    s.elbow_clamped_angle = model_.elbow_clamped_angle(q);
    s.elbow_clamped_angle_rate = model_.elbow_clamped_angle(qdot);
    s.tip = model_.tip_position(q);
    return s;
  }

 private:
  typename TwoLinkModel<Scalar>::InverseDynamics dynamics(const Scalar& t, const Vector& delta,
                                                          const Vector& delta_rate) const {
    Vector2 angles, rates, accelerations;
    for (int j = 0; j < 2; ++j) {
      const auto joint = joints_[static_cast<std::size_t>(j)].evaluate(t);
      angles(j) = joint[0];
      rates(j) = joint[1];
      accelerations(j) = joint[2];
    }
    return model_.inverse_dynamics(angles, rates, accelerations, delta, delta_rate, linearized_elbow_);
  }

  // Quintic Hermite on the node interval holding t: exact for delta, delta', delta'' at both nodes.
  void interpolate(const Scalar& t, Vector& delta, Vector& delta_rate) const {
    using std::floor;
    const int n = model_.modes();
    int k = static_cast<int>(floor(t / step_));
    k = std::min(std::max(k, 0), steps_ - 1);
    const Scalar h = step_, u = (t - k * step_) / h, u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
    const auto a = nodes_.col(k), b = nodes_.col(k + 1);
    const Scalar h0 = 1 - 10 * u3 + 15 * u4 - 6 * u5, h1 = u - 6 * u3 + 8 * u4 - 3 * u5,
                 h2 = (u2 - 3 * u3 + 3 * u4 - u5) / 2, g0 = 10 * u3 - 15 * u4 + 6 * u5, g1 = -4 * u3 + 7 * u4 - 3 * u5,
                 g2 = (u3 - 2 * u4 + u5) / 2;
    const Scalar d_h0 = -30 * u2 + 60 * u3 - 30 * u4, d_h1 = 1 - 18 * u2 + 32 * u3 - 15 * u4,
                 d_h2 = (2 * u - 9 * u2 + 12 * u3 - 5 * u4) / 2, d_g0 = -d_h0, d_g1 = -12 * u2 + 28 * u3 - 15 * u4,
                 d_g2 = (3 * u2 - 8 * u3 + 5 * u4) / 2;
    delta = h0 * a.head(n) + h * h1 * a.segment(n, n) + h * h * h2 * a.tail(n) + g0 * b.head(n) +
            h * g1 * b.segment(n, n) + h * h * g2 * b.tail(n);
    delta_rate = (d_h0 * a.head(n) + d_g0 * b.head(n)) / h + d_h1 * a.segment(n, n) + h * d_h2 * a.tail(n) +
                 d_g1 * b.segment(n, n) + h * d_g2 * b.tail(n);
  }

  TwoLinkModel<Scalar> model_;
  Scalar duration_;
  std::array<JointProfile<Scalar>, 2> joints_;
  std::optional<Scalar> linearized_elbow_;
  int steps_ = 0;
  Scalar step_{};
  Matrix nodes_;
  int iterations_ = 0;
  Scalar residual_{};
};

}  // namespace flexarm::two_link
