// flexarm plan and modes, end to end: the default profile matches the library's evaluator to the last digit.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "flexarm/beam_modes.hpp"
#include "flexarm/table_export/table_header.hpp"
#include "flexarm/planner.hpp"
#include "table.hpp"

using cli_test::parse_csv;
using cli_test::run;

namespace {

flexarm::Plan<double> paper_plan(double duration = 2, int modes = 3) {
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), modes);
  flexarm::RestToRest<double> move;
  move.final_angle = 90 * 0.017453292519943295769236907684886;
  move.duration = duration;
  return flexarm::plan_rest_to_rest(model, move);
}

}  // namespace

TEST_CASE("plan with no arguments prints the paper's profile, the library's torque at every row to the last digit") {
  const auto result = run({"plan"});
  REQUIRE(result.status == 0);
  CHECK(result.err.empty());
  const auto csv = parse_csv(result.out);
  const std::vector<std::string> header = {"t", "tau", "y", "theta", "theta_dot", "theta_c", "theta_c_dot", "y_tip",
                                           "delta_1", "delta_2", "delta_3", "delta_dot_1", "delta_dot_2", "delta_dot_3"};
  REQUIRE(csv.header == header);
  REQUIRE(csv.rows.size() == 2001);  // t = k / 1000, k = 0..2000

  const auto plan = paper_plan();
  REQUIRE(plan.degree() == 19);
  auto sample = plan.make_sample();
  // The end rows are the move's own rest states, printed exactly: the angle asked for, zero everywhere else (the
  // torque too: degree 19 leaves y_d's derivatives zero at the ends through order 9, beyond the 8 that tau reads).
  const auto rest_row = [](const std::string& t, const std::string& angle) {
    return std::vector<std::string>{t, "0", angle, angle, "0", angle, "0", angle, "0", "0", "0", "0", "0", "0"};
  };
  CHECK(csv.rows.front() == rest_row("0", "0"));
  CHECK(csv.rows.back() == rest_row("2", flexarm::cli::format_number(90 * 0.017453292519943295769236907684886)));
  for (std::size_t k = 1; k + 1 < csv.rows.size(); ++k) {
    const auto& row = csv.rows[k];
    REQUIRE(row.size() == header.size());
    const double t = static_cast<double>(k) / 1000.0;
    REQUIRE(row[0] == flexarm::cli::format_number(t));
    // The torque column is plan.torque(t), printed in full: same spelling, and it reads back bit for bit.
    REQUIRE(row[1] == flexarm::cli::format_number(plan.torque(t)));
    REQUIRE(std::strtod(row[1].c_str(), nullptr) == plan.torque(t));
    plan.evaluate(t, sample);
    const double expected[] = {sample.output, sample.angle, sample.angle_rate, sample.clamped_angle,
                               sample.clamped_angle_rate, sample.tip_angle, sample.deflection(0), sample.deflection(1),
                               sample.deflection(2), sample.deflection_rate(0), sample.deflection_rate(1),
                               sample.deflection_rate(2)};
    for (std::size_t c = 0; c < 12; ++c) REQUIRE(std::strtod(row[c + 2].c_str(), nullptr) == expected[c]);
  }
}

TEST_CASE("modes prints the paper's three frequencies") {
  const auto result = run({"modes"});
  REQUIRE(result.status == 0);
  CHECK(result.out.find("4.0524") != std::string::npos);
  CHECK(result.out.find("12.3440") != std::string::npos);
  CHECK(result.out.find("22.8727") != std::string::npos);
  CHECK(result.out.find("J = ") != std::string::npos);

  const auto json = nlohmann::json::parse(run({"modes", "--format", "json"}).out);
  REQUIRE(json["model"]["modes"].size() == 3);
  // half a unit of the printed 4th decimal
  CHECK(json["model"]["modes"][0]["frequency_hz"].get<double>() == Approx(4.0524).margin(5e-5));
  const auto csv = parse_csv(run({"modes", "--format", "csv", "--modes", "5"}).out);
  CHECK(csv.rows.size() == 5);
  CHECK(csv.header.front() == "mode");
}

