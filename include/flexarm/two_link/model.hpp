/// @file
/// The closed-form Lagrangian model of the planar two-link arm with a rigid upper arm and a flexible forearm, after
/// De Luca and Siciliano, "Closed-form dynamic model of planar multilink lightweight robots", IEEE Trans. SMC 21(4),
/// 1991; equations (T1)-(T6) of docs/two_link.md. Coordinates q = (theta1, theta2, delta_1..n): theta1 the upper
/// arm's angle, theta2 the forearm's pinned angle relative to the upper arm (its hub turns by
/// theta2 + sum phi_i'(0) delta_i, the clamped angle of eq. (4)), delta the forearm's modal coordinates in the
/// one-link arm's modes (BeamModes, hub-pinned with the elbow's hub inertia, orthonormal). Kept: every term of the
/// kinetic energy up to first order in delta; dropped: its terms of second order in delta (the forearm's inertia
/// change rho w^2), as the one-link model of eqs. (2)-(3) drops them.
///   M(q) q'' + c(q, q') + K q + D q' = B tau                                                  (T5)
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <optional>
#include <string>

#include "flexarm/beam_modes.hpp"
#include "flexarm/error.hpp"
#include "flexarm/two_link/parameters.hpp"

namespace flexarm::two_link {

/// The state of the two-link arm: the joint angles (theta1, theta2), their rates, delta and delta'.
template <class Scalar = double>
struct TwoLinkState {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Eigen::Matrix<Scalar, 2, 1> angles{Eigen::Matrix<Scalar, 2, 1>::Zero()};
  Eigen::Matrix<Scalar, 2, 1> angle_rates{Eigen::Matrix<Scalar, 2, 1>::Zero()};
  Vector deflection;
  Vector deflection_rate;

  static TwoLinkState rest(const Eigen::Matrix<Scalar, 2, 1>& angles, int modes) {
    TwoLinkState state;
    state.angles = angles;
    state.deflection = Vector::Zero(modes);
    state.deflection_rate = Vector::Zero(modes);
    return state;
  }
  /// q = (theta1, theta2, delta) and q' = (theta1', theta2', delta').
  Vector positions() const { return stacked(angles, deflection); }
  Vector velocities() const { return stacked(angle_rates, deflection_rate); }

 private:
  static Vector stacked(const Eigen::Matrix<Scalar, 2, 1>& joints, const Vector& modes) {
    Vector q(2 + modes.size());
    q << joints, modes;
    return q;
  }
};

}  // namespace flexarm::two_link

namespace flexarm::detail {

/// int_0^l phi and int_0^l x phi of a mode in the bounded form of BeamMode, in closed form (every term bounded).
template <class Scalar>
void mode_moments(const BeamMode<Scalar>& mode, Scalar& integral, Scalar& first_moment) {
  using std::cos;
  using std::exp;
  using std::sin;
  const Scalar beta = mode.beta, b = beta * mode.length, s = sin(b), c = cos(b), e = exp(-b);
  const auto& k = mode.coefficients;
  integral = (k.sin_coefficient * (1 - c) + k.cos_coefficient * s +
              (k.growing_coefficient + k.decaying_coefficient) * (1 - e)) /
             beta;
  first_moment = (k.sin_coefficient * (s - b * c) + k.cos_coefficient * (c + b * s - 1) +
                  k.growing_coefficient * (b - 1 + e) + k.decaying_coefficient * (1 - (1 + b) * e)) /
                 (beta * beta);
}

}  // namespace flexarm::detail

namespace flexarm::two_link {

/// The model's constants and its terms M(q), c(q, q'), K, D, B, the energy and the tip's position.
template <class Scalar = double>
class TwoLinkModel {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector2 = Eigen::Matrix<Scalar, 2, 1>;
  using InputMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, 2>;

  /// The first `modes` forearm modes with damping ratios zeta_i in [0, 1) (none: undamped).
  /// @throws InvalidInput for modes outside 1..max_modes or a damping vector of the wrong size or range;
  ///         NumericalLimit as BeamModes.
  static TwoLinkModel from_arm(const TwoLinkParameters<Scalar>& arm, int modes,
                               const std::optional<Vector>& damping = std::nullopt) {
    return TwoLinkModel(arm, BeamModes<Scalar>(arm.forearm(), modes), damping);
  }

