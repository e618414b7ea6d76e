// Bad input, end to end: each gets one line on stderr naming the problem, exit status 2 for a usage error
// and 1 for a failure, nothing on stdout, and no output file created or truncated (bad_input.hpp). The optimal
// profiles' and the identification's cases are in cli_errors_optimal_identify.cpp, in the same executable.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <string>
#include <vector>

#include "bad_input.hpp"
#include "cli_runner.hpp"

using cli_test::arm_tail;
using cli_test::run;
using cli_test::BadCase;
using cli_test::check_bad;
using cli_test::write;

namespace {

/// The arguments with the flags of an identified two-mode model after them.
std::vector<std::string> with_identified(std::vector<std::string> args) {
  args.insert(args.end(), {"--total-inertia", "0.4", "--frequencies-hz", "4,12", "--input-gains", "5,10"});
  return args;
}

}  // namespace

TEST_CASE("usage errors: unknown flag or subcommand, wrong type on a flag, bad option values (exit 2)", "[slow]") {
  const std::string folder = cli_test::scratch_folder("usage");
  const std::vector<BadCase> cases = {
      {{"plan", "--lenght", "0.7"}, 2, {"unknown option '--lenght'", "did you mean '--length'"}},
      {{"plna"}, 2, {"unknown subcommand 'plna'", "did you mean 'plan'"}},
      {{"plan", "extra"}, 2, {"'extra'"}},
      {{}, 2, {"subcommand"}},
      {{"plan", "--length", "abc"}, 2, {"--length", "abc"}},
      {{"plan", "--modes", "two"}, 2, {"--modes"}},
      {{"plan", "--damping", "0.1,x"}, 2, {"--damping"}},
      {{"plan", "--time", "0"}, 2, {"--time", "> 0"}},
      {{"plan", "--time", "-1"}, 2, {"--time"}},
      {{"plan", "--rate", "0"}, 2, {"--rate"}},
      {{"plan", "--modes", "0"}, 2, {"--modes"}},
      {{"plan", "--degree", "18"}, 2, {"degree = 18", "odd", "--degree"}},
      {{"plan", "--degree", "13"}, 2, {"degree = 13", "--degree"}},
      {{"plan", "--robust", "4"}, 2, {"--robust"}},
      {{"plan", "--from", "nan"}, 2, {"--from"}},
      {{"plan", "--format", "xml"}, 2, {"--format", "xml", "csv, json, cpp"}},
      {{"plan", "--format", "cpp", "--name", "1st_move"}, 2, {"--name", "1st_move", "C++ identifier"}},
      {{"plan", "--format", "cpp", "--name", "double"}, 2, {"--name", "\"double\"", "not a keyword"}},
      {{"plan", "--format", "cpp", "--scalar", "half"}, 2, {"--scalar", "half", "float or double"}},
      {{"plan", "--name", "move"}, 2, {"--name applies only to --format cpp"}},
      {{"plan", "--scalar", "float"}, 2, {"--scalar applies only to --format cpp"}},
      {{"modes", "--format", "yaml"}, 2, {"--format"}},
      {{"plan", "--from-deflection", "0.1,0.2"}, 2, {"--from-deflection", "3 modes"}},
      {{"simulate", "--kp", "10"}, 2, {"--kp", "--kd"}},
      {{"simulate", "--initial-deflection", "1"}, 2, {"--initial-deflection"}},
      {{"figures"}, 2, {"--out"}},
      // Every invalid physical value, given as a flag.
      {{"plan", "--length", "0"}, 2, {"length = 0", "> 0", "--length"}},
      {{"plan", "--length", "-0.7"}, 2, {"length", "--length"}},
      {{"plan", "--length", "inf"}, 2, {"length", "--length"}},
      {{"plan", "--linear-density", "0"}, 2, {"linear_density", "--linear-density"}},
      {{"plan", "--flexural-rigidity", "-2"}, 2, {"flexural_rigidity", "--flexural-rigidity"}},
      {{"plan", "--hub-inertia", "-1e-3"}, 2, {"hub_inertia", ">= 0", "--hub-inertia"}},
      {{"plan", "--payload-mass", "-0.1"}, 2, {"payload_mass", "--payload-mass"}},
      {{"plan", "--payload-inertia", "-1"}, 2, {"payload_inertia", "--payload-inertia"}},
      {{"plan", "--damping", "1"}, 2, {"damping", "[0, 1)", "--damping"}},
      {{"plan", "--damping", "-0.1"}, 2, {"damping", "--damping"}},
      {{"plan", "--damping", "0.01,0.02"}, 2, {"damping", "3 modes"}},
      {{"plan", "--total-inertia", "0", "--frequencies-hz", "4,12", "--input-gains", "5,10"}, 2, {"total_inertia", "--total-inertia"}},
      {{"plan", "--total-inertia", "0.4", "--frequencies-hz", "12,4", "--input-gains", "5,10"}, 2, {"frequencies_hz[2]", "increasing"}},
      {{"plan", "--total-inertia", "0.4", "--frequencies-hz", "4,12", "--input-gains", "5,0"}, 2, {"input_gains[2]", "--input-gains"}},
      {{"plan", "--total-inertia", "0.4", "--frequencies-hz", "4,12"}, 1, {"input_gains is missing"}},
  };
  for (const auto& bad : cases) check_bad(bad, folder, bad.args.empty() || bad.args[0] != "figures");
}

