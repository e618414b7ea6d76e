// The spline family at one duration T, normalised: its torque, rate and spectrum rows per control point.
#include "spline_problem.hpp"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>

#include "validation.hpp"

namespace flexarm::optimization {

std::vector<double> family_breakpoints(const ProfileFamily& family) {
  constexpr double kPi = boost::math::double_constants::pi;
  std::vector<double> points;
  const int N = std::max(internal::family_intervals(family), 1);
  for (int k = 0; k <= N; ++k) {
    const double u = double(k) / N;
    points.push_back(u - family.grading * std::sin(4 * kPi * u) / (4 * kPi));
  }
  points.front() = 0;
  points.back() = 1;
  return points;
}

namespace internal {

SplineProblem::SplineProblem(const ModalModel<double>& model, double duration, int degree,
                             const ProfileFamily& family)
    : basis_(degree, family_breakpoints(family)), fixed_(2 * model.modes() + 2),
      operator_(mode_operator(model, duration, 1)) {}

Row SplineProblem::row(double x, int extra) const {
  const int interval = basis_.interval_at(x);
  const int p = basis_.degree();
  const Eigen::Index order = operator_.size();
  const Eigen::MatrixXd ders = basis_.derivatives(interval, x, static_cast<int>(order) + 2 + extra);
  Row full = Row::Zero(controls());
  for (Eigen::Index k = 0; k < order; ++k) full.segment(interval, p + 1) += operator_(k) * ders.row(k + 2 + extra);
  return full;
}

void SplineProblem::split(const Row& full, Row& free_part, double& fixed_part) const {
  free_part = full.segment(fixed_, free());
  fixed_part = full.tail(fixed_).sum();
}

Eigen::VectorXd SplineProblem::controls_from(const Eigen::VectorXd& free_values) const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(controls());
  c.segment(fixed_, free()) = free_values;
  c.tail(fixed_).setOnes();
  return c;
}

SplineSpectrum::SplineSpectrum(const SplineProblem& problem)
    : quadrature_(1.0, problem.basis().breakpoints(), 1) {
  const Eigen::VectorXd& nodes = quadrature_.nodes();
  node_rows_.resize(nodes.size(), problem.controls());
  for (Eigen::Index k = 0; k < nodes.size(); ++k) node_rows_.row(k) = problem.row(nodes(k));
}

}  // namespace internal
}  // namespace flexarm::optimization
