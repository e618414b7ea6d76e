// The identified model as a parameter file: flexarm::parameter_file, the reader of the tool and of Python, accepts
// the text as it is and builds the same modal model from it (values at full precision: the round trip is exact).
#include <catch2/catch.hpp>
#include <flexarm/identification/model_yaml.hpp>
#include <flexarm/parameter_file/arm_model.hpp>

using namespace flexarm;
using namespace flexarm::identification;

namespace {

IdentifiedModel example(bool tip) {
  Eigen::VectorXd f(3), g(3), z(3), t(3);
  f << 25.46, 77.56, 143.7;
  g << 5.0933125, 10.4513729, 13.9458447;
  z << 0.0199804, 0.0120159, 0.0079952;
  t << -1.5555883, 1.2680757, -1.0520424;
  IdentifiedModel id(ModalModel<double>(0.39953043, f, g, tip ? std::optional<Eigen::VectorXd>(t) : std::nullopt, z));
  id.total_inertia_sigma = 9.1e-5;
  id.frequency_sigma = Eigen::VectorXd::Constant(3, 1e-3);
  id.input_gain_sigma = Eigen::VectorXd::Constant(3, 4e-4);
  id.damping_sigma = Eigen::VectorXd::Constant(3, 2e-5);
  id.tip_gain_sigma = Eigen::VectorXd::Constant(3, 3e-4);
  id.weighted_residual = 1.07;
  id.degrees_of_freedom = 1548;
  id.periodic = true;
  id.averages = 3;
  id.resolution_hz = 0.1;
  id.warnings = {"mode 3 (22.87 Hz) sits at the band edge: widen the band"};
  return id;
}

}  // namespace

TEST_CASE("the parameter file reads an identified model's YAML as it is") {
  const bool tip = GENERATE(false, true);
  const IdentifiedModel id = example(tip);
  const std::string text = to_parameter_yaml(id, "run.csv");
  INFO(text);
  CHECK_THAT(text, Catch::Contains("# warning: mode 3"));
  CHECK_THAT(text, Catch::Contains("chi^2/dof = 1.1"));
  const auto input = parameter_file::parse(text, "identified.yaml");
  REQUIRE(input.identified());
  const ModalModel<double> read = parameter_file::arm_model(input).modal();
  REQUIRE(read.modes() == 3);
  CHECK(read.total_inertia() == id.model.total_inertia());
  for (int i = 0; i < 3; ++i) {
    // Hz on the page: omega -> f -> omega loses at most a rounding or two.
    CHECK(read.frequencies()(i) == Approx(id.model.frequencies()(i)).epsilon(1e-15));
    CHECK(read.input_gains()(i) == id.model.input_gains()(i));
    CHECK(read.damping()(i) == id.model.damping()(i));
  }
  CHECK(read.has_tip_gains() == tip);
  if (tip) CHECK(read.tip_gains() == id.model.tip_gains());
}
