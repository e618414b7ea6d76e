/// @file
/// Physical data of a planar two-link arm in the horizontal plane with a rigid upper arm and a flexible forearm
/// (docs/two_link.md), validated on construction. The forearm is the one-link arm of the paper's Sect. II, its hub
/// the elbow's motor and hub, so that its modes are BeamModes of an ArmParameters.
#pragma once

#include <boost/math/special_functions/fpclassify.hpp>
#include <string>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/error.hpp"

namespace flexarm::two_link {

/// The numbers that define the arm, in SI units, as a plain record to fill by field name. The upper arm's own mass
/// enters the planar dynamics only through its inertia about the shoulder (no gravity in the horizontal plane), so
/// the record asks for that inertia alone; the elbow's mass moves with the elbow and adds m_e l1^2 to it.
template <class Scalar = double>
struct TwoLinkData {
  Scalar upper_arm_length{};   ///< l1 [m], > 0
  Scalar upper_arm_inertia{};  ///< I1 [kg m^2] about the shoulder, with the shoulder's hub, >= 0
  Scalar elbow_mass{};         ///< m_e [kg], the elbow's motor and hub, >= 0
  /// The forearm as a one-link arm: l2, rho, EI, its hub (the elbow's hub inertia J_e), payload Mp, Jp. A rigid
  /// joint only (joint_stiffness infinite).
  ArmData<Scalar> forearm{};
};

/// Validated two-link data: l1 > 0, I1, m_e >= 0, all finite; the forearm as ArmParameters with a rigid joint.
/// @throws InvalidInput naming the first field out of range ("forearm.payload_mass" for the forearm's fields).
template <class Scalar = double>
class TwoLinkParameters {
 public:
  explicit TwoLinkParameters(const TwoLinkData<Scalar>& data) : data_(data), forearm_(checked_forearm(data.forearm)) {
    detail::require(boost::math::isfinite(data.upper_arm_length) && data.upper_arm_length > 0, "upper_arm_length",
                    data.upper_arm_length, "a finite value > 0");
    detail::require(boost::math::isfinite(data.upper_arm_inertia) && data.upper_arm_inertia >= 0, "upper_arm_inertia",
                    data.upper_arm_inertia, "a finite value >= 0");
    detail::require(boost::math::isfinite(data.elbow_mass) && data.elbow_mass >= 0, "elbow_mass", data.elbow_mass,
                    "a finite value >= 0");
  }

  const TwoLinkData<Scalar>& data() const noexcept { return data_; }
  Scalar upper_arm_length() const noexcept { return data_.upper_arm_length; }
  Scalar upper_arm_inertia() const noexcept { return data_.upper_arm_inertia; }
  Scalar elbow_mass() const noexcept { return data_.elbow_mass; }
  const ArmParameters<Scalar>& forearm() const noexcept { return forearm_; }

 private:
  // The forearm's own messages name its fields; prefixed here so that a user finds them in the two-link file.
  static ArmParameters<Scalar> checked_forearm(const ArmData<Scalar>& forearm) {
    if (boost::math::isfinite(forearm.joint_stiffness))
      detail::throw_invalid("forearm.joint_stiffness", forearm.joint_stiffness,
                            "infinite (a rigid elbow joint; the two-link model has no elastic joint)");
    try {
      return ArmParameters<Scalar>(forearm);
    } catch (const InvalidInput& error) {
      throw InvalidInput("forearm." + error.field(), std::string("forearm.") + error.what());
    }
  }

  TwoLinkData<Scalar> data_;
  ArmParameters<Scalar> forearm_;
};

/// The laboratory arm of De Luca, Lanari, Lucibello, Panzieri and Ulivi, "Control experiments on a two-link robot
/// with a flexible forearm", IEEE CDC 1990: l1 = 0.3 m, l2 = 0.7 m, the elbow's hub
/// J_e = 6.35e-4 kg m^2, and the published rigid inertias J1,tot = 0.447 and J2,tot = 0.303 kg m^2 and first mode
/// (4.716 Hz, phi_1'(0) = 5.74, phi_1(l2) = -1.446). The paper gives modal data; the beam here (rho = 2.65 kg/m,
/// EI = 2.40 N m^2, no payload) is the one that reproduces them (docs/two_link.md#the-laboratory-arm), and
/// I1 + m_e l1^2 = J1,tot - rho l2 l1^2 = 0.280 kg m^2 (the published data do not split the elbow's mass off).
template <class Scalar = double>
TwoLinkParameters<Scalar> laboratory_two_link_arm() {
  TwoLinkData<Scalar> data;
  data.upper_arm_length = Scalar(3) / 10;
  data.upper_arm_inertia = Scalar(280) / 1000;
  data.elbow_mass = Scalar(0);
  data.forearm.length = Scalar(7) / 10;
  data.forearm.linear_density = Scalar(265) / 100;
  data.forearm.flexural_rigidity = Scalar(240) / 100;
  data.forearm.hub_inertia = Scalar(635) / 1000000;
  data.forearm.payload_mass = Scalar(0);
  data.forearm.payload_inertia = Scalar(0);
  return TwoLinkParameters<Scalar>(data);
}

}  // namespace flexarm::two_link
