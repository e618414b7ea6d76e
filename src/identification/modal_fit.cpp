#include "modal_fit.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "flexarm/identification/zoh_response.hpp"

namespace flexarm::identification::detail {
namespace {

using Complex = std::complex<double>;
using ComplexMatrix = Eigen::MatrixXcd;

constexpr double kLargestDamping = 0.9;  // the fit's damping stays an underdamped mode's

int linear_count(int modes, bool transient) { return 2 + modes + (transient ? 1 + 2 * modes : 0); }

/// Column of mode i's gain, and of its first transient coefficient, in the linear block.
int gain_column(int i) { return 1 + i; }
int mode_transient_column(int modes, int i) { return 2 + modes + 1 + 2 * i; }

/// The columns of mode i that depend on its pole: g_i^2 M_i U and, with transients, 1 / A_i and z^-1 / A_i.
void fill_mode(ComplexMatrix& basis, const LineSpectrum& s, int modes, int i, double omega, double zeta,
               bool transient) {
  const HeldMode mode(omega, std::min(zeta, kLargestDamping), s.sample_period);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    const Complex z = s.shift[k];
    basis(row, gain_column(i)) = mode.deflection(z) * s.input[k];
    if (transient) {
      const Complex inverse = 1.0 / mode.denominator(z);
      basis(row, mode_transient_column(modes, i)) = inverse;
      basis(row, mode_transient_column(modes, i) + 1) = z * inverse;
    }
  }
}

ComplexMatrix make_basis(const LineSpectrum& s, const std::vector<double>& omega, const std::vector<double>& zeta,
                         bool transient) {
  const int n = static_cast<int>(omega.size());
  ComplexMatrix basis(static_cast<Eigen::Index>(s.size()), linear_count(n, transient));
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    const Complex z = s.shift[k];
    basis(row, 0) = held_rigid_response(z, s.sample_period) * s.input[k];
    basis(row, 1 + n) = z * s.input[k];  // the held compliance D z^-1
    // The rigid motion's leakage: only a step of theta across the window, c / (1 - z^-1) (a slow drift, e.g.
    // under friction). Its velocity step, c' / (1 - z^-1)^2, is left out: at the band's lowest lines, where a
    // Schroeder multisine's phase barely turns, it would mimic 1/J.
    if (transient) basis(row, 2 + n) = 1.0 / (1.0 - z);
  }
  for (int i = 0; i < n; ++i)
    fill_mode(basis, s, n, i, omega[static_cast<std::size_t>(i)], zeta[static_cast<std::size_t>(i)], transient);
  return basis;
}

Eigen::VectorXd linear_parameters(const ModalFit& fit) {
  const int n = fit.modes();
  Eigen::VectorXd p(2 + n + fit.transient.size());
  p(0) = fit.inverse_inertia;
  for (int i = 0; i < n; ++i) p(1 + i) = fit.gain_squared[static_cast<std::size_t>(i)];
  p(1 + n) = fit.compliance;
  p.tail(fit.transient.size()) = fit.transient;
  return p;
}

void set_linear_parameters(ModalFit& fit, const Eigen::VectorXd& p) {
  const int n = fit.modes();
  fit.inverse_inertia = p(0);
  fit.gain_squared.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) fit.gain_squared[static_cast<std::size_t>(i)] = p(1 + i);
  fit.compliance = p(1 + n);
  fit.transient = p.tail(p.size() - 2 - n);
}

/// Stacks the real and imaginary parts of weighted complex rows.
Eigen::MatrixXd real_rows(const ComplexMatrix& m, const Eigen::VectorXd& w) {
  Eigen::MatrixXd out(2 * m.rows(), m.cols());
  for (Eigen::Index k = 0; k < m.rows(); ++k) {
    out.row(2 * k) = w(k) * m.row(k).real();
    out.row(2 * k + 1) = w(k) * m.row(k).imag();
  }
  return out;
}

