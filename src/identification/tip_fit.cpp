// The tip channel of the identification: linear in the tip weights once the collocated fit has fixed the poles.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>

#include "flexarm/identification/zoh_response.hpp"
#include "modal_fit.hpp"

namespace flexarm::identification::detail {

using Complex = std::complex<double>;

TipFit fit_tip(const LineSpectrum& s, const Channel& tip, const ModalFit& poles, bool acceleration) {
  const int n = poles.modes();
  // Columns: 1/J, p_i, the modes above the fitted ones (angle: D z^-1; acceleration: r1 d + r2 d^2 with
  // d = 1 - z^-1, which an accelerometer sees at every line and which vanishes at DC), then the transients.
  const int rigid_transients = acceleration ? 0 : 1;
  const int first_transient = 1 + n + (acceleration ? 2 : 1);
  const int columns = first_transient + (s.periodic || s.whole_record ? rigid_transients + 2 * n : 0) +
                      (s.whole_record && !acceleration ? 1 : 0);
  Eigen::MatrixXcd basis(static_cast<Eigen::Index>(s.size()), columns);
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
    if (acceleration) {
      basis(row, 1 + n) = (1.0 - z) * u;
      basis(row, 2 + n) = (1.0 - z) * (1.0 - z) * u;
    } else {
      basis(row, 1 + n) = z * u;
    }
    if (s.periodic || s.whole_record) {
      int column = first_transient;
      if (!acceleration) basis(row, column++) = 1.0 / (1.0 - z);
      for (int i = 0; i < n; ++i) {
        const Complex inverse = 1.0 / modes[static_cast<std::size_t>(i)].denominator(z);
        basis(row, column++) = inverse;
        basis(row, column++) = z * inverse;
      }
      if (s.whole_record && !acceleration) basis(row, column) = 1.0 / ((1.0 - z) * (1.0 - z));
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
