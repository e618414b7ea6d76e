// The host side of the firmware test: writes a plan as a C++ header for the target, and checks what the target
// printed against the plan in double. ARM is "paper" (the paper's arm, 90 deg in 2 s) or "elastic" (the arm behind
// an elastic joint of docs/elastic_joint.md, data/elastic_joint_arm.yaml, 90 deg in 1 s).
//   flexarm_plan_tool header ARM MODES float|double NAME FILE   n_e = MODES
//   flexarm_plan_tool check ARM MODES float|double LOG           LOG: embedded/print_plan.cpp's sample lines
//   flexarm_plan_tool check-ticks MODES T LOG   LOG: a held-torque plan's ticks (embedded/print_ticks.cpp)
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <exception>
#include <flexarm/table_export/table_header.hpp>
#include <flexarm/flexarm.hpp>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

flexarm::Plan<double> paper_plan(int modes) {
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), modes);
  return flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2.0});
}

/// data/elastic_joint_arm.yaml: EI = 0.6, l = 0.7, rho = 4, no hub or payload, I_R = 1 behind k = 100; 90 deg in 1 s.
flexarm::Plan<double> elastic_plan(int modes) {
  flexarm::ArmData<double> data{0.7, 4.0, 0.6, 0.0, 0.0, 0.0};
  data.rotor_inertia = 1.0;
  data.joint_stiffness = 100.0;
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::ArmParameters<double>(data), modes);
  return flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 1.0});
}

flexarm::Plan<double> plan_of(const std::string& arm, int modes) {
  if (arm == "paper") return paper_plan(modes);
  if (arm == "elastic") return elastic_plan(modes);
  throw std::invalid_argument("arm = \"" + arm + "\" is invalid: allowed paper or elastic");
}

int write_header(const std::string& arm, int modes, const std::string& scalar, const std::string& name,
                 const std::string& file) {
  const std::string text = flexarm::embedded::plan_table_header(plan_of(arm, modes), name,
                                                                flexarm::embedded::table_scalar_from_name(scalar));
  std::ofstream(file) << text;
  return 0;
}

/// The target's samples against the double plan: torque within `tolerance` of the peak torque, theta_c, y_t and
/// the motor angle theta_m within `tolerance` of the move, theta_m' within `tolerance` of its own peak, and a
/// sampling of [0, T] at 2000 periods plus one sample after it.
int check_log(const std::string& arm, int modes, const std::string& scalar, const std::string& file) {
  const auto plan = plan_of(arm, modes);
  // float: eps 6e-8, each coefficient rounded once and ~degree terms summed (docs/embedded.md, Accuracy);
  // double: the table's own rounding is ~1e-15, the printed %.17g is exact.
  const double tolerance = scalar == "float" ? 1e-5 : 1e-12;
  const double move = 1.5707963267948966, peak = plan.peak_torque();
  std::ifstream log(file);
  std::string line;
  int samples = 0;
  double worst_torque = 0, worst_angle = 0, worst_motor_rate = 0, peak_motor_rate = 0;
  auto sample = plan.make_sample();
  for (int k = 0; k <= 2000; ++k) {
    plan.evaluate(k * plan.duration() / 2000, sample);
    peak_motor_rate = std::max(peak_motor_rate, std::abs(sample.motor_angle_rate));
  }
  while (std::getline(log, line)) {
    std::istringstream fields(line);
    std::string tag;
    double t = 0, torque = 0, angle = 0, rate = 0, tip = 0, deflection = 0, theta = 0, motor = 0, motor_rate = 0;
    if (!(fields >> tag >> t >> torque >> angle >> rate >> tip >> deflection >> theta >> motor >> motor_rate) ||
        tag != "sample")
      continue;
    plan.evaluate(t, sample);
    worst_torque = std::max(worst_torque, std::abs(torque - sample.torque) / peak);
    worst_angle = std::max({worst_angle, std::abs(angle - sample.clamped_angle) / move,
                            std::abs(tip - sample.tip_angle) / move, std::abs(motor - sample.motor_angle) / move});
    worst_motor_rate = std::max(worst_motor_rate, std::abs(motor_rate - sample.motor_angle_rate) / peak_motor_rate);
    ++samples;
  }
  const bool complete = samples == 2002;
  if (complete && worst_torque <= tolerance && worst_angle <= tolerance && worst_motor_rate <= tolerance)
    return 0;  // a passing check prints nothing
  std::printf("%d samples; worst torque error %.3g of the peak, worst angle error %.3g of the move, worst "
              "theta_m' error %.3g of its peak (tolerance %g)\n",
              samples, worst_torque, worst_angle, worst_motor_rate, tolerance);
  if (!complete) std::printf("expected 2002 samples (2000 periods over [0, T], and 1.25 T)\n");
  return 1;
}

