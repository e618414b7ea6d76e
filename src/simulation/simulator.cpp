// The plant of eqs. (2)-(3) with modal damping, integrated by CVODE.
#include "flexarm/simulation/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "flexarm/error.hpp"
#include "sampled_run.hpp"
#include "stick_slip.hpp"

namespace flexarm::simulation {
namespace {

// State layout: x = [theta, delta_1..n, theta', delta_1'..n'], so x = [q; q'] with q = (theta, delta).
class Plant {
 public:
  Plant(const ModalModel<double>& model, const TorqueLaw& law, std::optional<double> torque_limit)
      : n_(model.modes()), law_(law), torque_limit_(torque_limit), friction_(model) {
    const Eigen::Index n = n_;
    inverse_inertia_ = 1.0 / model.total_inertia();
    input_gains_ = model.input_gains();
    stiffness_ = model.frequencies().array().square();                                   // omega_i^2
    damping_ = 2.0 * model.damping().array() * model.frequencies().array();              // 2 zeta_i omega_i
    scratch_.deflection.resize(n);
    scratch_.deflection_rate.resize(n);
  }

  int size() const noexcept { return 2 * (n_ + 1); }

  const ArmState<double>& unpack(const Eigen::Ref<const Eigen::VectorXd>& x) {
    scratch_.angle = x(0);
    scratch_.deflection = x.segment(1, n_);
    scratch_.angle_rate = x(n_ + 1);
    scratch_.deflection_rate = x.segment(n_ + 2, n_);
    return scratch_;
  }

  /// The law's torque at (t, x), checked finite, then saturated. Sets `saturated`.
  double torque(double t, const Eigen::Ref<const Eigen::VectorXd>& x, bool* saturated = nullptr) {
    const double requested = law_(t, unpack(x));
    if (!std::isfinite(requested)) {
      std::ostringstream message;
      message.precision(17);
      message << "the torque law returned " << requested << " at t = " << t << " (theta = " << x(0)
              << ", theta' = " << x(n_ + 1) << "): it must return a finite torque";
      throw TorqueLawError(t, message.str());
    }
    double applied = requested;
    if (torque_limit_) applied = std::clamp(requested, -*torque_limit_, *torque_limit_);
    if (saturated) *saturated = applied != requested;
    return applied;
  }

  /// The torque that drives eqs. (2)-(3): the applied one less the joint's friction.
  double net_torque(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
    const double applied = torque(t, x);
    return friction_.active() ? applied - friction_.torque(x, applied) : applied;
  }

  const internal::StickSlip& friction() const noexcept { return friction_; }

  /// CVODE's root function: where the friction's mode ends.
  double margin(double t, const Eigen::Ref<const Eigen::VectorXd>& x) { return friction_.margin(x, torque(t, x)); }

  /// The mode from t on (sample_run's restart), x's rate set to 0 where the joint rests.
  void restart(double t, Eigen::VectorXd& x, bool at_root) {
    const bool resting = friction_.settle(x, at_root);
    friction_.choose(x, torque(t, x), resting, at_root);
  }

  // eqs. (2)-(3): theta'' = tau / J, delta'' = phi'(0) tau - 2 zeta omega delta' - omega^2 delta (net tau).
  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    const double tau = net_torque(t, x);
    const Eigen::Index n = n_;
    xdot.head(n + 1) = x.tail(n + 1);
    xdot(n + 1) = inverse_inertia_ * tau;
    xdot.tail(n) = (input_gains_ * tau).array() - damping_ * x.tail(n).array() - stiffness_ * x.segment(1, n).array();
  }

