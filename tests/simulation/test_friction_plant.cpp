// The simulator's joint friction against closed-form motions: Coulomb friction under constant torque, stiction that
// holds, the linear decay of a mass-spring under Coulomb friction, and stick-slip that stops the joint for good.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/simulation/simulator.hpp>

using flexarm::ArmState;
using flexarm::FrictionData;
using flexarm::JointFriction;
using flexarm::ModalModel;
using namespace flexarm::simulation;

namespace {

/// One mode of gain g at omega [rad/s] on J = 1 kg m^2, with this friction.
ModalModel<double> plant(double gain, double omega, const FrictionData<double>& friction) {
  Eigen::VectorXd frequencies(1), gains(1);
  frequencies << omega;
  gains << gain;
  return ModalModel<double>(1.0, frequencies, gains).with_friction(JointFriction<double>(friction));
}

FrictionData<double> coulomb(double level) {
  FrictionData<double> data;
  data.coulomb = level;
  return data;
}

TorqueLaw constant(double tau) {
  return [tau](double, const ArmState<double>&) { return tau; };
}

}  // namespace

TEST_CASE("Coulomb friction under constant torque: theta = (tau - F_c sign tau) t^2 / 2J, delta in closed form") {
  // g^2 < 1/J: the net torque tau - F_c keeps theta_c' = N t / J + g^2 N sin(w t) / w of one sign, so the
  // friction stays F_c and the motion is that of the frictionless plant under the net torque.
  const double gain = 0.3, omega = 10, level = 0.2;
  const auto model = plant(gain, omega, coulomb(level));
  const double tau = GENERATE(0.7, -0.5);
  const double net = tau - std::copysign(level, tau);
  const auto result = simulate(model, constant(tau), {}, uniform_times(0, 2, 400));
  double angle_error = 0, deflection_error = 0, friction_error = 0;
  for (const auto& s : result.samples) {
    const double t = s.time;
    angle_error = std::max(angle_error, std::abs(s.angle - net * t * t / 2));
    deflection_error = std::max(deflection_error, std::abs(s.deflection(0) - gain * net * (1 - std::cos(omega * t)) / (omega * omega)));
    if (t > 0) friction_error = std::max(friction_error, std::abs(s.friction_torque - std::copysign(level, tau)));
    CHECK_FALSE(s.stuck);
  }
  // CVODE at rtol 1e-10 on a motion of ~1 rad and deflections of ~1e-3.
  CHECK(angle_error < 1e-8);
  CHECK(deflection_error < 1e-10);
  CHECK(friction_error == 0);  // the sliding friction is F_c itself, no Stribeck term
}

TEST_CASE("stiction holds the joint while |tau| <= F_s, and lets go above") {
  FrictionData<double> friction;
  friction.coulomb = 0.2;
  friction.static_friction = 0.3;
  friction.stribeck_velocity = 0.05;
  const auto model = plant(0.3, 10, friction);
  const auto times = uniform_times(0, 1, 100);
  for (const double tau : {0.0, 0.25, 0.3, -0.3}) {
    INFO("tau = " << tau);
    const auto result = simulate(model, constant(tau), {}, times);
    for (const auto& s : result.samples) {
      // Stuck from rest, nothing moves: no deflection either, as the net torque on the arm is zero.
      CHECK(s.stuck);
      CHECK(s.angle == 0);
      CHECK(s.clamped_angle_rate == 0);
      CHECK(s.deflection(0) == 0);
      CHECK(s.friction_torque == tau);
    }
  }
  const auto free = simulate(model, constant(0.31), {}, times);
  CHECK_FALSE(free.samples.back().stuck);
  CHECK(free.samples.back().angle > 0);
}