TEST_CASE("an elastic joint: modes lists psi_R beside phi'(0), the CSVs gain theta_m, an infinite k is the rigid arm") {
  const std::string folder = cli_test::scratch_folder("elastic-plan");
  const std::string params = folder + "/arm.yaml";
  // The arm of docs/elastic_joint.md: I_R = 1 kg m^2 behind k = 100 N m/rad, no hub or payload.
  std::ofstream(params) << "length: 0.7\nlinear_density: 4\nflexural_rigidity: 0.6\nrotor_inertia: 1\n"
                           "joint_stiffness: 100\n";
  flexarm::ArmData<double> data{0.7, 4.0, 0.6, 0.0, 0.0, 0.0};
  data.rotor_inertia = 1;
  data.joint_stiffness = 100;
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::ArmParameters<double>(data), 3);

  // The modal table: psi_R (the input gains) beside phi'(0) (the hub gains), each as the library has it.
  const auto modes = parse_csv(run({"modes", "--params", params, "--format", "csv"}).out);
  const std::vector<std::string> modal_header = {"mode", "beta", "omega", "f_hz", "phi_prime_0", "psi_r",
                                                 "phi_l_over_l", "c", "zeta"};
  REQUIRE(modes.header == modal_header);
  REQUIRE(modes.rows.size() == 3);
  for (int i = 0; i < 3; ++i) {
    const auto& row = modes.rows[static_cast<std::size_t>(i)];
    CHECK(std::strtod(row[2].c_str(), nullptr) == model.frequencies()(i));
    CHECK(std::strtod(row[4].c_str(), nullptr) == model.hub_gains()(i));
    CHECK(std::strtod(row[5].c_str(), nullptr) == model.input_gains()(i));
  }
  CHECK(run({"modes", "--params", params}).out.find("psi_R") != std::string::npos);
  CHECK(run({"modes"}).out.find("psi_R") == std::string::npos);  // the paper's arm: the table as before

  // The plan: theta_m and theta_m' after theta_c', the library's motor angle at every row, bit for bit.
  const auto csv = parse_csv(run({"plan", "--params", params, "--time", "1"}).out);
  const std::vector<std::string> header = {"t", "tau", "y", "theta", "theta_dot", "theta_c", "theta_c_dot", "theta_m",
                                           "theta_m_dot", "y_tip", "delta_1", "delta_2", "delta_3", "delta_dot_1",
                                           "delta_dot_2", "delta_dot_3"};
  REQUIRE(csv.header == header);
  flexarm::RestToRest<double> move;
  move.final_angle = 90 * 0.017453292519943295769236907684886;
  move.duration = 1;
  const auto plan = flexarm::plan_rest_to_rest(model, move);
  auto sample = plan.make_sample();
  // The end rows are the rest states themselves (every angle the one asked for, every rate and deflection 0).
  CHECK(csv.rows.front()[7] == "0");
  CHECK(csv.rows.back()[7] == flexarm::cli::format_number(move.final_angle));
  CHECK(csv.rows.back()[8] == "0");
  for (std::size_t k = 50; k + 1 < csv.rows.size(); k += 50) {
    plan.evaluate(static_cast<double>(k) / 1000.0, sample);
    CHECK(std::strtod(csv.rows[k][5].c_str(), nullptr) == sample.clamped_angle);
    CHECK(std::strtod(csv.rows[k][7].c_str(), nullptr) == sample.motor_angle);
    CHECK(std::strtod(csv.rows[k][8].c_str(), nullptr) == sample.motor_angle_rate);
  }

  // simulate: the same two columns; the rigid joint's CSV keeps its columns.
  const auto simulated = parse_csv(run({"simulate", "--params", params, "--time", "1", "--settle", "0.2"}).out);
  CHECK(simulated.header[6] == "theta_m");
  CHECK(simulated.header[7] == "theta_m_dot");
  CHECK(parse_csv(run({"simulate", "--time", "1", "--settle", "0.2"}).out).header[6] == "y_tip");

  // k infinite is the paper's rigid joint, where I_R adds to J0: the same bytes as that arm with J0 = 1.
  const auto infinite = run({"plan", "--params", params, "--joint-stiffness", "inf"});
  const auto rigid = run({"plan", "--length", "0.7", "--linear-density", "4", "--flexural-rigidity", "0.6",
                          "--hub-inertia", "1", "--payload-mass", "0", "--payload-inertia", "0"});
  REQUIRE(infinite.status == 0);
  CHECK(infinite.out == rigid.out);
  CHECK(parse_csv(infinite.out).header[7] == "y_tip");
}

TEST_CASE("an output file holds the same bytes as stdout, written atomically, no temporary file left") {
  const std::string folder = cli_test::scratch_folder("plan-o");
  const std::string path = folder + "/move.csv";
  const auto to_file = run({"plan", "--to", "45", "--time", "1.5", "-o", path});
  REQUIRE(to_file.status == 0);
  CHECK(to_file.out.empty());
  const auto to_stdout = run({"plan", "--to", "45", "--time", "1.5"});
  CHECK(cli_test::read_file(path) == to_stdout.out);
  const auto listing = run({"modes", "-o", folder + "/modes.txt"});
  REQUIRE(listing.status == 0);
  CHECK(std::system(("test $(ls -A " + cli_test::shell_quoted(folder) + " | wc -l) -eq 2").c_str()) == 0);
}

