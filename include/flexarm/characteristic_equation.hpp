/// @file
/// The characteristic equation of paper Sect. II, whose positive roots b_i = beta_i l give the eigenfrequencies
/// omega_i = beta_i^2 sqrt(EI/rho) (found by characteristic_roots.hpp), for the paper's rigid joint and for an
/// elastic joint (docs/elastic_joint.md).
///
/// Everything is in dimensionless form, b = beta l, with
///   m = Mp/(rho l), j0 = J0/(rho l^3), jp = Jp/(rho l^3),
/// and the equation is divided by cosh(b) and by a positive polynomial (see characteristic_function), so that it
/// neither overflows nor cancels for high modes.
#pragma once

#include <cmath>
#include <limits>

#include "flexarm/arm_parameters.hpp"

namespace flexarm {
namespace detail {

/// The arm in units of rho and l (Sect. II's boundary conditions divided by EI and scaled by l).
/// With an elastic joint (docs/elastic_joint.md) also r = I_R/(rho l^3) and kappa = k l/EI; the rotor then acts on
/// the hub as the frequency-dependent inertia j_eff(b) = j0 + r kappa/(kappa - r b^4) (hub_weight below).
template <class Scalar>
struct DimensionlessArm {
  Scalar hub;              ///< j0 = J0/(rho l^3); with a rigid joint (J0 + I_R)/(rho l^3)
  Scalar payload_mass;     ///< m = Mp/(rho l)
  Scalar payload_inertia;  ///< jp = Jp/(rho l^3)
  Scalar rotor{0};         ///< r = I_R/(rho l^3), elastic joint only
  Scalar joint{0};         ///< kappa = k l/EI, elastic joint only
  bool elastic{false};

  explicit DimensionlessArm(const ArmParameters<Scalar>& arm) {
    const Scalar rho_l = arm.linear_density() * arm.length();
    const Scalar rho_l3 = rho_l * arm.length() * arm.length();
    elastic = arm.has_elastic_joint();
    hub = (elastic ? arm.hub_inertia() : Scalar(arm.hub_inertia() + arm.rotor_inertia())) / rho_l3;
    payload_mass = arm.payload_mass() / rho_l;
    payload_inertia = arm.payload_inertia() / rho_l3;
    if (elastic) {
      rotor = arm.rotor_inertia() / rho_l3;
      joint = arm.joint_stiffness() * arm.length() / arm.flexural_rigidity();
    }
  }
  /// J/(rho l^3) = j0 + r + 1/3 + jp + m.
  Scalar total_inertia() const { return hub + rotor + Scalar(1) / 3 + payload_inertia + payload_mass; }
  /// The same arm with the rigid hub inertia j (the parts of the equation that are linear in it).
  DimensionlessArm with_rigid_hub(const Scalar& j) const {
    DimensionlessArm copy = *this;
    copy.hub = j;
    copy.rotor = 0;
    copy.joint = 0;
    copy.elastic = false;
    return copy;
  }
};

/// The equation is affine in the hub's inertia, F = F_0 + j F_1; the rotor behind the spring makes it
/// j_eff(b) = j0 + r kappa/(kappa - r b^4). Multiplied by kappa - r b^4 to remove the pole (the rotor's own
/// frequency): F_el = (kappa - r b^4) F_0 + (j0 (kappa - r b^4) + r kappa) F_1, i.e. the weights of F_0 and F_1.
template <class Scalar>
struct HubWeights {
  Scalar free;      ///< kappa - r b^4
  Scalar per_hub;   ///< j0 (kappa - r b^4) + r kappa = j_eff (kappa - r b^4)
  Scalar positive;  ///< kappa + r b^4, the weight of F_0 in the scale
};

template <class Scalar>
HubWeights<Scalar> hub_weights(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  const Scalar rotor_term = arm.rotor * b * b * b * b;
  const Scalar free = arm.joint - rotor_term;
  return {free, arm.hub * free + arm.rotor * arm.joint, arm.joint + rotor_term};
}

/// j_eff b^3, the hub's weight in the boundary condition psi''(0) + j_eff b^3 psi'(0) = 0 (j0 b^3 when rigid);
/// infinite exactly at the rotor's frequency.
template <class Scalar>
Scalar hub_weight(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  const Scalar b3 = b * b * b;
  if (!arm.elastic) return arm.hub * b3;
  const HubWeights<Scalar> w = hub_weights(arm, b);
  return w.per_hub / w.free * b3;
}

/// cos(b) sinh(b) - sin(b) cosh(b) = sum_{j>=1} (-4)^j b^{4j-1}/(4j-1)!, for small b where the direct form
/// cancels (its value is -2b^3/3 + ...).
template <class Scalar>
Scalar cos_sinh_minus_sin_cosh_series(const Scalar& b) {
  using std::abs;
  const Scalar b4 = b * b * b * b;
  Scalar term = -Scalar(4) * b * b * b / 6, sum = term;
  for (int j = 1; j < 200 && abs(term) > std::numeric_limits<Scalar>::epsilon() * abs(sum); ++j) {
    const Scalar k = Scalar(4 * j);
    term *= -4 * b4 / (k * (k + 1) * (k + 2) * (k + 3));
    sum += term;
  }
  return sum;
}

/// 1 - cos(b) cosh(b) = sum_{j>=1} -(-4)^j b^{4j}/(4j)!, for small b (value b^4/6 + ...).
template <class Scalar>
Scalar one_minus_cos_cosh_series(const Scalar& b) {
  using std::abs;
  const Scalar b4 = b * b * b * b;
  Scalar term = b4 / 6, sum = term;
  for (int j = 1; j < 200 && abs(term) > std::numeric_limits<Scalar>::epsilon() * abs(sum); ++j) {
    const Scalar k = Scalar(4 * j);
    term *= -4 * b4 / ((k + 1) * (k + 2) * (k + 3) * (k + 4));
    sum += term;
  }
  return sum;
}

/// The positive polynomial that makes the scaled characteristic function O(1):
/// 1 + 2 m b + (2 jp + j0) b^3 + m (j0 + jp) b^4 + j0 jp b^6 + j0 jp m b^7 (the weights of its terms).
template <class Scalar>
Scalar characteristic_scale(const DimensionlessArm<Scalar>& arm, const Scalar& b);

/// S_1, the part of characteristic_scale per unit hub inertia: b^3 + m b^4 + jp b^6 + jp m b^7.
template <class Scalar>
Scalar characteristic_scale_per_hub(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  const Scalar m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  return b3 + m * b4 + jp * b6 + jp * m * b7;
}

/// With an elastic joint: (kappa + r b^4) S_0 + (j0 (kappa + r b^4) + r kappa) S_1, positive, and the weights of
/// F_0 and F_1 bounded by those of S_0 and S_1.
template <class Scalar>
Scalar elastic_characteristic_scale(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  const HubWeights<Scalar> w = hub_weights(arm, b);
  return w.positive * characteristic_scale(arm.with_rigid_hub(Scalar(0)), b) +
         (arm.hub * w.positive + arm.rotor * arm.joint) * characteristic_scale_per_hub(arm, b);
}

template <class Scalar>
Scalar characteristic_scale(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  if (arm.elastic) return elastic_characteristic_scale(arm, b);
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  return 1 + 2 * m * b + (2 * jp + j0) * b3 + m * (j0 + jp) * b4 + j0 * jp * b6 + j0 * jp * m * b7;
}

/// sin, cos and the cosh-divided hyperbolic terms at b: t = tanh b, e = sech b, and c t - s, e - c, taken from their
/// series below b = 1 where they cancel.
template <class Scalar>
struct CharacteristicTerms {
  Scalar s, c, t, e, c_t_minus_s, e_minus_c;

