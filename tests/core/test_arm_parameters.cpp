// Validation of ArmParameters (Sect. II's six numbers) and of ModalModel's identified data (the paper's second
// remark): every rejection is a flexarm::InvalidInput whose message names the field, the value and the range.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/arm_parameters.hpp"
#include "flexarm/beam_modes.hpp"
#include "flexarm/modal_model.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using flexarm::ArmData;
using flexarm::ArmParameters;
using flexarm::InvalidInput;
using Model = flexarm::ModalModel<double>;
using Vector = Model::Vector;

const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

struct Field {
  std::string name;
  std::function<double&(ArmData<double>&)> access;
  bool zero_allowed;
};

std::vector<Field> fields() {
  return {{"length", [](ArmData<double>& d) -> double& { return d.length; }, false},
          {"linear_density", [](ArmData<double>& d) -> double& { return d.linear_density; }, false},
          {"flexural_rigidity", [](ArmData<double>& d) -> double& { return d.flexural_rigidity; }, false},
          {"hub_inertia", [](ArmData<double>& d) -> double& { return d.hub_inertia; }, true},
          {"payload_mass", [](ArmData<double>& d) -> double& { return d.payload_mass; }, true},
          {"payload_inertia", [](ArmData<double>& d) -> double& { return d.payload_inertia; }, true}};
}

/// The field name of the exception thrown by `build`, or "" when it does not throw InvalidInput.
template <class Build>
std::string rejected_field(Build&& build) {
  try {
    build();
  } catch (const InvalidInput& e) {
    return e.field();
  }
  return "";
}

Vector vector_of(std::initializer_list<double> values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double value : values) v(i++) = value;
  return v;
}

}  // namespace

TEST_CASE("the paper's arm is valid and its total inertia is J of Sect. II", "[arm_parameters]") {
  const ArmParameters<double> arm = flexarm::paper_arm<double>();
  // J = J0 + rho l^3/3 + Jp + Mp l^2 = 1.95e-3 + 2.975 * 0.343 / 3 + 0 + 0.117 * 0.49; rounding only.
  CHECK_THAT(arm.total_inertia(), WithinRel(1.95e-3 + 2.975 * 0.343 / 3 + 0.117 * 0.49, 1e-15));
  CHECK(arm.length() == 0.7);
  CHECK(arm.payload_inertia() == 0.0);
}

TEST_CASE("every arm field out of range throws InvalidInput naming field, value and range", "[arm_parameters]") {
  const ArmData<double> valid = flexarm::paper_arm<double>().data();
  for (const Field& field : fields()) {
    std::vector<std::pair<double, std::string>> bad = {
        {-1.5, "-1.5"}, {nan_value, "nan"}, {infinity, "inf"}, {-infinity, "-inf"}, {-1e-300, "-1e-300"}};
    if (!field.zero_allowed) bad.emplace_back(0.0, "0");
    const std::string range = field.zero_allowed ? "a finite value >= 0" : "a finite value > 0";
    for (const auto& [value, printed] : bad) {
      ArmData<double> data = valid;
      field.access(data) = value;
      CAPTURE(field.name, printed);
      CHECK(rejected_field([&] { (void)ArmParameters<double>{data}; }) == field.name);
      CHECK_THROWS_WITH(ArmParameters<double>{data},
                        Contains(field.name + " = " + printed) && Contains(range));
    }
    if (field.zero_allowed) {
      ArmData<double> data = valid;
      field.access(data) = 0.0;
      CHECK_NOTHROW(ArmParameters<double>{data});
    }
  }
}

TEST_CASE("modified() validates the copy again", "[arm_parameters]") {
  const ArmParameters<double> arm = flexarm::paper_arm<double>();
  const ArmParameters<double> heavier = arm.modified([](ArmData<double>& d) { d.payload_mass = 1.0; });
  CHECK(heavier.payload_mass() == 1.0);
  CHECK(arm.payload_mass() == 0.117);
  CHECK_THROWS_WITH(arm.modified([](ArmData<double>& d) { d.length = -2; }), Contains("length = -2"));
}

TEST_CASE("ModalModel accepts valid identified data", "[modal_model]") {
  const Model model(0.4, vector_of({10, 20, 30}), vector_of({1, -2, 3}));
  CHECK(model.modes() == 3);
  CHECK_FALSE(model.has_tip_gains());
  CHECK_FALSE(model.is_damped());
  const Model damped = model.with_damping(vector_of({0, 0.05, 0.999}));
  CHECK(damped.is_damped());
  CHECK(damped.truncated(2).modes() == 2);
}

