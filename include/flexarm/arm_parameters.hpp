/// @file
/// Physical data of the one-link flexible arm (paper Sect. II), validated on construction.
#pragma once

#include <boost/math/special_functions/fpclassify.hpp>
#include <limits>

#include "flexarm/error.hpp"
#include "flexarm/friction.hpp"

namespace flexarm {

/// The numbers that define the arm, in SI units, as a plain record to fill by field name. The last two describe
/// an elastic joint (docs/elastic_joint.md): a rotor of inertia I_R, where the motor torque acts, coupled to the
/// hub by a torsional spring k; an infinite k (the default) is the paper's rigid joint, where I_R adds to J0.
template <class Scalar = double>
struct ArmData {
  Scalar length{};             ///< l [m], > 0
  Scalar linear_density{};     ///< rho [kg/m], > 0
  Scalar flexural_rigidity{};  ///< EI [N m^2], > 0
  Scalar hub_inertia{};        ///< J0 [kg m^2], >= 0
  Scalar payload_mass{};       ///< Mp [kg], >= 0
  Scalar payload_inertia{};    ///< Jp [kg m^2], >= 0
  Scalar rotor_inertia{};      ///< I_R [kg m^2], >= 0
  Scalar joint_stiffness{std::numeric_limits<Scalar>::infinity()};  ///< k [N m/rad], > 0; infinite: rigid joint
  FrictionData<Scalar> friction{};  ///< the joint's friction (flexarm/friction.hpp); none by default
};

/// Validated arm data: every field finite, l, rho, EI > 0 and J0, Mp, Jp, I_R >= 0; k > 0, possibly infinite.
/// @throws InvalidInput naming the first field out of range.
template <class Scalar = double>
class ArmParameters {
 public:
  explicit ArmParameters(const ArmData<Scalar>& data) : data_(data), friction_(data.friction) {
    require_positive("length", data.length);
    require_positive("linear_density", data.linear_density);
    require_positive("flexural_rigidity", data.flexural_rigidity);
    require_non_negative("hub_inertia", data.hub_inertia);
    require_non_negative("payload_mass", data.payload_mass);
    require_non_negative("payload_inertia", data.payload_inertia);
    require_non_negative("rotor_inertia", data.rotor_inertia);
    detail::require(!boost::math::isnan(data.joint_stiffness) && data.joint_stiffness > 0, "joint_stiffness",
                    data.joint_stiffness, "a value > 0 (infinite: a rigid joint)");
  }

  const ArmData<Scalar>& data() const noexcept { return data_; }
  Scalar length() const noexcept { return data_.length; }
  Scalar linear_density() const noexcept { return data_.linear_density; }
  Scalar flexural_rigidity() const noexcept { return data_.flexural_rigidity; }
  Scalar hub_inertia() const noexcept { return data_.hub_inertia; }
  Scalar payload_mass() const noexcept { return data_.payload_mass; }
  Scalar payload_inertia() const noexcept { return data_.payload_inertia; }
  Scalar rotor_inertia() const noexcept { return data_.rotor_inertia; }
  Scalar joint_stiffness() const noexcept { return data_.joint_stiffness; }
  /// The joint's friction, validated.
  const JointFriction<Scalar>& friction() const noexcept { return friction_; }
  /// A finite k: the rotor is a separate body behind the spring.
  bool has_elastic_joint() const { return boost::math::isfinite(data_.joint_stiffness); }

  /// J = I_R + J0 + rho l^3 / 3 + Jp + Mp l^2, the total inertia about the joint (paper Sect. II, with the
  /// rotor, which turns with the hub in the rigid mode).
  Scalar total_inertia() const {
    const Scalar l = data_.length;
    return data_.rotor_inertia + data_.hub_inertia + data_.linear_density * l * l * l / 3 + data_.payload_inertia +
           data_.payload_mass * l * l;
  }

  /// A copy with new data, validated again.
  template <class Modifier>
  ArmParameters modified(Modifier&& modify) const {
    ArmData<Scalar> copy = data_;
    modify(copy);
    return ArmParameters(copy);
  }

 private:
  static void require_positive(const char* field, const Scalar& value) {
    detail::require(boost::math::isfinite(value) && value > 0, field, value, "a finite value > 0");
  }
  static void require_non_negative(const char* field, const Scalar& value) {
    detail::require(boost::math::isfinite(value) && value >= 0, field, value, "a finite value >= 0");
  }

  ArmData<Scalar> data_;
  JointFriction<Scalar> friction_;
};

/// The arm of the paper's Sect. IV (also data/paper_arm.yaml).
template <class Scalar = double>
ArmParameters<Scalar> paper_arm() {
  ArmData<Scalar> data;
  data.length = Scalar(7) / 10;
  data.linear_density = Scalar(2975) / 1000;
  data.flexural_rigidity = Scalar(24507) / 10000;
  data.hub_inertia = Scalar(195) / 100000;
  data.payload_mass = Scalar(117) / 1000;
  data.payload_inertia = Scalar(0);
  return ArmParameters<Scalar>(data);
}

}  // namespace flexarm