  // df/dx = A + b (dtau/dx)^T: A exact (the plant is linear), dtau/dx by forward differences of the law (and of
  // the friction).
  void jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> jac) {
    const Eigen::Index n = n_, size = 2 * (n + 1);
    jac.setZero();
    jac.topRightCorner(n + 1, n + 1).setIdentity();
    for (Eigen::Index i = 0; i < n; ++i) {
      jac(n + 2 + i, 1 + i) = -stiffness_(i);
      jac(n + 2 + i, n + 2 + i) = -damping_(i);
    }
    perturbed_ = x;
    const double tau = net_torque(t, x);
    Eigen::VectorXd& gradient = gradient_;
    gradient.resize(size);
    for (Eigen::Index j = 0; j < size; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(x(j)));
      perturbed_(j) = x(j) + h;
      gradient(j) = (net_torque(t, perturbed_) - tau) / h;
      perturbed_(j) = x(j);
    }
    jac.row(n + 1) += inverse_inertia_ * gradient.transpose();
    jac.bottomRows(n) += input_gains_ * gradient.transpose();
  }

  SimulationSample sample(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const ModalModel<double>& model) {
    SimulationSample s;
    s.time = t;
    s.torque = torque(t, x, &s.torque_saturated);
    if (friction_.active()) {
      s.friction_torque = friction_.torque(x, s.torque);
      s.stuck = friction_.mode() == internal::StickSlip::Mode::stuck;
    }
    const Eigen::Index n = n_;
    s.angle = x(0);
    s.angle_rate = x(n + 1);
    s.deflection = x.segment(1, n);
    s.deflection_rate = x.tail(n);
    set_clamped_and_tip_angles(model, s);  // eqs. (4), (5)
    set_motor_angle(model, s);
    return s;
  }

 private:
  int n_;
  const TorqueLaw& law_;
  std::optional<double> torque_limit_;
  double inverse_inertia_;
  Eigen::VectorXd input_gains_;
  Eigen::ArrayXd stiffness_, damping_;
  ArmState<double> scratch_;
  Eigen::VectorXd perturbed_, gradient_;
  internal::StickSlip friction_;
};

void validate(const ModalModel<double>& plant, const TorqueLaw& law, const ArmState<double>& initial,
              const std::vector<double>& times, const SimulationOptions& options) {
  if (!law) throw InvalidInput("law", "law is empty: allowed a callable torque law");
  sampling::validate_sampling(times, options);
  const Eigen::Index n = plant.modes();
  const std::string sizes = "0 (zero) or " + std::to_string(n) + " (the plant's mode count)";
  auto check_vector = [&](const std::string& field, const Eigen::VectorXd& v) {
    if (v.size() != 0 && v.size() != n) detail::throw_size(field, v.size(), sizes);
    for (Eigen::Index i = 0; i < v.size(); ++i)
      detail::require(std::isfinite(v(i)), field + "[" + std::to_string(i) + "]", v(i), "a finite value");
  };
  check_vector("initial.deflection", initial.deflection);
  check_vector("initial.deflection_rate", initial.deflection_rate);
  detail::require(std::isfinite(initial.angle), "initial.angle", initial.angle, "a finite value");
  detail::require(std::isfinite(initial.angle_rate), "initial.angle_rate", initial.angle_rate, "a finite value");
}

}  // namespace

SimulationResult simulate(const ModalModel<double>& plant, const TorqueLaw& law, const ArmState<double>& initial,
                          const std::vector<double>& sample_times, const SimulationOptions& options) {
  validate(plant, law, initial, sample_times, options);
  const int n = plant.modes();
  Plant system(plant, law, options.torque_limit);

  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(system.size());
  x0(0) = initial.angle;
  x0(n + 1) = initial.angle_rate;
  if (initial.deflection.size()) x0.segment(1, n) = initial.deflection;
  if (initial.deflection_rate.size()) x0.tail(n) = initial.deflection_rate;

  Cvode integrator = sampling::make_integrator(system, options);
  sampling::Restart restart;
  if (system.friction().has_events()) {
    // Each friction mode is smooth and ends where its margin falls through zero.
    integrator.set_root([&system](double t, const Cvode::ConstVectorRef& x) { return system.margin(t, x); }, -1);
    restart = [&system](double t, Eigen::VectorXd& x, bool at_root) { system.restart(t, x, at_root); };
  }

  SimulationResult result;
  result.samples.reserve(sample_times.size());
  sampling::run_sampled(
      integrator, x0, sample_times, options.breakpoints,
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x) { result.samples.push_back(system.sample(t, x, plant)); },
      restart);

  for (const auto& s : result.samples) result.saturated_samples += s.torque_saturated ? 1 : 0;
  result.statistics = integrator.stats();
  result.warnings = integrator.warnings();
  return result;
}

std::vector<double> uniform_times(double t0, double t1, int intervals) {
  detail::require(intervals >= 1, "intervals", intervals, "at least 1");
  detail::require(std::isfinite(t0) && std::isfinite(t1) && t1 > t0, "t1", t1,
                  "a finite time > t0 = " + detail::format_value(t0));
  std::vector<double> times(static_cast<std::size_t>(intervals) + 1);
  for (int k = 0; k <= intervals; ++k) times[k] = t0 + (t1 - t0) * k / intervals;
  times.back() = t1;
  return times;
}

double vibration_energy(const ModalModel<double>& plant, const Eigen::VectorXd& deflection,
                        const Eigen::VectorXd& deflection_rate) {
  return 0.5 * (deflection_rate.squaredNorm() +
                (plant.frequencies().array() * deflection.array()).square().sum());
}

}  // namespace flexarm::simulation