TEST_CASE("ModalModel rejects invalid identified data with the field, value and range", "[modal_model]") {
  const Vector w = vector_of({10, 20, 30}), g = vector_of({1, 2, 3});
  SECTION("total inertia") {
    for (double j : {0.0, -1.0, nan_value, infinity}) {
      CAPTURE(j);
      CHECK(rejected_field([&] { (void)Model(j, w, g); }) == "total_inertia");
    }
    CHECK_THROWS_WITH(Model(-1.0, w, g), Contains("total_inertia = -1") && Contains("a finite value > 0"));
  }
  SECTION("frequencies not positive or not strictly increasing") {
    CHECK_THROWS_WITH(Model(1.0, vector_of({0, 20, 30}), g), Contains("frequencies[1] = 0") && Contains("> 0"));
    CHECK_THROWS_WITH(Model(1.0, vector_of({-5, 20, 30}), g), Contains("frequencies[1] = -5"));
    CHECK_THROWS_WITH(Model(1.0, vector_of({10, 20, 20}), g),
                      Contains("frequencies[3] = 20") && Contains("> frequencies[2] = 20") &&
                          Contains("strictly increasing"));
    CHECK_THROWS_WITH(Model(1.0, vector_of({10, 5, 30}), g), Contains("frequencies[2] = 5"));
    CHECK(rejected_field([&] { (void)Model(1.0, vector_of({10, nan_value, 30}), g); }) == "frequencies[2]");
    CHECK(rejected_field([&] { (void)Model(1.0, vector_of({10, 20, infinity}), g); }) == "frequencies[3]");
  }
  SECTION("zero or non-finite gains") {
    CHECK_THROWS_WITH(Model(1.0, w, vector_of({1, 0, 3})), Contains("input_gains[2] = 0") && Contains("non-zero"));
    CHECK(rejected_field([&] { (void)Model(1.0, w, vector_of({nan_value, 1, 3})); }) == "input_gains[1]");
    CHECK(rejected_field([&] { (void)Model(1.0, w, g, vector_of({0.1, infinity, 0.2})); }) == "tip_gains[2]");
  }
  SECTION("damping outside [0, 1)") {
    for (double zeta : {-0.1, 1.0, 1.5, nan_value}) {
      CAPTURE(zeta);
      CHECK(rejected_field([&] { (void)Model(1.0, w, g, std::nullopt, vector_of({0.1, zeta, 0.2})); }) == "damping[2]");
    }
    CHECK_THROWS_WITH(Model(1.0, w, g, std::nullopt, vector_of({0.1, 0.2, 1.0})),
                      Contains("damping[3] = 1") && Contains("[0, 1)"));
  }
  SECTION("size mismatches") {
    CHECK_THROWS_WITH(Model(1.0, w, vector_of({1, 2})), Contains("input_gains has 2 values") && Contains("3 (one per frequency)"));
    CHECK(rejected_field([&] { (void)Model(1.0, w, g, vector_of({1, 2})); }) == "tip_gains");
    CHECK(rejected_field([&] { (void)Model(1.0, w, g, std::nullopt, vector_of({0.1})); }) == "damping");
    CHECK(rejected_field([&] { (void)Model(1.0, Vector(0), Vector(0)); }) == "modes");
  }
  SECTION("mode counts for from_arm and truncated") {
    const auto arm = flexarm::paper_arm<double>();
    CHECK(rejected_field([&] { Model::from_arm(arm, 0); }) == "modes");
    CHECK(rejected_field([&] { Model::from_arm(arm, -1); }) == "modes");
    CHECK(rejected_field([&] { Model::from_arm(arm, flexarm::max_modes<double>() + 1); }) == "modes");
    CHECK(rejected_field([&] { (void)flexarm::ModalModel<double, 3>::from_arm(arm, 4); }) == "modes");
    const Model model = Model::from_arm(arm, 3);
    CHECK(rejected_field([&] { model.truncated(4); }) == "modes");
    CHECK(rejected_field([&] { model.truncated(0); }) == "modes");
  }
}

TEST_CASE("ModalModel::from_arm gives the paper's model for double and long double", "[modal_model]") {
  const auto model = Model::from_arm(flexarm::paper_arm<double>(), 3);
  const auto in_long = flexarm::ModalModel<long double>::from_arm(flexarm::paper_arm<long double>(), 3);
  REQUIRE(model.has_tip_gains());
  // J from the modes' data and from the arm: sums of 5 terms, a few ulps
  CHECK_THAT(model.total_inertia(), WithinRel(flexarm::paper_arm<double>().total_inertia(), 1e-15));
  const double printed[] = {4.0524, 12.3440, 22.8727};  // Sect. IV, Hz
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(std::abs(model.frequencies()(i) / (2 * M_PI) - printed[i]) < 5e-5);  // half a unit of the 4th decimal
    CHECK(model.input_gains()(i) > 0);                                         // phi_i'(0) > 0 by convention
    // long double vs double: one rounding of the decimal data per type, 1e-14 relative.
    CHECK_THAT(static_cast<double>(in_long.frequencies()(i)), WithinRel(model.frequencies()(i), 1e-14));
  }
}
