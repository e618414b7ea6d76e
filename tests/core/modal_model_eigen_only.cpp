// flexarm/modal_model.hpp with Eigen alone: this file is compiled without flexarm's Boost usage requirement and
// its header list is checked for Boost and the beam modes (tests/CMakeLists.txt). It also checks that the model's
// validation works there, with the scalar types' own finiteness test, and checks eqs. (4) and (5) on a model whose
// gains and deflections are exact in binary, so that the sums are exact.
#include <flexarm/modal_model.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#ifdef BOOST_CONFIG_HPP
#error "flexarm/modal_model.hpp includes Boost"
#endif

// Every non-template member compiles without the beam modes (from_arm is a member template, resolved where called).
template class flexarm::ModalModel<double>;
template class flexarm::ModalModel<float, 2>;

int main() {
  using Model = flexarm::ModalModel<double>;
  const Model::Vector frequencies = Eigen::Vector2d(10, 30), gains = Eigen::Vector2d(0.5, -0.25);
  int failures = 0;
  const auto expect = [&failures](bool condition, const char* what) {
    if (!condition) {
      std::printf("FAILED: %s\n", what);
      ++failures;
    }
  };
  // The field the constructor refuses, or "" when it accepts the frequencies.
  const auto refused_field = [&gains](const Model::Vector& omega) -> std::string {
    try {
      const Model accepted(2, omega, gains);
      return "";
    } catch (const flexarm::InvalidInput& error) {
      return error.field();
    }
  };
  expect(refused_field(frequencies).empty(), "finite, increasing frequencies are accepted");
  expect(refused_field(Eigen::Vector2d(10, std::numeric_limits<double>::infinity())) == "frequencies[2]",
         "an infinite frequency is refused");
  expect(refused_field(Eigen::Vector2d(std::nan(""), 30)) == "frequencies[1]", "a NaN frequency is refused");
  const Model::Vector tips = Eigen::Vector2d(-0.125, 2), deflection = Eigen::Vector2d(0.75, 4);
  const Model model(2, frequencies, gains, tips);
  const Model no_tips(2, frequencies, gains);
  // theta_c = 1 + 0.5 * 0.75 - 0.25 * 4 = 0.375; y_t = 1 - 0.125 * 0.75 + 2 * 4 = 8.90625 (exact in binary).
  expect(flexarm::clamped_angle(model, 1.0, deflection) == 0.375, "theta_c = theta + sum phi_i'(0) delta_i, eq. (4)");
  expect(flexarm::tip_angle(model, 1.0, deflection) == 8.90625, "y_t = theta + sum phi_i(l)/l delta_i, eq. (5)");
  expect(std::isnan(flexarm::tip_angle(no_tips, 1.0, deflection)), "y_t is NaN without tip gains");
  // The rates by the same weights: theta_c' = -2 + 0.5 * 4 - 0.25 * 0.75 = -0.1875, y_t' = -2 - 0.5 + 1.5 = -1.
  struct {
    double angle = 1, angle_rate = -2;
    Model::Vector deflection = Eigen::Vector2d(0.75, 4), deflection_rate = Eigen::Vector2d(4, 0.75);
    double clamped_angle = 0, clamped_angle_rate = 0, tip_angle = 0, tip_angle_rate = 0;
  } sample;
  flexarm::set_clamped_and_tip_angles(model, sample);
  expect(sample.clamped_angle == 0.375 && sample.clamped_angle_rate == -0.1875, "theta_c and theta_c' of a sample");
  expect(sample.tip_angle == 8.90625 && sample.tip_angle_rate == -1, "y_t and y_t' of a sample");
  return failures == 0 ? 0 : 1;
}
