// flexarm/modal_model.hpp with Eigen alone: this file is compiled without flexarm's Boost usage requirement and
// its header list is checked for Boost and the beam modes (tests/CMakeLists.txt). It also checks that the model's
// validation works there, with the scalar types' own finiteness test.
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
      const Model model(2, omega, gains);
      return "";
    } catch (const flexarm::InvalidInput& error) {
      return error.field();
    }
  };
  expect(refused_field(frequencies).empty(), "finite, increasing frequencies are accepted");
  expect(refused_field(Eigen::Vector2d(10, std::numeric_limits<double>::infinity())) == "frequencies[2]",
         "an infinite frequency is refused");
  expect(refused_field(Eigen::Vector2d(std::nan(""), 30)) == "frequencies[1]", "a NaN frequency is refused");
  if (failures == 0) std::printf("modal_model.hpp with Eigen alone: validation works\n");
  return failures == 0 ? 0 : 1;
}