/// (A^T A)^-1 through the SVD of the column-scaled A (directions the data do not fix get a huge variance).
Eigen::MatrixXd inverse_normal_matrix(const Eigen::MatrixXd& a) {
  Eigen::VectorXd scale = a.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j)
    if (!(scale(j) > 0)) scale(j) = 1;
  const Eigen::MatrixXd scaled = a * scale.cwiseInverse().asDiagonal();
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinV);
  Eigen::VectorXd s = svd.singularValues();
  const double floor = 1e-13 * s.maxCoeff();
  for (Eigen::Index j = 0; j < s.size(); ++j) s(j) = std::max(s(j), floor);
  const Eigen::MatrixXd& v = svd.matrixV();
  const Eigen::MatrixXd inner = v * s.array().square().inverse().matrix().asDiagonal() * v.transpose();
  return scale.cwiseInverse().asDiagonal() * inner * scale.cwiseInverse().asDiagonal();
}

/// The LM problem: x = (ln omega, ln zeta, linear parameters), residuals Re/Im of w (Y - B p).
struct Problem : Eigen::DenseFunctor<double> {
  const LineSpectrum& s;
  const Channel& channel;
  const Eigen::VectorXd& w;
  int n;
  bool transient;

  Problem(const LineSpectrum& spectrum, const Channel& ch, const Eigen::VectorXd& weights, int modes,
          bool with_transient)
      : DenseFunctor<double>(2 * modes + linear_count(modes, with_transient), 2 * static_cast<int>(spectrum.size())),
        s(spectrum),
        channel(ch),
        w(weights),
        n(modes),
        transient(with_transient) {}

  void poles(const Eigen::VectorXd& x, std::vector<double>& omega, std::vector<double>& zeta) const {
    omega.resize(static_cast<std::size_t>(n));
    zeta.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      omega[static_cast<std::size_t>(i)] = std::exp(x(i));
      zeta[static_cast<std::size_t>(i)] = std::exp(x(n + i));
    }
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    std::vector<double> omega, zeta;
    poles(x, omega, zeta);
    const Eigen::VectorXcd model = make_basis(s, omega, zeta, transient) * x.tail(x.size() - 2 * Eigen::Index{n}).cast<Complex>();
    for (std::size_t k = 0; k < s.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(k);
      const Complex e = w(row) * (channel.output[k] - model(row));
      f(2 * row) = e.real();
      f(2 * row + 1) = e.imag();
    }
    return 0;
  }

  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& jacobian) const {
    std::vector<double> omega, zeta;
    poles(x, omega, zeta);
    const Eigen::VectorXd p = x.tail(x.size() - 2 * Eigen::Index{n});
    const ComplexMatrix basis = make_basis(s, omega, zeta, transient);
    jacobian.rightCols(p.size()) = -real_rows(basis, w);
    // d/d ln omega_i and d/d ln zeta_i by central differences of mode i's columns (error ~ step^2 = 1e-12).
    constexpr double kStep = 1e-6;
    ComplexMatrix plus = basis, minus = basis;
    for (int i = 0; i < n; ++i) {
      for (int which = 0; which < 2; ++which) {
        const auto at = static_cast<std::size_t>(i);
        const double om = omega[at], ze = zeta[at];
        const double factor = std::exp(kStep);
        fill_mode(plus, s, n, i, which == 0 ? om * factor : om, which == 1 ? ze * factor : ze, transient);
        fill_mode(minus, s, n, i, which == 0 ? om / factor : om, which == 1 ? ze / factor : ze, transient);
        const Eigen::VectorXcd change = (plus - minus) * p.cast<Complex>() / (2 * kStep);
        const Eigen::Index column = which == 0 ? i : n + i;
        for (Eigen::Index k = 0; k < change.size(); ++k) {
          jacobian(2 * k, column) = -w(k) * change(k).real();
          jacobian(2 * k + 1, column) = -w(k) * change(k).imag();
        }
        fill_mode(plus, s, n, i, om, ze, transient);
        fill_mode(minus, s, n, i, om, ze, transient);
      }
    }
    return 0;
  }
};

}  // namespace

double ModalFit::reduced_cost() const {
  const int dof = residuals - parameters();
  return dof > 0 ? cost / dof : cost;
}