  int modes() const noexcept { return static_cast<int>(frequencies_.size()); }
  /// n + 2, the number of coordinates q.
  int size() const noexcept { return modes() + 2; }
  const TwoLinkParameters<Scalar>& arm() const noexcept { return arm_; }

  /// A = I1 + (m_e + m2) l1^2, the upper arm's inertia about the shoulder with the elbow and the forearm's mass.
  Scalar shoulder_inertia() const noexcept { return shoulder_inertia_; }
  /// J2 = J_e + rho l2^3/3 + Mp l2^2 + Jp, the forearm's inertia about the elbow (the one-link arm's J).
  Scalar forearm_inertia() const noexcept { return forearm_inertia_; }
  /// s2 = rho l2^2/2 + Mp l2, the forearm's first moment of mass about the elbow.
  Scalar forearm_moment() const noexcept { return forearm_moment_; }
  const Vector& frequencies() const noexcept { return frequencies_; }
  /// phi_i'(0): the elbow torque's modal gains (B's last rows) and the hub's slope per delta_i.
  const Vector& input_gains() const noexcept { return input_gains_; }
  /// phi_i(l2): the tip's deflection per delta_i.
  const Vector& tip_values() const noexcept { return tip_values_; }
  /// v_i = int rho phi_i + Mp phi_i(l2): the forearm's linear momentum per delta_i'.
  const Vector& linear_momenta() const noexcept { return linear_momenta_; }
  /// w_i = J_e phi_i'(0) + int rho x phi_i + Mp l2 phi_i(l2) + Jp phi_i'(l2): its angular momentum about the elbow
  /// per delta_i'. Zero for the hub-pinned modes (orthogonal to the rigid rotation); kept so that M is exact.
  const Vector& angular_momenta() const noexcept { return angular_momenta_; }
  const Vector& damping() const noexcept { return damping_; }

  /// (T3) M(q): M11 = A + J2 + 2 g, M12 = J2 + g, M22 = J2, M1d = w + l1 cos(theta2) v, M2d = w, Mdd = I, with
  /// g = l1 (s2 cos theta2 - (v . delta) sin theta2).
  Matrix mass_matrix(const Vector& q) const {
    const Couplings k = couplings(q(1), linear_momenta_.dot(q.tail(modes())), 0, Vector2::Zero());
    Matrix m = Matrix::Identity(size(), size());
    m(0, 0) = shoulder_inertia_ + forearm_inertia_ + 2 * k.g;
    m(0, 1) = m(1, 0) = forearm_inertia_ + k.g;
    m(1, 1) = forearm_inertia_;
    const Vector shoulder_row = angular_momenta_ + l1_ * k.cos * linear_momenta_;
    m.block(0, 2, 1, modes()) = shoulder_row.transpose();
    m.block(2, 0, modes(), 1) = shoulder_row;
    m.block(1, 2, 1, modes()) = angular_momenta_.transpose();
    m.block(2, 1, modes(), 1) = angular_momenta_;
    return m;
  }

  /// (T4) c(q, q') = M'(q) q' - dT/dq, the centrifugal and Coriolis terms:
  ///   c1 = g_2 theta2' (2 theta1' + theta2') - 2 l1 sin(theta2) (v . delta') (theta1' + theta2'),
  ///   c2 = -g_2 theta1'^2,   c_d = l1 sin(theta2) theta1'^2 v,   g_2 = dg/dtheta2 = -l1 (s2 sin + (v . delta) cos).
  Vector velocity_terms(const Vector& q, const Vector& qdot) const {
    const Couplings k =
        couplings(q(1), linear_momenta_.dot(q.tail(modes())), linear_momenta_.dot(qdot.tail(modes())), qdot.head(2));
    Vector terms(size());
    terms(0) = k.c1;
    terms(1) = k.c2;
    terms.tail(modes()) = k.cd * linear_momenta_;
    return terms;
  }