  explicit CharacteristicTerms(const Scalar& b) {
    using std::cos;
    using std::cosh;
    using std::exp;
    using std::sin;
    using std::tanh;
    // In the body, not the initialiser list: the using-declarations let multiprecision types find their sin by ADL.
    // cppcheck-suppress useInitializationList
    s = sin(b);
    c = cos(b);
    if (b < 1) {
      const Scalar ch = cosh(b);
      t = tanh(b);
      e = 1 / ch;
      c_t_minus_s = cos_sinh_minus_sin_cosh_series(b) / ch;
      e_minus_c = one_minus_cos_cosh_series(b) / ch;
    } else {
      const Scalar x = exp(-b), q = x * x;
      t = (1 - q) / (1 + q);
      e = 2 * x / (1 + q);
      c_t_minus_s = c * t - s;
      e_minus_c = e - c;
    }
  }
};

/// The rigid-joint characteristic equation divided by cosh(b), unscaled (see characteristic_function).
template <class Scalar>
Scalar rigid_characteristic(const DimensionlessArm<Scalar>& arm, const CharacteristicTerms<Scalar>& terms,
                            const Scalar& b) {
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar &s = terms.s, &c = terms.c, &t = terms.t, &e = terms.e;
  const Scalar &c_t_minus_s = terms.c_t_minus_s, &e_minus_c = terms.e_minus_c;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  return c_t_minus_s - 2 * m * b * s * t - 2 * jp * b3 * c - j0 * b3 * (e + c) - m * (j0 + jp) * b4 * c_t_minus_s +
         j0 * jp * b6 * (c * t + s) - j0 * jp * m * b7 * e_minus_c;
}

/// F_1, the part of rigid_characteristic per unit hub inertia:
/// -b^3 (e + c) - m b^4 (c t - s) + jp b^6 (c t + s) - jp m b^7 (e - c).
template <class Scalar>
Scalar characteristic_per_hub(const DimensionlessArm<Scalar>& arm, const CharacteristicTerms<Scalar>& terms,
                              const Scalar& b) {
  const Scalar m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  return -b3 * (terms.e + terms.c) - m * b4 * terms.c_t_minus_s + jp * b6 * (terms.c * terms.t + terms.s) -
         jp * m * b7 * terms.e_minus_c;
}

/// The characteristic equation of Sect. II in dimensionless form, divided by cosh(b) (t = tanh b, e = sech b,
/// so that nothing overflows) and by characteristic_scale (so that it is O(1)):
///   (c t - s) - 2 m b s t - 2 jp b^3 c - j0 b^3 (e + c) - m (j0 + jp) b^4 (c t - s)
///   + j0 jp b^6 (c t + s) - j0 jp m b^7 (e - c),       s = sin b, c = cos b.
/// Near b = 0 it behaves as -2 (J/(rho l^3)) b^3 (the rigid root b = 0, excluded); c t - s and e - c are
/// taken from their series there. With an elastic joint, the same with j0 replaced by j_eff(b) and multiplied
/// by kappa - r b^4 (HubWeights), near b = 0 -2 kappa (J/(rho l^3)) b^3.
template <class Scalar>
Scalar characteristic_function(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  const CharacteristicTerms<Scalar> terms(b);
  if (!arm.elastic) return rigid_characteristic(arm, terms, b) / characteristic_scale(arm, b);
  const HubWeights<Scalar> w = hub_weights(arm, b);
  const Scalar value = w.free * rigid_characteristic(arm.with_rigid_hub(Scalar(0)), terms, b) +
                       w.per_hub * characteristic_per_hub(arm, terms, b);
  return value / characteristic_scale(arm, b);
}

/// For large b (e^{-b} negligible) the unscaled, cosh-divided function is P(b) cos b + Q(b) sin b.
template <class Scalar>
struct AsymptoticForm {
  Scalar cos_polynomial;  ///< P = 1 - (2 jp + j0) b^3 - m (j0 + jp) b^4 + j0 jp b^6 + j0 jp m b^7
  Scalar sin_polynomial;  ///< Q = -1 - 2 m b + m (j0 + jp) b^4 + j0 jp b^6
  Scalar error_bound;     ///< a bound on |F cosh-divided - (P cos b + Q sin b)|, from |t - 1|, e <= 2 e^{-b}
};

template <class Scalar>
AsymptoticForm<Scalar> asymptotic_form(const DimensionlessArm<Scalar>& arm, const Scalar& b);

/// With an elastic joint: the weights of HubWeights on the hub-free form and on its part per unit hub inertia,
/// P_1 = -b^3 - m b^4 + jp b^6 + jp m b^7, Q_1 = m b^4 + jp b^6.
template <class Scalar>
AsymptoticForm<Scalar> elastic_asymptotic_form(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  using std::abs;
  using std::exp;
  const Scalar m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  const Scalar x = exp(-b);
  const AsymptoticForm<Scalar> free = asymptotic_form(arm.with_rigid_hub(Scalar(0)), b);
  const HubWeights<Scalar> w = hub_weights(arm, b);
  AsymptoticForm<Scalar> form;
  form.cos_polynomial = w.free * free.cos_polynomial + w.per_hub * (-b3 - m * b4 + jp * b6 + jp * m * b7);
  form.sin_polynomial = w.free * free.sin_polynomial + w.per_hub * (m * b4 + jp * b6);
  form.error_bound = abs(w.free) * free.error_bound +
                     abs(w.per_hub) * (2 * x * x * (m * b4 + jp * b6) + 2 * x * (b3 + jp * m * b7));
  return form;
}

template <class Scalar>
AsymptoticForm<Scalar> asymptotic_form(const DimensionlessArm<Scalar>& arm, const Scalar& b) {
  using std::exp;
  if (arm.elastic) return elastic_asymptotic_form(arm, b);
  const Scalar j0 = arm.hub, m = arm.payload_mass, jp = arm.payload_inertia;
  const Scalar b3 = b * b * b, b4 = b3 * b, b6 = b3 * b3, b7 = b6 * b;
  const Scalar x = exp(-b);
  AsymptoticForm<Scalar> form;
  form.cos_polynomial = 1 - (2 * jp + j0) * b3 - m * (j0 + jp) * b4 + j0 * jp * b6 + j0 * jp * m * b7;
  form.sin_polynomial = -1 - 2 * m * b + m * (j0 + jp) * b4 + j0 * jp * b6;
  // The t-terms miss by |t - 1| <= 2 e^{-2b}, the e-terms by e <= 2 e^{-b}.
  form.error_bound = 2 * x * x * (1 + 2 * m * b + m * (j0 + jp) * b4 + j0 * jp * b6) +
                     2 * x * (j0 * b3 + j0 * jp * m * b7);
  return form;
}

}  // namespace detail
}  // namespace flexarm
