#include "flexarm/identification/model_yaml.hpp"

#include <cmath>
#include <sstream>

#include "flexarm/error.hpp"

namespace flexarm::identification {
namespace {

using flexarm::detail::format_value;

/// "[a, b, c]" with `scale` applied, every value at full precision.
std::string list(const Eigen::VectorXd& values, double scale = 1) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) out += (i ? ", " : "") + format_value(values(i) * scale);
  return out + "]";
}

/// Standard uncertainties to 2 significant digits (they are estimates).
std::string sigma_list(const Eigen::VectorXd& values, double scale = 1) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    std::ostringstream v;
    v.precision(2);
    v << values(i) * scale;
    out += (i ? ", " : "") + v.str();
  }
  return out + "]";
}

std::string two_digits(double value) {
  std::ostringstream v;
  v.precision(2);
  v << value;
  return v.str();
}

}  // namespace

std::string to_parameter_yaml(const IdentifiedModel& identified, const std::string& source) {
  const ModalModel<double>& m = identified.model;
  const double hz = 1 / (2 * M_PI);
  std::ostringstream out;
  out << "# flexarm identified modal model (" << m.modes() << " modes";
  if (!source.empty()) out << " from " << source;
  out << "); comments give standard uncertainties (1 sigma)\n";
  out << "# data convention: tau[k] held on [t_k, t_k + h) (zero-order hold), theta_c[k] measured at t_k before "
         "tau[k] acts\n";
  out << "# fit: weighted residual chi^2/dof = " << two_digits(identified.weighted_residual) << " ("
      << identified.degrees_of_freedom << " degrees of freedom), "
      << estimate_summary(identified)
      << ", resolution " << format_value(identified.resolution_hz) << " Hz\n";
  for (const auto& warning : identified.warnings) out << "# warning: " << warning << "\n";
  out << "total_inertia: " << format_value(m.total_inertia()) << "  # kg m^2, +- "
      << two_digits(identified.total_inertia_sigma) << "\n";
  out << "frequencies_hz: " << list(m.frequencies(), hz) << "  # +- " << sigma_list(identified.frequency_sigma, hz)
      << "\n";
  out << "input_gains: " << list(m.input_gains()) << "  # (kg m^2)^-1/2, +- " << sigma_list(identified.input_gain_sigma)
      << "\n";
  out << "damping: " << list(m.damping()) << "  # +- " << sigma_list(identified.damping_sigma) << "\n";
  if (m.has_tip_gains())
    out << "tip_gains: " << list(m.tip_gains()) << "  # +- " << sigma_list(identified.tip_gain_sigma) << "\n";
  out << "# residual compliance of the modes above the band: " << format_value(identified.residual_compliance)
      << " rad/(N m) +- " << two_digits(identified.residual_compliance_sigma) << "\n";
  return out.str();
}

}  // namespace flexarm::identification