/// A held-torque plan's ticks as the target read them (level and state at each tick k = 0..N over T): the levels,
/// applied tick by tick and integrated exactly against the paper's modes (each mode's phasor z = delta' + i omega
/// delta turns by e^(i omega h) and gains g tau (e^(i omega h) - 1) / (i omega) a tick), must leave every mode at
/// rest, the arm at 90 deg, and pass through the states the table printed.
int check_ticks(int modes, double duration, const std::string& file) {
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), modes);
  const double J = model.total_inertia(), move = 1.5707963267948966;
  std::ifstream log(file);
  std::string line, tag;
  std::vector<std::vector<double>> ticks;
  while (std::getline(log, line)) {
    std::istringstream fields(line);
    int k = 0;
    if (!(fields >> tag >> k) || tag != "tick" || k != static_cast<int>(ticks.size())) continue;
    std::vector<double> row(5 + 2 * static_cast<std::size_t>(modes));
    for (double& value : row) fields >> value;
    if (fields) ticks.push_back(row);
  }
  if (ticks.size() < 2) return std::printf("no ticks in %s\n", file.c_str()), 1;
  const std::size_t count = ticks.size() - 1;
  const double h = duration / static_cast<double>(count);
  std::vector<std::complex<double>> phasor(static_cast<std::size_t>(modes), 0.0);
  double angle = 0, rate = 0, worst_state = 0;
  for (std::size_t k = 0; k <= count; ++k) {
    double clamped = angle;  // eq. (4) on the exact state, against the printed theta_c
    for (int i = 0; i < modes; ++i)
      clamped += model.hub_gains()(i) * phasor[static_cast<std::size_t>(i)].imag() / model.frequencies()(i);
    worst_state = std::max(worst_state, std::abs(ticks[k][3] - clamped) / move);
    if (k == count) break;
    const double tau = ticks[k][0];
    angle += rate * h + tau * h * h / (2 * J);  // eq. (2)
    rate += tau * h / J;
    for (int i = 0; i < modes; ++i) {
      const double omega = model.frequencies()(i);
      const std::complex<double> turn = std::polar(1.0, omega * h), i_omega(0, omega);
      auto& z = phasor[static_cast<std::size_t>(i)];
      z = turn * z + model.input_gains()(i) * tau * (turn - 1.0) / i_omega;
    }
  }
  double peak = 0, worst_mode = 0;
  for (std::size_t k = 0; k < count; ++k) peak = std::max(peak, std::abs(ticks[k][0]));
  for (int i = 0; i < modes; ++i) {
    const double omega = model.frequencies()(i);
    const double envelope = 4 * peak * std::abs(model.input_gains()(i)) / (omega * omega);
    worst_mode = std::max(worst_mode, std::abs(phasor[static_cast<std::size_t>(i)]) / omega / envelope);
  }
  // Float levels are rounded to 2^-24 of themselves: over N ticks the rounding leaves at most
  // N 6e-8 omega h / 4 of the envelope (4.2e-6 for the paper's third mode at 1 kHz); the states are rounded once
  // (float's 6e-8 of the move, bound 1e-6).
  if (worst_mode <= 5e-6 && std::abs(angle - move) <= 1e-6 && worst_state <= 1e-6 && ticks[count][0] == 0) return 0;
  std::printf("%zu ticks; residual %.3g of the unshaped envelope, final angle error %.3g rad, worst tick state "
              "error %.3g of the move; torque after the move %g\n",
              count, worst_mode, std::fabs(angle - move), worst_state, ticks[count][0]);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "header" && argc == 7) return write_header(argv[2], std::stoi(argv[3]), argv[4], argv[5], argv[6]);
    if (command == "check" && argc == 6) return check_log(argv[2], std::stoi(argv[3]), argv[4], argv[5]);
    if (command == "check-ticks" && argc == 5) return check_ticks(std::stoi(argv[2]), std::stod(argv[3]), argv[4]);
    std::cerr << "usage: flexarm_plan_tool header ARM MODES float|double NAME FILE | "
                 "check ARM MODES float|double LOG | "
                 "check-ticks MODES T LOG\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "flexarm_plan_tool: " << error.what() << "\n";
    return 1;
  }
}
