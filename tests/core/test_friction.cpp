// The joint friction law (flexarm/friction.hpp): its validation names the field, the value and the range; its
// sliding torque matches the formula b v + sign(v) (F_c + (F_s - F_c) exp(-(v/v_s)^2)) written out by hand; the
// arm and the modal model carry it.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/beam_modes.hpp"
#include "flexarm/friction.hpp"
#include "flexarm/modal_model.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using Data = flexarm::FrictionData<double>;
using Friction = flexarm::JointFriction<double>;

Data sample_data() {
  Data data;
  data.viscous = 0.02;
  data.coulomb = 0.1;
  data.static_friction = 0.15;
  data.stribeck_velocity = 0.05;
  return data;
}

std::string rejection(const Data& data) {
  try {
    Friction{data};
  } catch (const flexarm::InvalidInput& error) {
    return error.field() + ": " + error.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("friction: none by default, and the arm and model carry what they are given", "[friction]") {
  const Friction none;
  CHECK(none.is_zero());
  CHECK_FALSE(none.has_dry_friction());
  CHECK(none.sliding_torque(3.0) == 0.0);
  CHECK(flexarm::paper_arm().friction().is_zero());

  auto arm = flexarm::paper_arm().modified([](flexarm::ArmData<double>& data) { data.friction = sample_data(); });
  CHECK(arm.friction().coulomb() == 0.1);
  const auto model = flexarm::ModalModel<double>::from_arm(arm, 3);
  CHECK(model.friction().static_friction() == 0.15);
  CHECK(model.truncated(2).friction().viscous() == 0.02);
  CHECK(model.with_damping(Eigen::Vector3d::Constant(0.01)).friction().stribeck_velocity() == 0.05);
}

TEST_CASE("friction: sliding torque against the formula, and F_s absent means F_c", "[friction]") {
  const Friction friction{sample_data()};
  for (const double rate : {1e-4, 0.01, 0.05, 0.2, 3.0}) {
    const double dry = 0.1 + 0.05 * std::exp(-(rate / 0.05) * (rate / 0.05));
    // Same operations in another order: a few ulps.
    CHECK_THAT(friction.sliding_torque(rate), WithinRel(0.02 * rate + dry, 1e-14));
    CHECK_THAT(friction.sliding_torque(-rate), WithinRel(-(0.02 * rate + dry), 1e-14));
    // Central difference, step 1e-6 rad/s (below every rate here): rounding 0.15 eps / 1e-6 ~ 3e-11 and
    // truncation |f'''| h^2 / 6 with |f'''| <= 2e3 near 1e-9.
    const double step = 1e-6;
    const double difference = (friction.sliding_torque(rate + step) - friction.sliding_torque(rate - step)) / (2 * step);
    CHECK_THAT(friction.sliding_slope(rate), WithinAbs(difference, 1e-8));
  }
  CHECK(friction.sliding_torque(0.0) == 0.0);

  Data coulomb_only;
  coulomb_only.coulomb = 0.1;
  const Friction plain{coulomb_only};
  CHECK(plain.static_friction() == 0.1);
  CHECK(plain.sliding_torque(-2.0) == -0.1);
}

TEST_CASE("friction: bad values name the field, the value and the range", "[friction]") {
  const double nan_value = std::numeric_limits<double>::quiet_NaN();
  Data data = sample_data();
  data.viscous = -0.01;
  CHECK_THAT(rejection(data), Contains("viscous_friction: viscous_friction = -0.01") && Contains(">= 0"));
  data = sample_data();
  data.coulomb = nan_value;
  CHECK_THAT(rejection(data), Contains("coulomb_friction:"));
  data = sample_data();
  data.static_friction = 0.05;
  CHECK_THAT(rejection(data), Contains("static_friction: static_friction = 0.05") && Contains("coulomb_friction = 0.1"));
  data = sample_data();
  data.stribeck_velocity = 0;
  CHECK_THAT(rejection(data), Contains("stribeck_velocity: stribeck_velocity = 0") && Contains("needs it"));
  data.static_friction = 0.1;  // no breakaway peak: v_s is not used
  CHECK(rejection(data) == "accepted");

  auto arm_data = flexarm::paper_arm().data();
  arm_data.friction.coulomb = -1;
  CHECK_THROWS_AS(flexarm::ArmParameters<double>(arm_data), flexarm::InvalidInput);
}
