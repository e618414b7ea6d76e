// flexarm::parameter_file: every key written and read back equal (the paper's arm, the elastic joint's, an identified
// model, the two-link arm), and the errors naming the key, its value and the allowed range.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "flexarm/parameter_file/parameter_file.hpp"
#include "flexarm/two_link/parameters.hpp"

using namespace flexarm;
using namespace flexarm::parameter_file;

namespace {

/// The message of the InvalidInput `call` throws, with its field.
template <class Call>
std::pair<std::string, std::string> refusal(Call call) {
  try {
    call();
  } catch (const InvalidInput& error) {
    return {error.field(), error.what()};
  }
  FAIL("no InvalidInput");
  return {};
}

/// A new file holding `text`, in a folder of its own.
std::string file_with(const std::string& name, const std::string& text) {
  std::string pattern = "/tmp/flexarm-parameter-file-test-XXXXXX";
  if (!::mkdtemp(pattern.data())) std::abort();
  const std::string path = pattern + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// The values of `read` equal to those of `written`, key for key (NaN as NaN).
void check_same_values(const Parameters& written, const Parameters& read) {
  REQUIRE(read.values.size() == written.values.size());
  for (const auto& [key, value] : written.values) {
    INFO(key);
    REQUIRE(read.has(key));
    const std::vector<double>& back = read.values.at(key).values;
    REQUIRE(back.size() == value.values.size());
    for (std::size_t i = 0; i < back.size(); ++i)
      CHECK((back[i] == value.values[i] || (std::isnan(back[i]) && std::isnan(value.values[i]))));
  }
}

/// write -> parse: the same values.
Parameters round_trip(const Parameters& parameters) {
  const std::string text = write(parameters);
  INFO(text);
  const Parameters read = parse(text, "written.yaml");
  check_same_values(parameters, read);
  return read;
}

void check_same_arm(const ArmData<double>& a, const ArmData<double>& b) {
  CHECK(a.length == b.length);
  CHECK(a.linear_density == b.linear_density);
  CHECK(a.flexural_rigidity == b.flexural_rigidity);
  CHECK(a.hub_inertia == b.hub_inertia);
  CHECK(a.payload_mass == b.payload_mass);
  CHECK(a.payload_inertia == b.payload_inertia);
  CHECK(a.rotor_inertia == b.rotor_inertia);
  CHECK(a.joint_stiffness == b.joint_stiffness);
}

}  // namespace

TEST_CASE("every key round-trips, values at full precision") {
  Parameters every;
  double value = 0.1;
  for (const KeySpec& key : keys()) {
    std::vector<double> numbers = {value / 3};
    if (key.is_list) numbers = {value / 7, value * M_PI, 1e-300, -2.5e17};
    every.values[key.name] = Value{numbers, false, ""};
    value += 0.37;
  }
  const Parameters read = round_trip(every);
  CHECK(read.values.at("length").where == "written.yaml:1");  // keys in the order of keys(), one a line
  every.values["joint_stiffness"].values = {HUGE_VAL};
  every.values["damping"].values = {std::nan(""), -HUGE_VAL};
  CHECK_THAT(write(every), Catch::Contains("joint_stiffness: .inf\n") && Catch::Contains("damping: [.nan, -.inf]"));
  round_trip(every);
}

TEST_CASE("the paper's arm round-trips") {
  const ArmData<double> paper = paper_arm<double>().data();
  const Parameters written = parameters_of(paper);
  CHECK(written.values.size() == 6);  // a rigid joint: no rotor_inertia, no joint_stiffness
  const Parameters read = round_trip(written);
  const auto arm = arm_parameters(read);
  REQUIRE(arm);
  check_same_arm(arm->data(), paper);
  // The shipped file gives the same arm.
  const auto shipped = arm_parameters(parameter_file::read(FLEXARM_DATA_DIR "/paper_arm.yaml"));
  REQUIRE(shipped);
  check_same_arm(shipped->data(), paper);
}

TEST_CASE("the elastic joint's arm round-trips") {
  const Parameters file = parameter_file::read(FLEXARM_DATA_DIR "/elastic_joint_arm.yaml");
  const auto arm = arm_parameters(file);
  REQUIRE(arm);
  CHECK(arm->data().joint_stiffness == 100);
  const Parameters written = parameters_of(arm->data());
  CHECK(written.values.size() == 8);
  check_same_values(file, round_trip(written));
  const auto back = arm_parameters(parse(write(written), "elastic.yaml"));
  REQUIRE(back);
  check_same_arm(back->data(), arm->data());
  // Its modal model has hub gains, which no identified key holds.
  const ArmModel model = arm_model(file);
  CHECK(model.source() == ModelSource::physical_arm);
  CHECK(refusal([&] { parameters_of(model.modal()); }).first == "hub_gains");
}

TEST_CASE("an identified model round-trips") {
  const bool tip = GENERATE(false, true);
  Eigen::VectorXd f(3), g(3), z(3), t(3);
  f << 25.46, 77.56, 143.7;
  g << 5.0933125, 10.4513729, 13.9458447;
  z << 0.0199804, 0.0120159, 0.0079952;
  t << -1.5555883, 1.2680757, -1.0520424;
  const ModalModel<double> model(0.39953043, 2 * M_PI * f, g, tip ? std::optional<Eigen::VectorXd>(t) : std::nullopt, z);
  const Parameters read = round_trip(parameters_of(model));
  CHECK(read.identified());
  const ArmModel built = arm_model(read);
  CHECK(built.source() == ModelSource::identified_modes);
  CHECK(built.beam_modes() == nullptr);
  const ModalModel<double>& back = built.modal();
  REQUIRE(back.modes() == 3);
  CHECK(back.total_inertia() == model.total_inertia());
  for (int i = 0; i < 3; ++i) {
    // Hz in the file: omega -> f -> omega loses at most a rounding or two.
    CHECK(back.frequencies()(i) == Approx(model.frequencies()(i)).epsilon(1e-15));
    CHECK(back.input_gains()(i) == model.input_gains()(i));
    CHECK(back.damping()(i) == model.damping()(i));
  }
  CHECK(back.has_tip_gains() == tip);
  if (tip) CHECK(back.tip_gains() == model.tip_gains());
  CHECK(arm_model(read, 2).modes() == 2);
}

TEST_CASE("the two-link arm round-trips") {
  const two_link::TwoLinkParameters<double> arm = two_link::laboratory_two_link_arm<double>();
  const std::vector<double> damping = GENERATE(std::vector<double>{}, std::vector<double>{0.01, 0.02});
  const std::string path = file_with("two_link.yaml", write_two_link(arm, damping));
  CHECK(is_two_link_file(path));
  const TwoLinkInput read = read_two_link(path);
  CHECK(read.damping == damping);
  const auto& a = read.arm.data();
  const auto& b = arm.data();
  CHECK(a.upper_arm_length == b.upper_arm_length);
  CHECK(a.upper_arm_inertia == b.upper_arm_inertia);
  CHECK(a.elbow_mass == b.elbow_mass);
  check_same_arm(a.forearm, b.forearm);
  // The shipped file is one.
  CHECK(read_two_link(FLEXARM_DATA_DIR "/two_link_arm.yaml").arm.data().upper_arm_length == 0.3);
}

TEST_CASE("errors name the key, its value and the allowed range, where it was given") {
  const Parameters bad = parse("length: 0.7\nlinear_density: -2\nflexural_rigidity: 2\n", "arm.yaml");
  auto [field, message] = refusal([&] { arm_parameters(bad); });
  CHECK(field == "linear_density");
  CHECK_THAT(message, Catch::StartsWith("arm.yaml:2: linear_density = -2 is invalid: allowed"));
  Parameters flagged = bad;
  flagged.values["linear_density"] = Value{{-3}, true, "--linear-density"};
  CHECK_THAT(refusal([&] { arm_parameters(flagged); }).second,
             Catch::StartsWith("linear_density = -3 is invalid") && Catch::EndsWith(" (from --linear-density)"));

  const Parameters identified = parse("total_inertia: 0.4\nfrequencies_hz: [4, 3]\ninput_gains: [1, 1]\n", "id.yaml");
  std::tie(field, message) = refusal([&] { arm_model(identified); });
  CHECK(field == "frequencies_hz");
  CHECK(message == "id.yaml:2: frequencies_hz[2] = 3 is invalid: allowed a finite value > the previous one "
                   "(strictly increasing)");
  CHECK(refusal([&] { arm_model(identified, 3); }).second ==
        "modes = 3 is invalid: the identified model lists 2 frequencies");
  CHECK(refusal([&] { arm_model(identified, 0); }).second == "modes = 0 is invalid: allowed at least 1");

  std::tie(field, message) = refusal([] { parse("lenght: 0.7\n", "arm.yaml"); });
  CHECK(field == "lenght");
  CHECK(message == "arm.yaml:1: unknown key 'lenght' (did you mean 'length'?)");
  CHECK(refusal([] { parse("length: [1, 2]\n", "arm.yaml"); }).second == "arm.yaml:1: length must be a number, not a list");
  CHECK(refusal([] { parameter_file::read("/nonexistent/arm.yaml"); }).first == "/nonexistent/arm.yaml");

  Document document;
  document.lines = {{"length", {1, 2}, ""}};
  CHECK(refusal([&] { write(document); }).second == "length has 2 values: allowed 1 (a scalar key)");
  document.lines = {{"lenght", {1}, ""}};
  CHECK(refusal([&] { write(document); }).first == "lenght");
  document.lines = {{"damping", {}, ""}};
  CHECK(refusal([&] { write(document); }).second == "damping has 0 values: allowed at least 1");
}

TEST_CASE("a document's comments frame its lines") {
  Document document;
  document.header = {"an arm"};
  document.lines = {{"length", {0.7}, "l [m]"}, {"damping", {0.01}, ""}};
  document.footer = {"end"};
  CHECK(write(document) == "# an arm\nlength: 0.7  # l [m]\ndamping: [0.01]\n# end\n");
}

TEST_CASE("the joint friction's keys: read into an arm and an identified model, written back, absent by default") {
  const std::string keys =
      "viscous_friction: 0.02\ncoulomb_friction: 0.1\nstatic_friction: 0.15\nstribeck_velocity: 0.05\n";
  const auto same = [](const JointFriction<double>& friction) {
    CHECK(friction.viscous() == 0.02);
    CHECK(friction.coulomb() == 0.1);
    CHECK(friction.static_friction() == 0.15);
    CHECK(friction.stribeck_velocity() == 0.05);
  };
  const Parameters physical = parse(
      "length: 0.7\nlinear_density: 2.975\nflexural_rigidity: 2.4507\nhub_inertia: 1.95e-3\n" + keys, "arm.yaml");
  const auto arm = arm_parameters(physical);
  REQUIRE(arm);
  same(arm->friction());
  same(arm_model(physical, 2).modal().friction());  // the arm's friction is its modal model's
  same(arm_parameters(parse(write(parameters_of(arm->data())), "written.yaml"))->friction());
  const Parameters identified =
      parse("total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [1.5, 1.2]\n" + keys, "model.yaml");
  const ModalModel<double> model = arm_model(identified).modal();
  same(model.friction());
  same(arm_model(parse(write(parameters_of(model)), "written.yaml")).modal().friction());
  // Without friction no key is written: the file of a frictionless arm is what it is without the keys.
  CHECK(write(parameters_of(paper_arm<double>().data())).find("friction") == std::string::npos);
  CHECK(arm_model(parse("total_inertia: 0.4\nfrequencies_hz: [4]\ninput_gains: [1.5]\n", "m.yaml")).modal().friction().is_zero());
  // A bad value names its key and line; a breakaway peak without its Stribeck velocity names static_friction.
  const auto bad = refusal([] {
    arm_model(parse("total_inertia: 0.4\nfrequencies_hz: [4]\ninput_gains: [1.5]\ncoulomb_friction: -1\n", "m.yaml"));
  });
  CHECK(bad.first == "coulomb_friction");
  CHECK(bad.second.find("m.yaml:4: coulomb_friction = -1 is invalid") != std::string::npos);
  const auto peak = refusal([] {
    arm_model(parse("total_inertia: 0.4\nfrequencies_hz: [4]\ninput_gains: [1.5]\nstatic_friction: 0.2\n", "m.yaml"));
  });
  CHECK(peak.first == "static_friction");
  CHECK(peak.second.find("m.yaml:4: static_friction = 0.2 > coulomb_friction = 0 needs a stribeck_velocity > 0") !=
        std::string::npos);
}
