#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "flexarm/design_output.hpp"
#include "units.hpp"

namespace flexarm::cli {
namespace {

/// NaN and infinity are not JSON numbers: they become null.
nlohmann::json number(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

/// `text` right-aligned in `width` characters.
std::string padded_left(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : std::string(width - text.size(), ' ') + text;
}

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
  // Behind an elastic joint the input gain is the rotor's modal angle psi_R, listed beside the hub's phi'(0).
  const bool elastic = model.has_hub_gains();
  Table table;
  table.columns = {"mode", "beta", "omega", "f_hz", "phi_prime_0"};
  if (elastic) table.columns.emplace_back("psi_r");
  table.columns.insert(table.columns.end(), {"phi_l_over_l", "c", "zeta"});
  const auto c = design_output(model).deflection_weights;
  for (int i = 0; i < n; ++i) {
    const double omega = model.frequencies()(i);
    table.cells.insert(table.cells.end(),
                       {double(i + 1), beam ? (*beam)[i].beta : std::nan(""), omega, omega / kTwoPi, model.hub_gains()(i)});
    if (elastic) table.cells.push_back(model.input_gains()(i));
    table.cells.insert(table.cells.end(),
                       {model.has_tip_gains() ? model.tip_gains()(i) : std::nan(""), c(i), model.damping()(i)});
  }
  return table;
}

std::string modal_text(const ArmModel& model, const ArmInput& input) {
  const Table modal = modal_table(model);
  std::string out = "arm: " + input.source + (input.identified() ? " (identified model)" : "") + "\n";
  out += "J = " + printf_string("%.10g", model.modal().total_inertia()) + " kg m^2 (total inertia)\n";
  const bool elastic = has_column(modal, "psi_r");
  out += std::string(" mode    beta [1/m]  omega [rad/s]      f [Hz]      phi'(0)") + (elastic ? "        psi_R" : "") +
         "    phi(l)/l           c_i        zeta\n";
  for (std::size_t r = 0; r < modal.rows(); ++r) {
    char line[256];
    const auto field = [&](const char* column, const char* format) {
      const double value = modal.at(r, modal.column(column));
      return std::isnan(value) ? std::string("-") : printf_string(format, value);
    };
    std::snprintf(line, sizeof line, "%5d %13s %14s %11s %12s", static_cast<int>(modal.at(r, 0)),
                  field("beta", "%.6f").c_str(), field("omega", "%.6f").c_str(), field("f_hz", "%.4f").c_str(),
                  field("phi_prime_0", "%.6g").c_str());
    out += line;
    if (elastic) out += padded_left(field("psi_r", "%.6g"), 13);
    std::snprintf(line, sizeof line, " %11s %13s %11s\n", field("phi_l_over_l", "%.6g").c_str(),
                  field("c", "%.6g").c_str(), field("zeta", "%.4g").c_str());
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
  const bool elastic = has_column(modal, "psi_r");
  for (std::size_t r = 0; r < modal.rows(); ++r) {
    const auto at = [&](const char* column) { return number(modal.at(r, modal.column(column))); };
    nlohmann::json mode = {{"index", static_cast<int>(modal.at(r, 0))},
                           {"beta", at("beta")},
                           {"omega", at("omega")},
                           {"frequency_hz", at("f_hz")},
                           {"input_gain", at(elastic ? "psi_r" : "phi_prime_0")},
                           {"tip_gain", at("phi_l_over_l")},
                           {"output_coefficient", at("c")},
                           {"damping", at("zeta")}};
    if (elastic) mode["hub_gain"] = at("phi_prime_0");  // phi'(0), eq. (4); the input gain is psi_R
    modes.push_back(std::move(mode));
  }
  return {{"total_inertia", model.modal().total_inertia()}, {"modes", modes}};
}

void write_json_with_table(const nlohmann::json& document, const std::string& key, const Table& table, Sink& sink) {
  const std::string text = dump(document);
  const std::string member = "\n  \"" + key + "\": null";  // a top-level member, as dump()'s two-space indent puts it
  const std::size_t at = text.find(member);
  if (at == std::string::npos) throw std::logic_error("write_json_with_table: no null member " + key);
  const std::size_t value = at + member.size() - 4;
  BufferedWriter out(sink);
  out.text(std::string_view(text).substr(0, value));
  // The columns in the order of a JSON object's keys (sorted), each an array of numbers, NaN and infinity as null.
  std::vector<std::size_t> order(table.columns.size());
  for (std::size_t c = 0; c < order.size(); ++c) order[c] = c;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return table.columns[a] < table.columns[b]; });
  out.text(order.empty() ? "{" : "{\n");
  const std::size_t rows = table.rows();
  for (std::size_t k = 0; k < order.size(); ++k) {
    out.text("    \"" + table.columns[order[k]] + "\": ");
    out.text(rows == 0 ? "[]" : "[\n");
    for (std::size_t r = 0; r < rows; ++r) {
      const double v = table.at(r, order[k]);
      char* p = out.room(64);
      p = std::copy_n("      ", 6, p);
      p = std::isfinite(v) ? nlohmann::detail::to_chars(p, p + 56, v) : std::copy_n("null", 4, p);
      if (r + 1 < rows) *p++ = ',';
      *p++ = '\n';
      out.advance(p);
    }
    if (rows > 0) out.text("    ]");
    out.text(k + 1 < order.size() ? ",\n" : "\n  ");
  }
  out.text("}");
  out.text(std::string_view(text).substr(value + 4));
  out.finish();
}

std::string dump(const nlohmann::json& document) { return document.dump(2) + "\n"; }

}  // namespace flexarm::cli
