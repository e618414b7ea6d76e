// The identified model as a parameter file, written by flexarm::parameter_file with the uncertainties, the fit and
// the warnings as comments.
#include "flexarm/identification/model_yaml.hpp"

#include <sstream>

#include "flexarm/error.hpp"
#include "flexarm/parameter_file/write.hpp"

namespace flexarm::identification {
namespace {

using flexarm::detail::format_value;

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
  const parameter_file::Parameters values = parameter_file::parameters_of(m);
  parameter_file::Document file;
  std::ostringstream title;
  title << "flexarm identified modal model (" << m.modes() << " modes";
  if (!source.empty()) title << " from " << source;
  title << "); comments give standard uncertainties (1 sigma)";
  file.header.push_back(title.str());
  file.header.emplace_back("data convention: tau[k] held on [t_k, t_k + h) (zero-order hold), theta_c[k] measured at "
                           "t_k before tau[k] acts");
  file.header.push_back("fit: weighted residual chi^2/dof = " + two_digits(identified.weighted_residual) + " (" +
                        std::to_string(identified.degrees_of_freedom) + " degrees of freedom), " +
                        estimate_summary(identified) + ", resolution " + format_value(identified.resolution_hz) +
                        " Hz");
  for (const auto& warning : identified.warnings) file.header.push_back("warning: " + warning);
  const auto line = [&values](const char* key, const std::string& comment) {
    return parameter_file::Line{key, values.values.at(key).values, comment};
  };
  file.lines = {line("total_inertia", "kg m^2, +- " + two_digits(identified.total_inertia_sigma)),
                line("frequencies_hz", "+- " + sigma_list(identified.frequency_sigma, hz)),
                line("input_gains", "(kg m^2)^-1/2, +- " + sigma_list(identified.input_gain_sigma)),
                line("damping", "+- " + sigma_list(identified.damping_sigma))};
  if (m.has_tip_gains()) file.lines.push_back(line("tip_gains", "+- " + sigma_list(identified.tip_gain_sigma)));
  // The joint's friction the model carries (docs/friction.md), without an uncertainty of its own.
  for (const char* key : {"viscous_friction", "coulomb_friction", "static_friction", "stribeck_velocity"})
    if (values.has(key)) file.lines.push_back(line(key, ""));
  file.footer.push_back("residual compliance of the modes above the band: " +
                        format_value(identified.residual_compliance) + " rad/(N m) +- " +
                        two_digits(identified.residual_compliance_sigma));
  return parameter_file::write(file);
}

}  // namespace flexarm::identification
