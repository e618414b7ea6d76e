// Beam modes in cpp_bin_float_50: the double roots and end values against a 50-digit computation, the
// 50-digit modes' own orthonormality, and ModalModel::from_arm for a multiprecision scalar.
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "flexarm/beam_modes.hpp"
#include "flexarm/modal_model.hpp"

namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using Wide = boost::multiprecision::cpp_bin_float_50;

template <class Scalar>
flexarm::ArmParameters<Scalar> arm_of(const flexarm::ArmData<double>& data) {
  // The same binary values in both types, so that the comparison is of the computations only.
  return flexarm::ArmParameters<Scalar>(flexarm::ArmData<Scalar>{
      Scalar(data.length), Scalar(data.linear_density), Scalar(data.flexural_rigidity), Scalar(data.hub_inertia),
      Scalar(data.payload_mass), Scalar(data.payload_inertia)});
}

void compare_with_wide(const flexarm::ArmData<double>& data, int count) {
  const flexarm::BeamModes<double> narrow(arm_of<double>(data), count);
  const flexarm::BeamModes<Wide> wide(arm_of<Wide>(data), count);
  for (int i = 0; i < count; ++i) {
    CAPTURE(i);
    const double beta = static_cast<double>(wide[i].beta);
    // Roots to 1e-13 relative: TOMS 748 stops at ~4 eps, F is well conditioned at simple roots.
    CHECK_THAT(narrow[i].beta, WithinRel(beta, 1e-13));
    CHECK_THAT(narrow[i].frequency, WithinRel(static_cast<double>(wide[i].frequency), 1e-13));
    // End values relative to the mode's size beta * max coefficient: 1e-11 (they lose up to ~b eps).
    const auto& c = wide[i].coefficients;
    const double size = std::max({std::abs(static_cast<double>(c.sin_coefficient)),
                                  std::abs(static_cast<double>(c.cos_coefficient)),
                                  std::abs(static_cast<double>(c.growing_coefficient)),
                                  std::abs(static_cast<double>(c.decaying_coefficient))});
    CHECK_THAT(narrow[i].base_slope(), WithinAbs(static_cast<double>(wide[i].base_slope()), 1e-11 * beta * size));
    CHECK_THAT(narrow[i].tip_value(), WithinAbs(static_cast<double>(wide[i].tip_value()), 1e-11 * size));
    CHECK_THAT(narrow[i].tip_slope(), WithinAbs(static_cast<double>(wide[i].tip_slope()), 1e-11 * beta * size));
  }
}

}  // namespace

TEST_CASE("double roots agree with cpp_bin_float_50 for 40 modes of the paper's arm", "[beam_modes][multiprecision]") {
  compare_with_wide(flexarm::paper_arm<double>().data(), 40);
}

TEST_CASE("double roots agree with cpp_bin_float_50 for other arms", "[beam_modes][multiprecision]") {
  // Fewer modes: each 50-digit mode costs ~1 ms.
  SECTION("heavy payload") { compare_with_wide({1.0, 1.0, 1.0, 0.1, 100.0, 0.0}, 15); }
  SECTION("payload inertia") { compare_with_wide({0.8, 2.0, 5.0, 0.05, 0.5, 0.2}, 15); }
  SECTION("tiny hub") { compare_with_wide({1.2, 0.5, 3.0, 1e-8, 0.1, 1e-3}, 15); }
  SECTION("everything heavy") { compare_with_wide({1.0, 1.0, 1.0, 1e6, 1e6, 1e6}, 15); }
}

TEST_CASE("cpp_bin_float_50 modes are orthogonal to 40 digits", "[beam_modes][multiprecision]") {
  const flexarm::BeamModes<Wide> modes(flexarm::paper_arm<Wide>(), 6);
  const Wide l = modes.arm().length(), rho = modes.arm().linear_density();
  const Wide j0 = modes.arm().hub_inertia(), mp = modes.arm().payload_mass();
  for (int i = 0; i < modes.count(); ++i)
    for (int j = 0; j < i; ++j) {
      const auto& a = modes[i];
      const auto& b = modes[j];
      // No quadrature (independent of the library's): since phi'''' = beta^4 phi, Green's identity gives
      // (beta_i^4 - beta_j^4) int_0^l phi_i phi_j = [phi_i''' phi_j - phi_i'' phi_j' + phi_i' phi_j'' - phi_i phi_j''']_0^l.
      const auto boundary = [&](const Wide& x) {
        return a.shape(x, 3) * b.shape(x) - a.shape(x, 2) * b.shape(x, 1) + a.shape(x, 1) * b.shape(x, 2) -
               a.shape(x) * b.shape(x, 3);
      };
      const Wide bi4 = a.beta * a.beta * a.beta * a.beta, bj4 = b.beta * b.beta * b.beta * b.beta;
      const Wide inner = rho * (boundary(l) - boundary(Wide(0))) / (bi4 - bj4) +
                         j0 * a.base_slope() * b.base_slope() + mp * a.tip_value() * b.tip_value();
      CAPTURE(i, j);
      // The terms are O(1) and cancel to the 50-digit working precision; 1e-40 leaves 10 digits of margin.
      CHECK(abs(inner) < Wide("1e-40"));
    }
}

TEST_CASE("ModalModel::from_arm works for double, long double and cpp_bin_float_50", "[modal_model][multiprecision]") {
  const auto in_double = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3);
  const auto in_long = flexarm::ModalModel<long double>::from_arm(flexarm::paper_arm<long double>(), 3);
  const auto in_wide = flexarm::ModalModel<Wide>::from_arm(flexarm::paper_arm<Wide>(), 3);
  const auto fixed = flexarm::ModalModel<Wide, 3>::from_arm(flexarm::paper_arm<Wide>(), 3);
  REQUIRE(in_wide.modes() == 3);
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    // The paper's arm in decimal differs by one rounding per type: 1e-14 relative.
    CHECK_THAT(static_cast<double>(in_wide.frequencies()(i)), WithinRel(in_double.frequencies()(i), 1e-14));
    CHECK_THAT(static_cast<double>(in_long.frequencies()(i)), WithinRel(in_double.frequencies()(i), 1e-14));
    CHECK_THAT(static_cast<double>(in_wide.input_gains()(i)), WithinRel(in_double.input_gains()(i), 1e-12));
    CHECK(fixed.frequencies()(i) == in_wide.frequencies()(i));
  }
  // a sum of 5 terms rounded once per type, a few ulps
  CHECK_THAT(static_cast<double>(in_wide.total_inertia()), WithinRel(in_double.total_inertia(), 1e-15));
}