TEST_CASE("a mass-spring under Coulomb friction: half-cosines about +-F_c/k, 4 F_c/k lost a cycle, then at rest") {
  // The spring is a torque law on theta_c; the mode is nearly rigid (g = 1e-3 at 2000 rad/s), so its static
  // compliance g^2 / w^2 = 2.5e-13 and the ripple the friction's steps excite stay far below the tolerances.
  const double k = 4 * M_PI * M_PI, level = 0.5, amplitude = 1;  // period 1 s on J = 1
  const auto model = plant(1e-3, 2000, coulomb(level));
  const TorqueLaw spring = [k](double, const ArmState<double>& state) {
    return -k * (state.angle + 1e-3 * state.deflection(0));
  };
  ArmState<double> initial;
  initial.angle = amplitude;
  const double half_period = 0.5, drop = 2 * level / k;
  // Turning points theta_n = (-1)^n (A - n 2 F_c / k) while k |theta_n| > F_s (= F_c); then it stays there.
  const int last_turn = static_cast<int>(std::ceil((amplitude - level / k) / drop));
  const double end = (last_turn + 3) * half_period;
  const auto result = simulate(model, spring, initial, uniform_times(0, end, 4000));
  const auto closed_form = [&](double t) {
    const int n = std::min(static_cast<int>(std::floor(t / half_period)), last_turn);
    const double sign = n % 2 == 0 ? 1.0 : -1.0;
    const double turn = sign * (amplitude - n * drop);
    if (n == last_turn) return turn;
    const double centre = sign * level / k;  // moving towards -sign: friction +sign F_c, balanced at sign F_c / k
    return centre + (turn - centre) * std::cos(2 * M_PI * (t - n * half_period));
  };
  double error = 0;
  for (const auto& s : result.samples) error = std::max(error, std::abs(s.clamped_angle - closed_form(s.time)));
  // rtol 1e-10 over ~40 half-cycles of 1 rad, each event located to CVODE's root tolerance.
  CHECK(error < 1e-7);
  const double rest = closed_form(end);
  CHECK(k * std::abs(rest) <= level);
  const auto& last = result.samples.back();
  CHECK(last.stuck);
  CHECK(std::abs(last.clamped_angle - rest) < 1e-7);  // as the whole path
  CHECK(std::abs(last.clamped_angle_rate) < 1e-12);   // the rate set to 0 at the stop, held by v' = 0
}

TEST_CASE("stick-slip with a breakaway peak: the joint stops inside the band |k theta| <= F_s and stays") {
  FrictionData<double> friction;
  friction.viscous = 0.01;
  friction.coulomb = 0.4;
  friction.static_friction = 1.5;
  friction.stribeck_velocity = 0.1;
  const double k = 4 * M_PI * M_PI;
  const auto model = plant(1e-3, 2000, friction);
  const TorqueLaw spring = [k](double, const ArmState<double>& state) {
    return -k * (state.angle + 1e-3 * state.deflection(0));
  };
  ArmState<double> initial;
  initial.angle = 0.5;
  // At most 0.5 / (2 F_c / k) ~ 25 half-cycles (12 s) before the first turn inside the band.
  const auto result = simulate(model, spring, initial, uniform_times(0, 20, 2000));
  std::size_t first_stuck = result.samples.size();
  for (std::size_t i = 0; i < result.samples.size(); ++i)
    if (result.samples[i].stuck && first_stuck == result.samples.size()) first_stuck = i;
  REQUIRE(first_stuck < result.samples.size() * 3 / 4);
  const double rest = result.samples[first_stuck].clamped_angle;
  CHECK(k * std::abs(rest) <= friction.static_friction.value());
  for (std::size_t i = first_stuck; i < result.samples.size(); ++i) {
    const auto& s = result.samples[i];
    CHECK(s.stuck);
    CHECK(std::abs(s.clamped_angle - rest) < 1e-10);  // the drift of v' = 0 under CVODE's Newton iteration
    CHECK(std::abs(s.friction_torque) <= friction.static_friction.value());
  }
}

