// The host side of the firmware test: writes the paper's plan as a C++ header for the target, and checks what the
// target printed against the plan in double.
//   flexarm_plan_tool header MODES float|double NAME FILE   the paper's arm, n_e = MODES, 90 deg in 2 s
//   flexarm_plan_tool check MODES float|double LOG           LOG: lines "t tau theta_c theta_c' y_t delta_1"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <flexarm/embedded/table_header.hpp>
#include <flexarm/flexarm.hpp>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

flexarm::Plan<double> paper_plan(int modes) {
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), modes);
  return flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2.0});
}

int write_header(int modes, const std::string& scalar, const std::string& name, const std::string& file) {
  const std::string text =
      flexarm::embedded::plan_table_header(paper_plan(modes), name, flexarm::embedded::table_scalar_from_name(scalar));
  std::ofstream(file) << text;
  return 0;
}

/// The target's samples against the double plan: torque within `tolerance` of the peak torque, theta_c and y_t
/// within `tolerance` of the move, and a 1 kHz sampling of [0, T] plus one sample after it.
int check_log(int modes, const std::string& scalar, const std::string& file) {
  const auto plan = paper_plan(modes);
  // float: eps 6e-8, each coefficient rounded once and ~degree terms summed (docs/embedded.md, Accuracy);
  // double: the table's own rounding is ~1e-15, the printed %.17g is exact.
  const double tolerance = scalar == "float" ? 1e-5 : 1e-12;
  const double move = 1.5707963267948966, peak = plan.peak_torque();
  std::ifstream log(file);
  std::string line;
  int samples = 0;
  double worst_torque = 0, worst_angle = 0;
  auto sample = plan.make_sample();
  while (std::getline(log, line)) {
    std::istringstream fields(line);
    std::string tag;
    double t = 0, torque = 0, angle = 0, rate = 0, tip = 0, deflection = 0;
    if (!(fields >> tag >> t >> torque >> angle >> rate >> tip >> deflection) || tag != "sample") continue;
    plan.evaluate(t, sample);
    worst_torque = std::max(worst_torque, std::abs(torque - sample.torque) / peak);
    worst_angle = std::max({worst_angle, std::abs(angle - sample.clamped_angle) / move,
                            std::abs(tip - sample.tip_angle) / move});
    ++samples;
  }
  std::printf("%d samples; worst torque error %.3g of the peak, worst angle error %.3g of the move (tolerance %g)\n",
              samples, worst_torque, worst_angle, tolerance);
  const bool complete = samples == 2002;
  if (!complete) std::printf("expected 2002 samples (0..2 s at 1 kHz, and 2.5 s)\n");
  return complete && worst_torque <= tolerance && worst_angle <= tolerance ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "header" && argc == 6) return write_header(std::stoi(argv[2]), argv[3], argv[4], argv[5]);
    if (command == "check" && argc == 5) return check_log(std::stoi(argv[2]), argv[3], argv[4]);
    std::cerr << "usage: flexarm_plan_tool header MODES float|double NAME FILE | check MODES float|double LOG\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "flexarm_plan_tool: " << error.what() << "\n";
    return 1;
  }
}