ModalFitter::ModalFitter(const LineSpectrum& spectrum, const Channel& channel, bool transient)
    : spectrum_(spectrum), channel_(channel), transient_(transient) {}

void ModalFitter::use_error_variance(const ModalFit& fit) {
  const LineSpectrum& s = spectrum_;
  const std::size_t periods = s.input_periods.size();
  if (!s.periodic || periods < 2 || channel_.periods.size() != periods) return;
  const Eigen::VectorXd w = weights(&fit);
  const auto lines = static_cast<Eigen::Index>(s.size());
  // G at each line, and the leakage basis c / (1 - z^-1) + sum (c0 + c1 z^-1) / A_i of one period.
  ModalFit model = fit;
  model.transient.setZero();
  const ComplexMatrix full = make_basis(s, fit.omega, fit.zeta, true);
  const int n = fit.modes();
  const Eigen::VectorXcd gain_times_input = full.leftCols(2 + n) * linear_parameters(model).head(2 + n).cast<Complex>();
  const ComplexMatrix leakage = full.rightCols(1 + 2 * n);
  const ComplexMatrix weighted = w.cast<Complex>().asDiagonal() * leakage;
  const auto solver = weighted.colPivHouseholderQr();
  std::vector<Eigen::VectorXcd> residuals;
  for (std::size_t m = 0; m < periods; ++m) {
    Eigen::VectorXcd r(lines);
    for (Eigen::Index k = 0; k < lines; ++k) {
      const auto at = static_cast<std::size_t>(k);
      const Complex g = gain_times_input(k) / s.input[at];  // G at the line
      r(k) = channel_.periods[m][at] - g * s.input_periods[m][at];
    }
    const Eigen::VectorXcd c = solver.solve(Eigen::VectorXcd(w.cast<Complex>().asDiagonal() * r));
    residuals.emplace_back(r - leakage * c);
  }
  // The scatter relative to the variance predicted from the separately smoothed noises of Y and U: smoothing
  // the ratio keeps the predicted shape (|G|^2 var U peaks at every resonance) and corrects its level.
  std::vector<double> ratio(s.size()), predicted(s.size());
  const double count = static_cast<double>(periods);
  for (Eigen::Index k = 0; k < lines; ++k) {
    const auto at = static_cast<std::size_t>(k);
    Complex mean = 0;
    for (const auto& r : residuals) mean += r(k);
    mean /= count;
    double squares = 0;
    for (const auto& r : residuals) squares += std::norm(r(k) - mean);
    predicted[at] = 2 / (w(k) * w(k));  // w weighs each of Re and Im
    ratio[at] = squares / (count - 1) / count / predicted[at];
  }
  error_variance_ = smooth_variance(ratio, 2 * static_cast<int>(periods - 1));
  for (std::size_t k = 0; k < s.size(); ++k) error_variance_[k] *= predicted[k];
}

Eigen::VectorXd ModalFitter::weights(const ModalFit* model) const {
  const LineSpectrum& s = spectrum_;
  Eigen::VectorXd w(static_cast<Eigen::Index>(s.size()));
  if (!error_variance_.empty()) {
    for (std::size_t k = 0; k < s.size(); ++k)
      w(static_cast<Eigen::Index>(k)) = 1 / std::sqrt(0.5 * error_variance_[k]);
    return w;
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    Complex g;
    if (model) {
      g = model->inverse_inertia * held_rigid_response(s.shift[k], s.sample_period) + model->compliance * s.shift[k];
      for (int i = 0; i < model->modes(); ++i) {
        const auto at = static_cast<std::size_t>(i);
        g += model->gain_squared[at] *
             HeldMode(model->omega[at], std::min(model->zeta[at], kLargestDamping), s.sample_period)
                 .deflection(s.shift[k]);
      }
    } else {
      g = channel_.output[k] / s.input[k];
    }
    // var(Y - G U) = var Y + |G|^2 var U - 2 Re(conj(G) cov(Y, U)); kept above a tenth of its larger term.
    const double output = channel_.output_variance[k], input = std::norm(g) * s.input_variance[k];
    const double variance = output + input - 2 * std::real(std::conj(g) * channel_.cross_variance[k]);
    // Half of it on each of the real and imaginary parts, which are the residuals.
    w(static_cast<Eigen::Index>(k)) = 1 / std::sqrt(0.5 * std::max(variance, 0.1 * std::max(output, input)));
  }
  return w;
}