TEST_CASE("stuck behind a flexible link: theta_c holds while the modes ring, until the friction lets go") {
  Eigen::VectorXd omega(2), gains(2);
  omega << 25, 80;
  gains << 2.1, -1.7;
  FrictionData<double> friction;
  friction.coulomb = 0.5;
  friction.static_friction = 0.8;
  friction.stribeck_velocity = 0.02;
  const auto model = ModalModel<double>(0.4, omega, gains).with_friction(JointFriction<double>(friction));
  ArmState<double> initial = ArmState<double>::rest(0.0, 2);
  initial.deflection << 1e-3, 0;
  const auto held = simulate(model, constant(0.0), initial, uniform_times(0, 1, 500));
  // The modes' pull on the hub, g . omega^2 delta / M <= 2.1 * 625 * 1e-3 / 9.9 ~ 0.13, within F_s.
  for (const auto& s : held.samples) {
    CHECK(s.stuck);
    CHECK(std::abs(s.clamped_angle - held.samples.front().clamped_angle) < 1e-12);  // v' = 0, integrated
    CHECK(std::abs(s.friction_torque) <= 0.8);
  }
  double ringing = 0;
  for (std::size_t i = held.samples.size() / 2; i < held.samples.size(); ++i)
    ringing = std::max(ringing, std::abs(held.samples[i].deflection(0)));
  CHECK(ringing > 5e-4);  // the undamped mode still rings at about its initial 1e-3: the link is not held
  // 10x the deflection pulls harder than stiction holds: the joint slips.
  initial.deflection << 1e-2, 0;
  const auto slipping = simulate(model, constant(0.0), initial, uniform_times(0, 1, 500));
  bool slipped = false;
  for (const auto& s : slipping.samples) slipped = slipped || !s.stuck;
  CHECK(slipped);
}

TEST_CASE("viscous friction alone: theta_c' = (tau / b) (1 - exp(-b t / J)), no events") {
  FrictionData<double> friction;
  friction.viscous = 0.5;
  const auto model = plant(1e-4, 1000, friction);
  const double tau = 0.3, b = 0.5;
  const auto result = simulate(model, constant(tau), {}, uniform_times(0, 3, 300));
  double error = 0;
  for (const auto& s : result.samples)
    error = std::max(error, std::abs(s.clamped_angle_rate - tau / b * (1 - std::exp(-b * s.time))));
  // The near-rigid mode (g^2 = 1e-8 of 1/J) and CVODE's rtol 1e-10 on a rate of 0.6 rad/s.
  CHECK(error < 1e-7);
}

TEST_CASE("behind an elastic joint the friction holds the motor: theta_m stays, theta_c swings on the joint") {
  // Input gains psi_i,R (the rotor's modal angles) apart from the hub gains phi_i'(0): friction acts on
  // theta_m' = theta' + sum psi_i,R delta_i', so a stuck joint fixes theta_m while the hub moves with the modes.
  Eigen::VectorXd omega(1), input(1), hub(1);
  omega << 30;
  input << 0.2;
  hub << 1.5;
  FrictionData<double> friction;
  friction.coulomb = 0.5;
  const auto model =
      ModalModel<double>(0.5, omega, input, std::nullopt, std::nullopt, hub).with_friction(JointFriction<double>(friction));
  ArmState<double> initial = ArmState<double>::rest(0.0, 1);
  initial.deflection << 1e-3;  // pull on the rotor: g omega^2 delta / M = 0.2 * 900e-3 / 2.04 ~ 0.09, within F_s
  const auto result = simulate(model, constant(0.0), initial, uniform_times(0, 1, 200));
  double hub_swing = 0;
  for (const auto& s : result.samples) {
    CHECK(s.stuck);
    CHECK(std::abs(s.motor_angle - result.samples.front().motor_angle) < 1e-12);  // v' = 0, integrated
    hub_swing = std::max(hub_swing, std::abs(s.clamped_angle - result.samples.front().clamped_angle));
  }
  CHECK(hub_swing > 1e-3);  // theta_c = theta_m + (phi - psi) delta swings by ~2 (1.5 - 0.2) 1e-3
}