  /// The torques and delta'' that (T5) gives for the joints' accelerations theta'' in the state (theta, theta',
  /// delta, delta'): the inverse dynamics of the underactuated arm, its modal rows solved for delta'' with tau2
  /// from the elbow's row, (I - phi'(0) w^T) delta'' = r (Sherman-Morrison: w = 0 for hub-pinned modes).
  /// With `linearized_elbow`, the same for (T5) linearised at rest at that elbow angle (M there, c = 0).
  struct InverseDynamics {
    Vector2 torque;
    Vector deflection_acceleration;
  };
  InverseDynamics inverse_dynamics(const Vector2& angles, const Vector2& rates, const Vector2& accelerations,
                                   const Vector& deflection, const Vector& deflection_rate,
                                   const std::optional<Scalar>& linearized_elbow = std::nullopt) const {
    const bool linear = linearized_elbow.has_value();
    const Couplings k =
        linear ? couplings(*linearized_elbow, 0, 0, Vector2::Zero())
               : couplings(angles(1), linear_momenta_.dot(deflection), linear_momenta_.dot(deflection_rate), rates);
    const Scalar elbow_rigid = (forearm_inertia_ + k.g) * accelerations(0) + forearm_inertia_ * accelerations(1) + k.c2;
    const Vector shoulder_row = angular_momenta_ + l1_ * k.cos * linear_momenta_;
    const Vector r = (input_gains_ * elbow_rigid - shoulder_row * accelerations(0) -
                      angular_momenta_ * accelerations(1) - k.cd * linear_momenta_)
                         .eval() -
                     elastic_and_damping_forces_of(deflection, deflection_rate);
    InverseDynamics result;
    result.deflection_acceleration =
        r + input_gains_ * (angular_momenta_.dot(r) / (1 - angular_momenta_.dot(input_gains_)));
    result.torque(1) = elbow_rigid + angular_momenta_.dot(result.deflection_acceleration);
    result.torque(0) = (shoulder_inertia_ + forearm_inertia_ + 2 * k.g) * accelerations(0) +
                       (forearm_inertia_ + k.g) * accelerations(1) + shoulder_row.dot(result.deflection_acceleration) +
                       k.c1;
    return result;
  }

  /// K q + D q' (T5): omega_i^2 delta_i + 2 zeta_i omega_i delta_i' in the modal rows, zero in the joints'.
  Vector elastic_and_damping_forces(const Vector& q, const Vector& qdot) const {
    Vector forces = Vector::Zero(size());
    forces.tail(modes()) = elastic_and_damping_forces_of(q.tail(modes()), qdot.tail(modes()));
    return forces;
  }

  /// (T6) B: tau1 on theta1; tau2 on theta2 and, through the hub's slope, phi_i'(0) on delta_i.
  InputMatrix input_matrix() const {
    InputMatrix b = InputMatrix::Zero(size(), 2);
    b(0, 0) = 1;
    b(1, 1) = 1;
    b.col(1).tail(modes()) = input_gains_;
    return b;
  }

  /// q'' of (T5) for the torques tau = (tau1, tau2).
  Vector acceleration(const Vector& q, const Vector& qdot, const Vector2& tau) const {
    const Vector rhs = input_matrix() * tau - velocity_terms(q, qdot) - elastic_and_damping_forces(q, qdot);
    return mass_matrix(q).partialPivLu().solve(rhs);
  }

  /// (T2) T = q'^T M(q) q' / 2.
  Scalar kinetic_energy(const Vector& q, const Vector& qdot) const { return qdot.dot(mass_matrix(q) * qdot) / 2; }
  /// V = sum omega_i^2 delta_i^2 / 2 (orthonormal modes, no gravity in the horizontal plane).
  Scalar potential_energy(const Vector& q) const {
    return (frequencies_.array() * q.tail(modes()).array()).square().sum() / 2;
  }

  /// (T1) the tip p(l2) = l1 e(theta1) + l2 e(alpha) + w(l2) n(alpha), alpha = theta1 + theta2, w(l2) = phi(l2) .
  /// delta, e(a) = (cos a, sin a), n(a) = (-sin a, cos a).
  Vector2 tip_position(const Vector& q) const {
    const Scalar alpha = q(0) + q(1), w = tip_values_.dot(q.tail(modes()));
    const Scalar l2 = arm_.forearm().length();
    return Vector2(l1_ * cos_(q(0)) + l2 * cos_(alpha) - w * sin_(alpha),
                   l1_ * sin_(q(0)) + l2 * sin_(alpha) + w * cos_(alpha));
  }

