/// @file
/// The vibration a torque history leaves in an undamped mode after the move, by Duhamel's integral. For eq. (3),
/// delta'' + omega^2 delta = g tau (g = phi'(0)), from rest:
///   delta'(T) + i omega delta(T) = g e^(i omega T) S(omega),   S(omega) = int_0^T tau(t) e^(-i omega t) dt,
/// so the amplitude sqrt(delta^2 + (delta' / omega)^2) after T is |g| |S(omega)| / omega at any plant frequency
/// omega. S is linear in tau: the optimised profiles bound it per control point (flexarm::optimization).
/// S is taken by the 20-point Gauss-Legendre rule on panels that end at every breakpoint, where tau may jump
/// (relative error ~1e-13 for the plans and the shaped commands on 400 panels).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <complex>
#include <functional>
#include <vector>

namespace flexarm {

/// The Gauss-Legendre nodes and weights that turn S(omega) into one sum over samples of tau.
class DuhamelQuadrature {
 public:
  /// 20 nodes a panel; panels at most duration / panels wide, ending at every breakpoint in (0, duration).
  DuhamelQuadrature(double duration, const std::vector<double>& breaks, int panels) {
    using Rule = boost::math::quadrature::gauss<double, 20>;
    std::vector<double> ends{0, duration};
    for (const double b : breaks)
      if (b > 0 && b < duration) ends.push_back(b);
    std::sort(ends.begin(), ends.end());
    std::vector<double> nodes, weights;
    const double width = duration / panels;
    for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
      const double a = ends[k], b = ends[k + 1];
      if (b - a <= 1e-14 * duration) continue;  // a repeated breakpoint
      const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / width)));
      for (int p = 0; p < pieces; ++p) {
        const double left = a + (b - a) * p / pieces, right = p + 1 == pieces ? b : a + (b - a) * (p + 1) / pieces;
        const double half = (right - left) / 2, mid = (right + left) / 2;
        for (std::size_t j = 0; j < Rule::abscissa().size(); ++j) {
          const double x = Rule::abscissa()[j];
          for (const double sign : {1.0, -1.0}) {
            if (x == 0 && sign < 0) continue;
            nodes.push_back(mid + sign * x * half);
            weights.push_back(Rule::weights()[j] * half);
          }
        }
      }
    }
    nodes_ = Eigen::Map<Eigen::VectorXd>(nodes.data(), static_cast<Eigen::Index>(nodes.size()));
    weights_ = Eigen::Map<Eigen::VectorXd>(weights.data(), static_cast<Eigen::Index>(weights.size()));
  }

  const Eigen::VectorXd& nodes() const noexcept { return nodes_; }
  const Eigen::VectorXd& weights() const noexcept { return weights_; }

  /// tau at the nodes.
  Eigen::VectorXd sample(const std::function<double(double)>& torque) const {
    Eigen::VectorXd values(nodes_.size());
    for (Eigen::Index k = 0; k < nodes_.size(); ++k) values(k) = torque(nodes_(k));
    return values;
  }

  /// S(omega) from tau at the nodes.
  std::complex<double> spectrum(const Eigen::VectorXd& samples, double omega) const {
    std::complex<double> sum(0, 0);
    for (Eigen::Index k = 0; k < nodes_.size(); ++k)
      sum += weights_(k) * samples(k) * std::polar(1.0, -omega * nodes_(k));
    return sum;
  }

  /// S(omega) of each column, from the columns' values at the nodes (one row a node): a row vector.
  Eigen::RowVectorXcd spectrum_rows(const Eigen::MatrixXd& samples, double omega) const {
    Eigen::RowVectorXcd phases(nodes_.size());
    for (Eigen::Index k = 0; k < nodes_.size(); ++k) phases(k) = weights_(k) * std::polar(1.0, -omega * nodes_(k));
    return phases * samples;
  }

  /// |S| at omega = low + (high - low) j / points for j = 0 .. points, the phase factors by recurrence (one
  /// complex product per node and point).
  void scan_magnitude(const Eigen::VectorXd& samples, double low, double high, int points,
                      std::vector<double>& out) const {
    const Eigen::Index count = nodes_.size();
    Eigen::VectorXcd phase(count), step(count);
    for (Eigen::Index k = 0; k < count; ++k) {
      phase(k) = weights_(k) * samples(k) * std::polar(1.0, -low * nodes_(k));
      step(k) = std::polar(1.0, -(high - low) / points * nodes_(k));
    }
    out.assign(static_cast<std::size_t>(points) + 1, 0.0);
    for (int j = 0; j <= points; ++j) {
      if (j % 64 == 0 && j > 0)  // re-anchor against the recurrence's drift
        for (Eigen::Index k = 0; k < count; ++k)
          phase(k) = weights_(k) * samples(k) * std::polar(1.0, -(low + (high - low) * j / points) * nodes_(k));
      out[static_cast<std::size_t>(j)] = std::abs(phase.sum());
      phase.array() *= step.array();
    }
  }

 private:
  Eigen::VectorXd nodes_, weights_;
};

/// sqrt(delta^2 + (delta' / omega)^2) after the move in the undamped mode of frequency omega and input gain g,
/// from the torque's S(omega).
inline double residual_amplitude(const std::complex<double>& spectrum, double omega, double gain) {
  return std::abs(gain) * std::abs(spectrum) / omega;
}

/// The same from a torque history on [0, duration] (breaks: where tau may jump), on `panels` panels.
inline double residual_amplitude(const std::function<double(double)>& torque, double duration, double omega,
                                 double gain, const std::vector<double>& breaks = {}, int panels = 400) {
  const DuhamelQuadrature rule(duration, breaks, panels);
  return residual_amplitude(rule.spectrum(rule.sample(torque), omega), omega, gain);
}

}  // namespace flexarm