ModalFit ModalFitter::linear(const std::vector<double>& omega, const std::vector<double>& zeta,
                             const ModalFit* weights_from) const {
  const Eigen::VectorXd w = weights(weights_from);
  const ComplexMatrix basis = make_basis(spectrum_, omega, zeta, transient_);
  const Eigen::MatrixXd a = real_rows(basis, w);
  Eigen::VectorXd b(2 * static_cast<Eigen::Index>(spectrum_.size()));
  for (std::size_t k = 0; k < spectrum_.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    b(2 * row) = w(row) * channel_.output[k].real();
    b(2 * row + 1) = w(row) * channel_.output[k].imag();
  }
  Eigen::VectorXd scale = a.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j)
    if (!(scale(j) > 0)) scale(j) = 1;
  const Eigen::MatrixXd scaled = a * scale.cwiseInverse().asDiagonal();
  const Eigen::VectorXd p = scaled.colPivHouseholderQr().solve(b).cwiseQuotient(scale);
  ModalFit fit;
  fit.omega = omega;
  fit.zeta = zeta;
  set_linear_parameters(fit, p);
  fit.cost = (b - a * p).squaredNorm();
  fit.residuals = static_cast<int>(b.size());
  fit.covariance = Eigen::MatrixXd::Identity(2 * Eigen::Index{fit.modes()} + p.size(), 2 * Eigen::Index{fit.modes()} + p.size());
  return fit;
}

ModalFit ModalFitter::refine(const ModalFit& start, int max_evaluations) const {
  ModalFit fit = start;
  const int n = fit.modes();
  bool converged = true;
  Eigen::VectorXd w;
  for (int pass = 0; pass < 2; ++pass) {
    w = weights(pass == 0 && start.inverse_inertia == 0 ? nullptr : &fit);
    Problem problem(spectrum_, channel_, w, n, transient_);
    Eigen::VectorXd x(problem.inputs());
    for (int i = 0; i < n; ++i) {
      x(i) = std::log(fit.omega[static_cast<std::size_t>(i)]);
      x(n + i) = std::log(fit.zeta[static_cast<std::size_t>(i)]);
    }
    x.tail(x.size() - 2 * Eigen::Index{n}) = linear_parameters(fit);
    Eigen::LevenbergMarquardt<Problem> solver(problem);
    solver.setMaxfev(max_evaluations);
    solver.setXtol(1e-10);
    solver.setFtol(1e-10);
    const auto status = solver.minimize(x);
    using namespace Eigen::LevenbergMarquardtSpace;
    converged = status != ImproperInputParameters && status != TooManyFunctionEvaluation && status != UserAsked;
    problem.poles(x, fit.omega, fit.zeta);
    set_linear_parameters(fit, x.tail(x.size() - 2 * Eigen::Index{n}));
    if (!converged) break;
  }
  w = weights(&fit);
  Problem problem(spectrum_, channel_, w, n, transient_);
  Eigen::VectorXd x(problem.inputs()), f(problem.values());
  for (int i = 0; i < n; ++i) {
    x(i) = std::log(fit.omega[static_cast<std::size_t>(i)]);
    x(n + i) = std::log(fit.zeta[static_cast<std::size_t>(i)]);
  }
  x.tail(x.size() - 2 * Eigen::Index{n}) = linear_parameters(fit);
  problem(x, f);
  Eigen::MatrixXd jacobian(problem.values(), problem.inputs());
  problem.df(x, jacobian);
  fit.cost = f.squaredNorm();
  fit.residuals = problem.values();
  fit.covariance = inverse_normal_matrix(jacobian);
  fit.converged = converged;
  return fit;
}