  /// The elbow motor's angle theta2 + sum phi_i'(0) delta_i (eq. (4) of the forearm), what its encoder reads.
  Scalar elbow_clamped_angle(const Vector& q) const { return q(1) + input_gains_.dot(q.tail(modes())); }

 private:
  TwoLinkModel(const TwoLinkParameters<Scalar>& arm, const BeamModes<Scalar>& beam,
               const std::optional<Vector>& damping)
      : arm_(arm), l1_(arm.upper_arm_length()) {
    const ArmParameters<Scalar>& forearm = arm.forearm();
    const Scalar rho = forearm.linear_density(), l2 = forearm.length(), mp = forearm.payload_mass();
    const Scalar forearm_mass = rho * l2 + mp;
    shoulder_inertia_ = arm.upper_arm_inertia() + (arm.elbow_mass() + forearm_mass) * l1_ * l1_;
    forearm_inertia_ = forearm.total_inertia();
    forearm_moment_ = rho * l2 * l2 / 2 + mp * l2;
    const int n = beam.count();
    frequencies_.resize(n);
    input_gains_.resize(n);
    tip_values_.resize(n);
    linear_momenta_.resize(n);
    angular_momenta_.resize(n);
    const Scalar hub = forearm.hub_inertia() + forearm.rotor_inertia();  // a rigid joint: the rotor turns with the hub
    for (int i = 0; i < n; ++i) {
      Scalar integral{}, first_moment{};
      detail::mode_moments(beam[i], integral, first_moment);
      frequencies_(i) = beam[i].frequency;
      input_gains_(i) = beam[i].base_slope();
      tip_values_(i) = beam[i].tip_value();
      linear_momenta_(i) = rho * integral + mp * beam[i].tip_value();
      angular_momenta_(i) = hub * beam[i].base_slope() + rho * first_moment + mp * l2 * beam[i].tip_value() +
                            forearm.payload_inertia() * beam[i].tip_slope();
    }
    damping_ = damping.value_or(Vector::Zero(n));
    if (damping_.size() != n) detail::throw_size("damping", damping_.size(), std::to_string(n) + " (one per mode)");
    for (int i = 0; i < n; ++i)
      if (!(boost::math::isfinite(damping_(i)) && damping_(i) >= 0 && damping_(i) < 1))
        detail::throw_invalid("damping[" + std::to_string(i + 1) + "]", damping_(i), "[0, 1)");
  }

  // The configuration-dependent scalars of (T3)-(T4) at elbow angle theta2, v . delta, v . delta' and the joint rates.
  struct Couplings {
    Scalar cos, g, c1, c2, cd;  // cos theta2, g, c1, c2 and c_d / v
  };
  Couplings couplings(const Scalar& theta2, const Scalar& v_delta, const Scalar& v_delta_rate,
                      const Vector2& rates) const {
    const Scalar s = sin_(theta2), c = cos_(theta2), w1 = rates(0), w2 = rates(1);
    const Scalar g = l1_ * (forearm_moment_ * c - v_delta * s);
    const Scalar dg = -l1_ * (forearm_moment_ * s + v_delta * c);  // g_2 = dg/dtheta2
    return {c, g, dg * w2 * (2 * w1 + w2) - 2 * l1_ * s * v_delta_rate * (w1 + w2), -dg * w1 * w1, l1_ * s * w1 * w1};
  }
  Vector elastic_and_damping_forces_of(const Vector& delta, const Vector& delta_rate) const {
    return (frequencies_.array().square() * delta.array() +
            2 * damping_.array() * frequencies_.array() * delta_rate.array())
        .matrix();
  }
  static Scalar cos_(const Scalar& x) {
    using std::cos;
    return cos(x);
  }
  static Scalar sin_(const Scalar& x) {
    using std::sin;
    return sin(x);
  }

  TwoLinkParameters<Scalar> arm_;
  Scalar l1_;
  Scalar shoulder_inertia_{}, forearm_inertia_{}, forearm_moment_{};
  Vector frequencies_, input_gains_, tip_values_, linear_momenta_, angular_momenta_, damping_;
};

}  // namespace flexarm::two_link