TEST_CASE("failures in the parameter file: missing, unreadable, malformed, unknown key, wrong type (exit 1)") {
  const std::string folder = cli_test::scratch_folder("file");
  ::mkdir((folder + "/sub").c_str(), 0755);
  write(folder, "malformed.yaml", "length: [0.7\n" + arm_tail);
  write(folder, "tabs.yaml", "length: 0.7\n  linear_density: : 2\n");
  write(folder, "unknown.yaml", "lenght: 0.7\n" + arm_tail);
  write(folder, "unknown2.yaml", "length: 0.7\n" + arm_tail + "payload_mas: 1\n");
  write(folder, "text.yaml", "length: long\n" + arm_tail);
  write(folder, "list.yaml", "length: [0.7, 0.8]\n" + arm_tail);
  write(folder, "map.yaml", "length: {value: 0.7}\n" + arm_tail);
  write(folder, "null.yaml", "length:\n" + arm_tail);
  write(folder, "scalar.yaml", "just a string\n");
  write(folder, "empty.yaml", "");
  write(folder, "missing_key.yaml", arm_tail);
  write(folder, "twice.yaml", "length: 0.7\nlength: 0.8\n" + arm_tail);
  write(folder, "mixed.yaml", "length: 0.7\ntotal_inertia: 0.4\nfrequencies_hz: [4]\ninput_gains: [5]\n");
  write(folder, "damping_text.yaml", "length: 0.7\n" + arm_tail + "damping: [0.01, high, 0.03]\n");
  const std::vector<BadCase> cases = {
      {{"plan", "--params", "{DIR}/nope.yaml"}, 1, {"nope.yaml", "No such file"}},
      {{"plan", "--params", "{DIR}/sub"}, 1, {"sub", "directory"}},
      {{"plan", "--params", "{DIR}/malformed.yaml"}, 1, {"malformed.yaml:", "malformed YAML"}},
      {{"plan", "--params", "{DIR}/tabs.yaml"}, 1, {"tabs.yaml:", "malformed YAML"}},
      {{"plan", "--params", "{DIR}/unknown.yaml"}, 1, {"unknown.yaml:1", "unknown key 'lenght'", "did you mean 'length'"}},
      {{"plan", "--params", "{DIR}/unknown2.yaml"}, 1, {"unknown2.yaml:6", "'payload_mas'", "'payload_mass'"}},
      {{"plan", "--params", "{DIR}/text.yaml"}, 1, {"text.yaml:1", "length must be a number", "'long'"}},
      {{"plan", "--params", "{DIR}/list.yaml"}, 1, {"list.yaml:1", "not a list"}},
      {{"plan", "--params", "{DIR}/map.yaml"}, 1, {"map.yaml:1", "not a mapping"}},
      {{"plan", "--params", "{DIR}/null.yaml"}, 1, {"null.yaml:1", "length"}},
      {{"plan", "--params", "{DIR}/scalar.yaml"}, 1, {"scalar.yaml", "mapping"}},
      {{"plan", "--params", "{DIR}/empty.yaml"}, 1, {"empty.yaml", "empty"}},
      {{"plan", "--params", "{DIR}/missing_key.yaml"}, 1, {"missing_key.yaml", "missing key length"}},
      {{"plan", "--params", "{DIR}/twice.yaml"}, 1, {"twice.yaml:2", "twice"}},
      {{"plan", "--params", "{DIR}/mixed.yaml"}, 1, {"mixed.yaml:1", "cannot mix", "length"}},
      {{"plan", "--params", "{DIR}/damping_text.yaml"}, 1, {"damping_text.yaml:6", "damping must be a number", "'high'"}},
  };
  for (const auto& bad : cases) check_bad(bad, folder);
}