TEST_CASE("an output to /dev/null is written in place: a special file is never replaced by a rename") {
  const auto result = run({"plan", "-o", "/dev/null"});
  CHECK(result.status == 0);
  struct stat info {};
  REQUIRE(::stat("/dev/null", &info) == 0);
  CHECK(S_ISCHR(info.st_mode));
  CHECK(run({"plan", "--plot", "/dev/null"}).status == 1);
  REQUIRE(::stat("/dev/null", &info) == 0);
  CHECK(S_ISCHR(info.st_mode));
}

TEST_CASE("the sample grid is t = k / rate before T, then T itself") {
  const auto fast = parse_csv(run({"plan", "--rate", "10000"}).out);
  CHECK(fast.rows.size() == 20001);
  CHECK(fast.rows[3][0] == flexarm::cli::format_number(3 / 10000.0));
  CHECK(fast.rows.back()[0] == "2");
  const auto odd = parse_csv(run({"plan", "--time", "1.2345"}).out);
  REQUIRE(odd.rows.size() == 1236);  // k = 0 .. 1234 (1.234 s), then T
  CHECK(odd.rows[1234][0] == flexarm::cli::format_number(1234 / 1000.0));
  CHECK(odd.rows.back()[0] == "1.2345");
  // At T the paper's torque is zero (degree 4 n_e + 7): its rounding, ~1e-16 of the 2.8 N m peak.
  CHECK(std::abs(std::strtod(odd.rows.back()[1].c_str(), nullptr)) < 1e-14);
}

TEST_CASE("plan options: degree, modes, robust order, angles in degrees, a state-to-state move") {
  const auto json = nlohmann::json::parse(run({"plan", "--format", "json", "--modes", "2", "--degree", "21"}).out);
  CHECK(json["plan"]["degree"] == 21);
  CHECK(json["model"]["modes"].size() == 2);
  CHECK(json["samples"]["t"].size() == 2001);
  // the angle printed with 17 digits: an ulp
  CHECK(json["plan"]["final_angle"].get<double>() == Approx(M_PI / 2).epsilon(1e-15));
  CHECK(json["plan"]["peak_torque"].get<double>() > 0);

  const auto robust = nlohmann::json::parse(run({"plan", "--format", "json", "--robust", "2"}).out);
  CHECK(robust["plan"]["degree"] == 31);  // 4 m n_e + 7 with m = 2
  CHECK(robust["plan"]["robust_order"] == 2);

  const auto back = parse_csv(run({"plan", "--from", "-30", "--to", "10"}).out);
  // -30 deg in rad, printed with 17 digits: a few ulps
  CHECK(std::strtod(back.rows.front()[3].c_str(), nullptr) == Approx(-M_PI / 6).epsilon(1e-14));

  const auto state = run({"plan", "--from-rate", "5", "--from-deflection", "0.001,0,0"});
  REQUIRE(state.status == 0);
  const auto csv = parse_csv(state.out);
  // the initial state as given, printed with 17 digits: an ulp of each (margin: absolute, the values are ~1e-3)
  CHECK(std::strtod(csv.rows.front()[8].c_str(), nullptr) == Approx(0.001).margin(1e-12));
  CHECK(std::strtod(csv.rows.front()[4].c_str(), nullptr) == Approx(5 * M_PI / 180).margin(1e-12));
}

TEST_CASE("parameters: a flag per key overrides the file; an identified model gives the same plan") {
  const auto heavy = nlohmann::json::parse(run({"modes", "--format", "json", "--payload-mass", "1.17"}).out);
  CHECK(heavy["arm"]["parameters"]["payload_mass"] == 1.17);
  CHECK(heavy["model"]["total_inertia"].get<double>() > 1.17 * 0.49);

  // The paper's modal data written as an identified model.
  const auto modes = nlohmann::json::parse(run({"modes", "--format", "json"}).out);
  const std::string folder = cli_test::scratch_folder("identified");
  const std::string path = folder + "/identified.yaml";
  {
    std::ofstream file(path);
    file.precision(17);
    file << "total_inertia: " << modes["model"]["total_inertia"].get<double>() << "\nfrequencies_hz: [";
    for (int i = 0; i < 3; ++i) file << (i ? ", " : "") << modes["model"]["modes"][i]["frequency_hz"].get<double>();
    file << "]\ninput_gains: [";
    for (int i = 0; i < 3; ++i) file << (i ? ", " : "") << modes["model"]["modes"][i]["input_gain"].get<double>();
    file << "]\ntip_gains: [";
    for (int i = 0; i < 3; ++i) file << (i ? ", " : "") << modes["model"]["modes"][i]["tip_gain"].get<double>();
    file << "]\n";
  }
  const auto identified = parse_csv(run({"plan", "--params", path}).out);
  const auto physical = parse_csv(run({"plan"}).out);
  REQUIRE(identified.rows.size() == physical.rows.size());
  for (std::size_t k = 0; k < physical.rows.size(); k += 100)
    CHECK(std::strtod(identified.rows[k][1].c_str(), nullptr) ==
          // the same model through frequencies, gains and J read back with 17 digits: the plan's 1e-9 relative accuracy
          Approx(std::strtod(physical.rows[k][1].c_str(), nullptr)).epsilon(1e-9).margin(1e-12));

  // Damping: one ratio for every mode.
  const auto damped = nlohmann::json::parse(run({"modes", "--format", "json", "--damping", "0.02"}).out);
  CHECK(damped["model"]["modes"][2]["damping"] == 0.02);
}