std::vector<double> ModalFitter::residual_power(const ModalFit& fit) const {
  const Eigen::VectorXd w = weights(&fit);
  const Eigen::VectorXcd model =
      make_basis(spectrum_, fit.omega, fit.zeta, transient_) * linear_parameters(fit).cast<Complex>();
  std::vector<double> out(spectrum_.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = std::norm(w(static_cast<Eigen::Index>(k)) * (channel_.output[k] - model(static_cast<Eigen::Index>(k))));
  return out;
}

TipFit fit_tip(const LineSpectrum& s, const Channel& tip, const ModalFit& poles, bool acceleration) {
  const int n = poles.modes();
  // Columns: 1/J, p_i, D (angle only), then the transient terms of the rigid motion (angle) and of each mode.
  const int rigid_transients = acceleration ? 0 : 1;
  const int first_transient = 1 + n + (acceleration ? 0 : 1);
  const int columns = first_transient + (s.periodic ? rigid_transients + 2 * n : 0);
  ComplexMatrix basis(static_cast<Eigen::Index>(s.size()), columns);
  std::vector<HeldMode> modes;
  modes.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    modes.emplace_back(poles.omega[static_cast<std::size_t>(i)],
                       std::min(poles.zeta[static_cast<std::size_t>(i)], kLargestDamping), s.sample_period);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    const Complex z = s.shift[k], u = s.input[k];
    basis(row, 0) = (acceleration ? z : held_rigid_response(z, s.sample_period)) * u;
    for (int i = 0; i < n; ++i) {
      const HeldMode& m = modes[static_cast<std::size_t>(i)];
      const double omega = poles.omega[static_cast<std::size_t>(i)],
                   zeta = std::min(poles.zeta[static_cast<std::size_t>(i)], kLargestDamping);
      basis(row, 1 + i) = acceleration
                              ? (z - 2 * zeta * omega * m.deflection_rate(z) - omega * omega * m.deflection(z)) * u
                              : m.deflection(z) * u;
    }
    if (!acceleration) basis(row, 1 + n) = z * u;
    if (s.periodic) {
      int column = first_transient;
      if (!acceleration) basis(row, column++) = 1.0 / (1.0 - z);
      for (int i = 0; i < n; ++i) {
        const Complex inverse = 1.0 / modes[static_cast<std::size_t>(i)].denominator(z);
        basis(row, column++) = inverse;
        basis(row, column++) = z * inverse;
      }
    }
  }
  // Two passes: weights from the measured ratio, then from the fitted tip response.
  Eigen::VectorXd p, w(static_cast<Eigen::Index>(s.size()));
  Eigen::MatrixXd a;
  Eigen::VectorXd b(2 * static_cast<Eigen::Index>(s.size()));
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = 0; k < s.size(); ++k) {
      const auto row = static_cast<Eigen::Index>(k);
      const Complex g =
          pass == 0
              ? tip.output[k] / s.input[k]
              : Complex(basis.row(row).head(first_transient) * p.head(first_transient).cast<Complex>()) / s.input[k];
      const double output = tip.output_variance[k], input = std::norm(g) * s.input_variance[k];
      const double variance = output + input - 2 * std::real(std::conj(g) * tip.cross_variance[k]);
      w(row) = 1 / std::sqrt(0.5 * std::max(variance, 0.1 * std::max(output, input)));
      b(2 * row) = w(row) * tip.output[k].real();
      b(2 * row + 1) = w(row) * tip.output[k].imag();
    }
    a = real_rows(basis, w);
    Eigen::VectorXd scale = a.colwise().norm().transpose();
    for (Eigen::Index j = 0; j < scale.size(); ++j)
      if (!(scale(j) > 0)) scale(j) = 1;
    p = (a * scale.cwiseInverse().asDiagonal()).colPivHouseholderQr().solve(b).cwiseQuotient(scale);
  }
  TipFit fit;
  const double dof = static_cast<double>(b.size() - columns);
  fit.reduced_cost = (b - a * p).squaredNorm() / std::max(1.0, dof);
  fit.products = p.segment(1, n);
  fit.covariance = inverse_normal_matrix(a).block(1, 1, n, n) * std::max(1.0, fit.reduced_cost);
  return fit;
}

}  // namespace flexarm::identification::detail