TEST_CASE("every invalid physical value in the file names the file, the line and the key (exit 1)") {
  const std::string folder = cli_test::scratch_folder("physical");
  struct Value {
    std::string key, value, says;
  };
  const std::vector<Value> values = {
      {"length", "0", "length = 0"},           {"length", "-0.7", "length"},
      {"length", ".inf", "length"},            {"length", ".nan", "length"},
      {"linear_density", "0", "linear_density"}, {"linear_density", "-2.975", "linear_density"},
      {"flexural_rigidity", "0", "flexural_rigidity"}, {"flexural_rigidity", "-1", "flexural_rigidity"},
      {"hub_inertia", "-1.95e-3", "hub_inertia"}, {"payload_mass", "-0.117", "payload_mass"},
      {"payload_inertia", "-1e-4", "payload_inertia"}, {"damping", "[0.01, 1.5, 0.01]", "damping[2]"},
      {"damping", "-0.2", "damping[1]"},
  };
  const std::vector<std::string> keys = {"length", "linear_density", "flexural_rigidity", "hub_inertia", "payload_mass",
                                         "payload_inertia", "damping"};
  const std::vector<std::string> good = {"0.7", "2.975", "2.4507", "1.95e-3", "0.117", "0", "0"};
  for (const auto& bad : values) {
    std::string text;
    int line = 0;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      text += keys[k] + ": " + (keys[k] == bad.key ? bad.value : good[k]) + "\n";
      if (keys[k] == bad.key) line = static_cast<int>(k) + 1;
    }
    write(folder, "arm.yaml", text);
    check_bad({{"plan", "--params", "{DIR}/arm.yaml"}, 1, {"arm.yaml:" + std::to_string(line) + ": ", bad.says, "invalid"}},
              folder, bad.key == "length");
  }
  // Identified models.
  write(folder, "identified.yaml", "total_inertia: -0.4\nfrequencies_hz: [4, 12]\ninput_gains: [5, 10]\n");
  check_bad({{"plan", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:1", "total_inertia"}}, folder, false);
  write(folder, "identified.yaml", "total_inertia: 0.4\nfrequencies_hz: [4, 4]\ninput_gains: [5, 10]\n");
  check_bad({{"plan", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:2", "frequencies_hz[2]"}}, folder, false);
  write(folder, "identified.yaml", "total_inertia: 0.4\nfrequencies_hz: [0, 4]\ninput_gains: [5, 10]\n");
  check_bad({{"plan", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:2", "frequencies_hz[1]"}}, folder, false);
  write(folder, "identified.yaml", "total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [5, 0]\n");
  check_bad({{"plan", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:3", "input_gains[2]"}}, folder, false);
  write(folder, "identified.yaml", "total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [5]\n");
  check_bad({{"plan", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:3", "input_gains lists 1"}}, folder, false);
}

TEST_CASE("the elastic joint's keys: a bad rotor inertia or stiffness, or either with an identified model") {
  const std::string folder = cli_test::scratch_folder("elastic");
  const std::string arm = "length: 0.7\n" + arm_tail;  // five lines: the elastic keys are on lines 6 and 7
  // Flags: exit 2, the message names the field, its value and the allowed range, and the flag.
  const std::vector<BadCase> usage = {
      {{"plan", "--rotor-inertia", "-1"}, 2, {"rotor_inertia = -1", "a finite value >= 0", "--rotor-inertia"}},
      {{"plan", "--rotor-inertia", "inf"}, 2, {"rotor_inertia = inf", ">= 0", "--rotor-inertia"}},
      {{"plan", "--joint-stiffness", "0"}, 2, {"joint_stiffness = 0", "a value > 0", "--joint-stiffness"}},
      {{"plan", "--joint-stiffness", "-100"}, 2, {"joint_stiffness = -100", "> 0", "--joint-stiffness"}},
      {{"plan", "--joint-stiffness", "nan"}, 2, {"joint_stiffness = nan", "> 0", "--joint-stiffness"}},
      {{"simulate", "--joint-stiffness", "0"}, 2, {"joint_stiffness = 0", "--joint-stiffness"}},
      {{"modes", "--rotor-inertia", "-1"}, 2, {"rotor_inertia = -1", "--rotor-inertia"}},
      {with_identified({"plan", "--joint-stiffness", "100"}), 2, {"cannot mix", "'joint_stiffness'", "identified"}},
      {with_identified({"plan", "--rotor-inertia", "1"}), 2, {"cannot mix", "'rotor_inertia'", "identified"}},
  };
  for (const auto& bad : usage) check_bad(bad, folder, bad.args[0] != "modes");
  // The file: exit 1, the message names the file's line.
  struct Value {
    std::string text, says;
  };
  const std::vector<Value> values = {
      {"rotor_inertia: -1\n", "arm.yaml:6: rotor_inertia = -1 is invalid: allowed a finite value >= 0"},
      {"rotor_inertia: .nan\n", "arm.yaml:6: rotor_inertia = nan"},
      {"rotor_inertia: 1\njoint_stiffness: 0\n", "arm.yaml:7: joint_stiffness = 0 is invalid: allowed a value > 0"},
      {"rotor_inertia: 1\njoint_stiffness: -.inf\n", "arm.yaml:7: joint_stiffness = -inf"},
      {"rotor_inertia: 1\njoint_stiffness: .nan\n", "arm.yaml:7: joint_stiffness = nan"},
  };
  for (const auto& bad : values) {
    write(folder, "arm.yaml", arm + bad.text);
    check_bad({{"plan", "--params", "{DIR}/arm.yaml"}, 1, {bad.says}}, folder);
  }
  write(folder, "identified.yaml", "total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [5, 10]\njoint_stiffness: 100\n");
  check_bad({{"plan", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:4", "cannot mix", "'joint_stiffness'"}},
            folder);
  write(folder, "identified.yaml", "rotor_inertia: 1\ntotal_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [5, 10]\n");
  check_bad({{"simulate", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:1", "cannot mix", "'rotor_inertia'"}},
            folder);
}

TEST_CASE("the joint friction's keys (docs/friction.md): each bad value as a flag, in a file, with an identified model") {
  const std::string folder = cli_test::scratch_folder("friction");
  // Flags: exit 2, the message names the field, its value and the allowed range, and the flag.
  const std::vector<BadCase> usage = {
      {{"plan", "--viscous-friction", "-0.02"}, 2, {"viscous_friction = -0.02", ">= 0", "--viscous-friction"}},
      {{"plan", "--viscous-friction", "inf"}, 2, {"viscous_friction = inf", "finite", "--viscous-friction"}},
      {{"plan", "--coulomb-friction", "-0.1"}, 2, {"coulomb_friction = -0.1", ">= 0", "--coulomb-friction"}},
      {{"simulate", "--coulomb-friction", "nan"}, 2, {"coulomb_friction = nan", "--coulomb-friction"}},
      {{"plan", "--coulomb-friction", "0.2", "--static-friction", "0.1"}, 2,
       {"static_friction = 0.1", ">= coulomb_friction = 0.2", "--static-friction"}},
      {{"plan", "--static-friction", "0.15"}, 2, {"static_friction = 0.15", "stribeck_velocity > 0", "--static-friction"}},
      {{"plan", "--static-friction", "0.15", "--stribeck-velocity", "-1"}, 2,
       {"stribeck_velocity = -1", "> 0", "--stribeck-velocity"}},
      {with_identified({"plan", "--coulomb-friction", "-1"}), 2, {"coulomb_friction = -1", "--coulomb-friction"}},
      {{"simulate", "--plant-friction-scale", "-1"}, 2, {"--plant-friction-scale", ">= 0", "-1"}},
      {{"simulate", "--plant-friction-scale", "nan"}, 2, {"--plant-friction-scale", "finite"}},
  };
  for (const auto& bad : usage) check_bad(bad, folder);
  // The file: exit 1, the message names the file's line (as every value of the file).
  struct Value {
    std::string text, says;
  };
  const std::string arm = "length: 0.7\n" + arm_tail;  // five lines: the friction keys start on line 6
  const std::vector<Value> values = {
      {"viscous_friction: -1\n", "arm.yaml:6: viscous_friction = -1 is invalid: allowed a finite value >= 0"},
      {"coulomb_friction: .nan\n", "arm.yaml:6: coulomb_friction = nan"},
      {"coulomb_friction: 0.1\nstatic_friction: 0.05\n", "arm.yaml:7: static_friction = 0.05 is invalid"},
      {"coulomb_friction: 0.1\nstatic_friction: 0.15\nstribeck_velocity: 0\n", "arm.yaml:8: stribeck_velocity = 0"},
  };
  for (const auto& bad : values) {
    write(folder, "arm.yaml", arm + bad.text);
    check_bad({{"plan", "--params", "{DIR}/arm.yaml"}, 1, {bad.says}}, folder);
  }
  write(folder, "identified.yaml",
        "total_inertia: 0.4\nfrequencies_hz: [4, 12]\ninput_gains: [5, 10]\nviscous_friction: -0.5\n");
  check_bad({{"simulate", "--params", "{DIR}/identified.yaml"}, 1, {"identified.yaml:4", "viscous_friction = -0.5"}},
            folder);
}

TEST_CASE("outputs that cannot be written: missing folder, a file as folder, a read-only place (exit 1)") {
  const std::string folder = cli_test::scratch_folder("output");
  write(folder, "plain", "a file, not a folder\n");
  const std::vector<BadCase> cases = {
      {{"plan", "-o", "{DIR}/missing/out.csv"}, 1, {"cannot write", "missing", "No such file"}},
      {{"plan", "-o", "{DIR}/plain/out.csv"}, 1, {"cannot write", "not a folder"}},
      {{"plan", "-o", "{DIR}/"}, 1, {"cannot write", "folder"}},
      {{"plan", "-o", "{DIR}"}, 1, {"cannot write", "folder"}},
      // Tests run as root, who ignores permission bits: /proc refuses new files to everyone.
      {{"plan", "-o", "/proc/flexarm-out.csv"}, 1, {"cannot write", "/proc"}},
      {{"plan", "--plot", "{DIR}/missing/p.svg"}, 1, {"cannot write", "p.svg"}},
      {{"modes", "-o", "/proc/flexarm-modes.txt"}, 1, {"/proc"}},
      {{"simulate", "-o", "{DIR}/missing/run.csv"}, 1, {"cannot write"}},
      {{"figures", "--out", "{DIR}/plain"}, 1, {"plain"}},
      {{"figures", "--out", "/proc/flexarm-figures"}, 1, {"/proc"}},
      {{"plan", "--plot", "{DIR}/p.svg"}, 1, {"gnuplot is not installed"}, "FLEXARM_GNUPLOT=/nonexistent/gnuplot"},
      {{"plan", "--plot", "{DIR}/p.svg"}, 1, {"gnuplot is not installed"}, "PATH=/nonexistent"},
  };
  for (const auto& bad : cases) check_bad(bad, folder, bad.args[1] != "-o" && bad.args[0] != "figures");
  CHECK_FALSE(cli_test::exists(folder + "/p.svg"));
  CHECK_FALSE(cli_test::exists("/proc/flexarm-figures"));
}

TEST_CASE("a failure after the work leaves an existing output untouched: gnuplot fails, the CSV is not replaced") {
  const std::string folder = cli_test::scratch_folder("late");
  write(folder, "existing.csv", "precious\n");
  write(folder, "fail.sh", "#!/bin/sh\necho 'gnuplot: broken' >&2\nexit 3\n");
  REQUIRE(std::system(("chmod +x " + cli_test::shell_quoted(folder + "/fail.sh")).c_str()) == 0);
  const auto result = run({"plan", "-o", folder + "/existing.csv", "--plot", folder + "/p.svg"},
                          "FLEXARM_GNUPLOT=" + cli_test::shell_quoted(folder + "/fail.sh"));
  CHECK(result.status == 1);
  CHECK(result.err.find("gnuplot failed: gnuplot: broken") != std::string::npos);
  CHECK(cli_test::line_count(result.err) == 1);
  CHECK(cli_test::read_file(folder + "/existing.csv") == "precious\n");
  CHECK_FALSE(cli_test::exists(folder + "/p.svg"));
  CHECK(std::system(("test $(ls -A " + cli_test::shell_quoted(folder) + " | wc -l) -eq 2").c_str()) == 0);
}

TEST_CASE("the rest of docs/errors.md's bad-input table: state-to-state, simulate and numerical limits", "[slow]") {
  const std::string folder = cli_test::scratch_folder("table");
  const std::vector<BadCase> usage = {
      {{"plan", "--to", "nan"}, 2, {"--to must be a finite angle"}},
      {{"plan", "--from-rate", "x"}, 2, {"--from-rate", "x"}},
      {{"plan", "--to-rate", "inf"}, 2, {"final.angle_rate", "(from --to-*)"}},
      {{"plan", "--to-deflection", "1,2"}, 2, {"--to-deflection lists 2 values for 3 modes"}},
      {{"plan", "--from-deflection-rate", "1,2,3,4"}, 2, {"--from-deflection-rate lists 4 values"}},
      {{"plan", "--robust", "2", "--from-rate", "1"}, 2, {"robust_order = 2", "state-to-state", "--robust"}},
      {{"plan", "--degree", "301"}, 2, {"degree = 301", "to 255", "--degree"}},
      {{"plan", "--modes", "65"}, 2, {"--modes", "65", "1 to 64"}},
      {{"plan", "--params"}, 2, {"--params", "FILE"}},
      {{"plan", "--time", "1e6", "--rate", "1e3"}, 2, {"--time x --rate", "at most 50 million"}},
      {{"plan", "--total-inertia", "0.4", "--frequencies-hz", "4,12", "--input-gains", "5,10", "--tip-gains", "1"}, 2,
       {"tip_gains lists 1 value for 2 modes", "--tip-gains"}},
      {{"modes", "--plot", "{DIR}/m.svg", "--total-inertia", "0.4", "--frequencies-hz", "4,12", "--input-gains", "5,10"},
       2, {"--plot draws the mode shapes"}},
      {{"simulate", "--plant-modes", "0"}, 2, {"--plant-modes", "1 to 64"}},
      {{"simulate", "--stiffness-scale", "0"}, 2, {"--stiffness-scale", "> 0"}},
      {{"simulate", "--payload-scale", "-1"}, 2, {"--payload-scale", ">= 0"}},
      {{"simulate", "--plant-damping", "1.5"}, 2, {"damping[1] = 1.5", "--plant-damping"}},
      {{"simulate", "--plant-damping", "0.1,0.2"}, 2,
       {"damping lists 2 ratios for 3 modes: give one ratio for all of them, or one for each mode", "--plant-damping"}},
      {{"plan", "--from-deflection", "0.001"}, 2, {"--from-deflection lists 1 value for 3 modes"}},
      {{"plan", "--rate", "1e8"}, 2, {"asks for 200000000 samples: at most 50 million"}},
      {{"simulate", "--initial-angle", "nan"}, 2, {"initial.angle = nan"}},
      {{"simulate", "--initial-rate", "inf"}, 2, {"initial.angle_rate = inf"}},
      {{"simulate", "--initial-deflection-rate", "1,2"}, 2, {"--initial-deflection-rate lists 2 values"}},
      {{"simulate", "--kd", "3"}, 2, {"--kd needs --kp > 0"}},
      {{"simulate", "--settle", "-1"}, 2, {"--settle", ">= 0"}},
      {{"simulate", "--torque-limit", "0"}, 2, {"--torque-limit", "> 0"}},
      {{"simulate", "--replan-at", "2"}, 2, {"--replan-at = 2", "(0, T) = (0, 2) s"}},
      {{"simulate", "--replan-at", "0"}, 2, {"--replan-at = 0", "(0, T)"}},
      {{"simulate", "--replan-at", "nan"}, 2, {"--replan-at = nan", "(0, T)"}},
      {{"simulate", "--disturbance-time", "0.5"}, 2, {"--disturbance-time and --disturbance-torque-impulse go together"}},
      {{"simulate", "--disturbance-time", "2", "--disturbance-torque-impulse", "0.1"}, 2,
       {"--disturbance-time = 2", "[0, T) = [0, 2) s"}},
      {{"simulate", "--disturbance-time", "-inf", "--disturbance-torque-impulse", "0.1"}, 2, {"--disturbance-time = -inf"}},
      {{"simulate", "--disturbance-time", "0.5", "--disturbance-torque-impulse", "inf"}, 2,
       {"--disturbance-torque-impulse = inf", "finite impulse"}},
      {{"simulate", "--disturbance-time", "0.5", "--disturbance-torque-impulse", "0.1", "--replan-at", "0.5"}, 2,
       {"--replan-at = 0.5 comes before the disturbance pulse ends at 0.501 s"}},
      {{"figures", "--out", "{DIR}/f", "-o", "{DIR}/y.csv"}, 2, {"figures writes into --out DIR"}},
      {{"figures", "--out", "{DIR}/f", "--total-inertia", "0.4", "--frequencies-hz", "4", "--input-gains", "5"}, 2,
       {"figures needs a physical arm"}},
  };
  for (const auto& bad : usage) check_bad(bad, folder, bad.args[0] != "figures" && bad.args[0] != "modes");
  // Where double cannot carry the computation (docs/accuracy.md, Numerical limits): exit 1, no output.
  std::vector<BadCase> limits = {
      {{"plan", "--time", "1e-40"}, 1, {"the plan overflows", "duration = 1e-40"}},
      {{"plan", "--time", "1e-3"}, 1, {"cannot be computed accurately", "duration = 0.001", "from the state asked for"}},
      {{"plan", "--total-inertia", "0.4", "--frequencies-hz", "4,4.00000000001", "--input-gains", "5,10"}, 1,
       {"too close", "frequencies[1] = "}},
      // Found by fuzzing: valid but extreme arm data once made the root scan loop forever. From a flag: exit 2.
      {{"plan", "--length", "1e-320"}, 2, {"cannot compute 3 modes accurately", "beam modes", "dimensionless"}},
  };
  // Found by fuzzing: yaml-cpp's message quoted a raw newline, and the error took two lines. Control characters
  // in any message are now escaped (\n, \xNN).
  limits.push_back({{"plan", "--params", FLEXARM_DATA_DIR "/../fuzz/corpus/parameters/regression-newline-in-message"},
                    1, {"malformed YAML", "\\n"}});
  for (const auto& bad : limits) check_bad(bad, folder);
  CHECK_FALSE(cli_test::exists(folder + "/f"));
}