TEST_CASE("the version and help flags") {
  const auto version = run({"--version"});
  CHECK(version.status == 0);
  CHECK(version.out.rfind("flexarm ", 0) == 0);
  const auto help = run({"--help"});
  CHECK(help.status == 0);
  CHECK(help.out.find("Examples:") != std::string::npos);
  const auto plan_help = run({"plan", "--help"});
  CHECK(plan_help.status == 0);
  CHECK(plan_help.out.find("--payload-mass") != std::string::npos);
  CHECK(plan_help.out.find("--rate") != std::string::npos);
}

TEST_CASE("plan --plot writes an SVG beside the CSV") {
  const std::string folder = cli_test::scratch_folder("plot");
  const auto result = run({"plan", "-o", folder + "/p.csv", "--plot", folder + "/p.svg"});
  REQUIRE(result.status == 0);
  const std::string svg = cli_test::read_file(folder + "/p.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("<path") != std::string::npos);
}

TEST_CASE("plan --format cpp writes the plan table as a header that reads back as the library's table") {
  // The header's numbers are the float table fill_plan_table() gives, written to read back exactly: compare the
  // exported text with the library's own writer on the same plan (the firmware tests compile and run it).
  const auto result = run({"plan", "--format", "cpp", "--name", "paper_move"});
  REQUIRE(result.status == 0);
  CHECK(result.err.empty());
  CHECK(result.out == flexarm::embedded::plan_table_header(paper_plan(), "paper_move",
                                                           flexarm::embedded::TableScalar::float32));
  const auto in_double = run({"plan", "--format", "cpp", "--scalar", "double", "--modes", "10", "--time", "2"});
  REQUIRE(in_double.status == 0);
  CHECK(in_double.out == flexarm::embedded::plan_table_header(paper_plan(2, 10), "flexarm_plan",
                                                              flexarm::embedded::TableScalar::float64));
}

TEST_CASE("simulate with joint friction: tau_friction and stuck after tau, the plant's friction scaled") {
  // Coulomb friction alone (F_s = F_c): the sliding joint's friction is +-F_c exactly, and at rest stiction holds
  // it while the holding torque is within +-F_c (docs/friction.md#the-simulator). The plan without its friction
  // part, so that the joint sticks at the start and slides back and forth as the link rings.
  const std::vector<std::string> args = {"simulate", "--time", "1", "--settle", "0.5", "--coulomb-friction", "0.1",
                                         "--no-friction-compensation"};
  const auto with_scale = [&args](const char* scale) {
    auto more = args;
    more.insert(more.end(), {"--plant-friction-scale", scale});
    return parse_csv(run(more).out);
  };
  const auto csv = parse_csv(run(args).out);
  REQUIRE(csv.header.size() > 4);
  CHECK(csv.header[1] == "tau");
  CHECK(csv.header[2] == "tau_friction");
  CHECK(csv.header[3] == "stuck");
  CHECK(csv.header[4] == "theta");
  REQUIRE(csv.rows.size() == 1501);
  CHECK(csv.rows.front()[3] == "1");  // at rest under tau(0) = 0
  const auto sliding_friction_is = [](const cli_test::Csv& table, double level) {
    int sliding = 0, stuck = 0;
    for (const auto& row : table.rows) {
      const double friction = std::strtod(row[2].c_str(), nullptr), rate = std::strtod(row[7].c_str(), nullptr);
      if (row[3] == "1") {
        ++stuck;
        CHECK(std::abs(friction) <= level);  // stiction holds within +-F_s
      } else if (std::abs(rate) > 1e-9) {  // away from the rate's zeros, where a slide ends
        ++sliding;
        CHECK(friction == std::copysign(level, rate));  // F_c against theta_c' (a rigid joint), exactly
      }
    }
    CHECK(sliding > 1000);  // the 1 s move slides forward and back as the link rings, and sticks after it
    CHECK(stuck > 0);
  };
  sliding_friction_is(csv, 0.1);
  sliding_friction_is(with_scale("2"), 0.2);
  // No friction in the plant: the frictionless plant's columns.
  CHECK(with_scale("0").header[2] == "theta");
  CHECK(parse_csv(run({"simulate", "--time", "1", "--settle", "0.5"}).out).header[2] == "theta");
}
