#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "flexarm/design_output.hpp"
#include "units.hpp"

namespace flexarm::cli {
namespace {

/// NaN and infinity are not JSON numbers: they become null.
nlohmann::json number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

}  // namespace

std::string printf_string(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

Table modal_table(const ArmModel& arm_model) {
  const ModalModel<double>& model = arm_model.modal();
  const BeamModes<double>* beam = arm_model.beam_modes();
  const int n = model.modes();
  Table table;
  table.columns = {"mode", "beta", "omega", "f_hz", "phi_prime_0", "phi_l_over_l", "c", "zeta"};
  const auto c = design_output(model).deflection_weights;
  for (int i = 0; i < n; ++i) {
    const double omega = model.frequencies()(i);
    table.cells.insert(table.cells.end(),
                       {double(i + 1), beam ? (*beam)[i].beta : std::nan(""), omega, omega / kTwoPi,
                        model.input_gains()(i), model.has_tip_gains() ? model.tip_gains()(i) : std::nan(""), c(i),
                        model.damping()(i)});
  }
  return table;
}

std::string modal_text(const ArmModel& model, const ArmInput& input) {
  const Table modal = modal_table(model);
  std::string out = "arm: " + input.source + (input.identified() ? " (identified model)" : "") + "\n";
  out += "J = " + printf_string("%.10g", model.modal().total_inertia()) + " kg m^2 (total inertia)\n";
  out += " mode    beta [1/m]  omega [rad/s]      f [Hz]      phi'(0)    phi(l)/l           c_i        zeta\n";
  for (std::size_t r = 0; r < modal.rows(); ++r) {
    char line[256];
    const auto field = [&](std::size_t c, const char* format) {
      return std::isnan(modal.at(r, c)) ? std::string("-") : printf_string(format, modal.at(r, c));
    };
    std::snprintf(line, sizeof line, "%5d %13s %14s %11s %12s %11s %13s %11s\n", static_cast<int>(modal.at(r, 0)),
                  field(1, "%.6f").c_str(), field(2, "%.6f").c_str(), field(3, "%.4f").c_str(),
                  field(4, "%.6g").c_str(), field(5, "%.6g").c_str(), field(6, "%.6g").c_str(),
                  field(7, "%.4g").c_str());
    out += line;
  }
  return out;
}

nlohmann::json arm_json(const ArmInput& input) {
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& [key, value] : input.values) {
    const KeySpec* spec = find_key(key);
    if (spec && spec->is_list) {
      nlohmann::json list = nlohmann::json::array();
      for (double v : value.values) list.push_back(number(v));
      parameters[key] = list;
    } else {
      parameters[key] = number(value.values.front());
    }
  }
  return {{"source", input.source}, {"parameters", parameters}};
}

nlohmann::json model_json(const ArmModel& model) {
  const Table modal = modal_table(model);
  nlohmann::json modes = nlohmann::json::array();
  for (std::size_t r = 0; r < modal.rows(); ++r) {
    modes.push_back({{"index", static_cast<int>(modal.at(r, 0))},
                     {"beta", number(modal.at(r, 1))},
                     {"omega", number(modal.at(r, 2))},
                     {"frequency_hz", number(modal.at(r, 3))},
                     {"input_gain", number(modal.at(r, 4))},
                     {"tip_gain", number(modal.at(r, 5))},
                     {"output_coefficient", number(modal.at(r, 6))},
                     {"damping", number(modal.at(r, 7))}});
  }
  return {{"total_inertia", model.modal().total_inertia()}, {"modes", modes}};
}

nlohmann::json columns_json(const Table& table) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t r = 0; r < table.rows(); ++r) values.push_back(number(table.at(r, c)));
    out[table.columns[c]] = std::move(values);
  }
  return out;
}

std::string dump(const nlohmann::json& document) { return document.dump(2) + "\n"; }

}  // namespace flexarm::cli
