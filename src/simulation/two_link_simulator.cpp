// The nonlinear two-link model (T5) integrated by CVODE.
#include "flexarm/simulation/two_link_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flexarm/error.hpp"
#include "sampled_run.hpp"

namespace flexarm::simulation {
namespace {

using two_link::TwoLinkModel;
using two_link::TwoLinkState;

// State layout: x = [q; q'], q = (theta1, theta2, delta).
class TwoLinkPlant {
 public:
  TwoLinkPlant(const TwoLinkModel<double>& model, const TwoLinkTorqueLaw& law, std::optional<double> torque_limit)
      : model_(model), law_(law), torque_limit_(torque_limit), n_(model.size()) {
    scratch_.deflection.resize(model.modes());
    scratch_.deflection_rate.resize(model.modes());
  }

  int size() const noexcept { return 2 * n_; }

  /// The law's torques at (t, x), checked finite, then saturated joint by joint.
  Eigen::Vector2d torque(double t, const Eigen::Ref<const Eigen::VectorXd>& x, bool* saturated = nullptr) {
    const int m = model_.modes();
    scratch_.angles = x.head(2);
    scratch_.deflection = x.segment(2, m);
    scratch_.angle_rates = x.segment(n_, 2);
    scratch_.deflection_rate = x.tail(m);
    const Eigen::Vector2d requested = law_(t, scratch_);
    if (!requested.allFinite()) {
      std::ostringstream message;
      message.precision(17);
      message << "the torque law returned (" << requested(0) << ", " << requested(1) << ") at t = " << t
              << ": it must return finite torques";
      throw TorqueLawError(t, message.str());
    }
    Eigen::Vector2d applied = requested;
    if (torque_limit_) applied = requested.cwiseMax(-*torque_limit_).cwiseMin(*torque_limit_);
    if (saturated) *saturated = applied != requested;
    return applied;
  }

  void rhs(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
    const Eigen::VectorXd q = x.head(n_), qdot = x.tail(n_);
    xdot.head(n_) = qdot;
    xdot.tail(n_) = model_.acceleration(q, qdot, torque(t, x));  // (T5)
  }

  // Forward differences of the whole right-hand side: the model is nonlinear and so may the law be.
  void jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::MatrixXd> jac) {
    base_.resize(size());
    shifted_.resize(size());
    rhs(t, x, base_);
    perturbed_ = x;
    for (Eigen::Index j = 0; j < size(); ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(x(j)));
      perturbed_(j) = x(j) + h;
      rhs(t, perturbed_, shifted_);
      jac.col(j) = (shifted_ - base_) / h;
      perturbed_(j) = x(j);
    }
  }

  TwoLinkSample sample(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
    TwoLinkSample s;
    s.time = t;
    s.torque = torque(t, x, &s.torque_saturated);
    const int m = model_.modes();
    const Eigen::VectorXd q = x.head(n_), qdot = x.tail(n_);
    s.angles = q.head(2);
    s.angle_rates = qdot.head(2);
    s.deflection = q.tail(m);
    s.deflection_rate = qdot.tail(m);
    s.elbow_clamped_angle = model_.elbow_clamped_angle(q);
    s.elbow_clamped_angle_rate = model_.elbow_clamped_angle(qdot);  // linear in q
    s.tip = model_.tip_position(q);
    s.energy = model_.kinetic_energy(q, qdot) + model_.potential_energy(q);
    return s;
  }

 private:
  const TwoLinkModel<double>& model_;
  const TwoLinkTorqueLaw& law_;
  std::optional<double> torque_limit_;
  int n_;
  TwoLinkState<double> scratch_;
  Eigen::VectorXd perturbed_, base_, shifted_;
};

void validate(const TwoLinkModel<double>& plant, const TwoLinkTorqueLaw& law, const TwoLinkState<double>& initial,
              const std::vector<double>& times, const SimulationOptions& options) {
  if (!law) throw InvalidInput("law", "law is empty: allowed a callable torque law");
  sampling::validate_sampling(times, options);
  const Eigen::Index n = plant.modes();
  const std::string sizes = "0 (zero) or " + std::to_string(n) + " (the plant's mode count)";
  const auto check_finite = [](const std::string& field, const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      detail::require(std::isfinite(v(i)), field + "[" + std::to_string(i) + "]", v(i), "a finite value");
  };
  const auto check_modal = [&](const std::string& field, const Eigen::VectorXd& v) {
    if (v.size() != 0 && v.size() != n) detail::throw_size(field, v.size(), sizes);
    check_finite(field, v);
  };
  check_modal("initial.deflection", initial.deflection);
  check_modal("initial.deflection_rate", initial.deflection_rate);
  check_finite("initial.angles", initial.angles);
  check_finite("initial.angle_rates", initial.angle_rates);
}

}  // namespace

TwoLinkSimulationResult simulate_two_link(const TwoLinkModel<double>& plant, const TwoLinkTorqueLaw& law,
                                          const TwoLinkState<double>& initial, const std::vector<double>& sample_times,
                                          const SimulationOptions& options) {
  validate(plant, law, initial, sample_times, options);
  const int n = plant.size(), m = plant.modes();
  TwoLinkPlant system(plant, law, options.torque_limit);

  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(system.size());
  x0.head(2) = initial.angles;
  x0.segment(n, 2) = initial.angle_rates;
  if (initial.deflection.size()) x0.segment(2, m) = initial.deflection;
  if (initial.deflection_rate.size()) x0.tail(m) = initial.deflection_rate;

  Cvode integrator = sampling::make_integrator(system, options);

  TwoLinkSimulationResult result;
  result.samples.reserve(sample_times.size());
  sampling::run_sampled(
      integrator, x0, sample_times, options.breakpoints,
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x) { result.samples.push_back(system.sample(t, x)); });
  for (const auto& s : result.samples) result.saturated_samples += s.torque_saturated ? 1 : 0;
  result.statistics = integrator.stats();
  result.warnings = integrator.warnings();
  return result;
}

}  // namespace flexarm::simulation
