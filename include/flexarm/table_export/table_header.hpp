/// @file
/// Host side of the plan table: a plan written as a self-contained C++ header that defines it as
/// `inline constexpr flexarm::embedded::PlanTable<...> NAME = {...};` (in flash on a microcontroller). Every number
/// is the shortest decimal that reads back as the same float or double, so the compiled table equals the one
/// fill_plan_table() gives.
#pragma once

#include <array>
#include <charconv>
#include <cstddef>
#include <string>
#include <vector>

#include "flexarm/table_export/from_plan.hpp"
#include "flexarm/table_export/held_torque_from_plan.hpp"
#include "flexarm/error.hpp"
#include "flexarm/planner.hpp"

namespace flexarm::embedded {

/// The scalar type of an exported table.
enum class TableScalar { float32, float64 };

/// "float" or "double" (the CLI's --scalar).
/// @throws InvalidInput for any other name.
inline TableScalar table_scalar_from_name(const std::string& name) {
  if (name == "float") return TableScalar::float32;
  if (name == "double") return TableScalar::float64;
  throw InvalidInput("scalar", "scalar = \"" + name + "\" is invalid: allowed float or double");
}

inline const char* table_scalar_name(TableScalar scalar) noexcept {
  return scalar == TableScalar::float32 ? "float" : "double";
}

/// @throws InvalidInput unless `name` is a C++ identifier that is neither a keyword nor reserved (no "__", no
///         leading "_" and capital).
inline void validate_identifier(const std::string& name) {
  static constexpr std::array<const char*, 97> kKeywords = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
      "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
      "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
      "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
      "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq", "final",
      "override", "import", "module", "transaction_safe"};
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  bool valid = !name.empty() && letter(name[0]);
  for (char c : name) valid = valid && (letter(c) || digit(c));
  for (const char* keyword : kKeywords) valid = valid && name != keyword;
  const bool reserved = name.find("__") != std::string::npos ||
                        (name.size() > 1 && name[0] == '_' && name[1] >= 'A' && name[1] <= 'Z');
  if (!valid || reserved)
    throw InvalidInput("name", "name = \"" + name +
                                   "\" is invalid: allowed a C++ identifier (letters, digits and _, not starting "
                                   "with a digit) that is not a keyword and contains no \"__\"");
}

namespace detail {

/// The shortest literal that reads back as the same value of the table's scalar ("0.5f", "-3.0", "1e-05f").
inline std::string scalar_literal(double value, TableScalar scalar) {
  std::array<char, 64> buffer{};
  const auto result = scalar == TableScalar::float32
                          ? std::to_chars(buffer.data(), buffer.data() + buffer.size(), static_cast<float>(value))
                          : std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";  // "1" would be an int, "1f" no literal
  if (scalar == TableScalar::float32) text += 'f';
  return text;
}

/// `{{a, b, ...}}` (a std::array member of the aggregate); with a `group`, each group of that many numbers headed by
/// `label(group index)`, eight numbers a line.
template <class Label>
std::string array_literal(const std::vector<double>& values, TableScalar scalar, std::size_t group, Label&& label) {
  std::string text = "{{";
  for (std::size_t i = 0; i < values.size(); ++i) {
    const bool line_start = group > 0 && i % group % 8 == 0;
    if (group > 0 && i % group == 0) text += "\n        // " + label(i / group);
    if (line_start) text += "\n        ";
    text += scalar_literal(values[i], scalar);
    if (i + 1 < values.size()) text += group > 0 && (i + 1) % group % 8 == 0 ? "," : ", ";
  }
  text += "}}";
  return text;
}

inline std::string array_literal(const std::vector<double>& values, TableScalar scalar) {
  return array_literal(values, scalar, 0, [](std::size_t) { return std::string(); });
}

}  // namespace detail

namespace detail {

/// A header's first lines, up to the table's opening brace: what it holds, and the one include it needs.
inline std::string header_start(const std::string& summary, const std::string& include, const std::string& table_type,
                                const std::string& name) {
  return "// The flexarm plan " + summary + ".\n" +
         "// Written by flexarm from a plan computed in double; every number reads back as written.\n" +
         "#pragma once\n\n#include <flexarm/embedded/" + include + ">\n\n" + "inline constexpr " + table_type + " " +
         name + " = {\n";
}

/// The header of a held-torque plan: `inline constexpr flexarm::embedded::HeldTorqueTable<S, n_e, N, terms> NAME`.
template <int PlanModes>
std::string held_torque_table_header(const Plan<double, PlanModes>& plan, const std::string& name,
                                     TableScalar scalar) {
  const HeldTableData data = held_table_data(plan);
  if (scalar == TableScalar::float32) {
    check_held_capacity<float>(data, data.modes, data.ticks, data.coefficients);
  } else {
    check_held_capacity<double>(data, data.modes, data.ticks, data.coefficients);
  }
  const char* type = table_scalar_name(scalar);
  const auto number = [scalar](double value) { return scalar_literal(value, scalar); };
  const auto array = [scalar](const std::vector<double>& values) { return array_literal(values, scalar); };
  const std::string table_type = "flexarm::embedded::HeldTorqueTable<" + std::string(type) + ", " +
                                 std::to_string(data.modes) + ", " + std::to_string(data.ticks) + ", " +
                                 std::to_string(data.coefficients) + ">";
  std::string text = header_start(name + ": " + std::to_string(data.modes) + " modes, a torque held over " +
                                      std::to_string(data.ticks) + " ticks of " +
                                      flexarm::detail::format_value(data.period) + " s, T = " +
                                      flexarm::detail::format_value(data.end_time) + " s, peak torque " +
                                      flexarm::detail::format_value(data.peak_torque) + " N m, in " + type,
                                  "held_torque_table.hpp", table_type, name);
  text += "    " + std::to_string(data.ticks) + ",  // ticks\n";
  text += "    " + std::to_string(data.coefficients) + ",  // coefficient_count\n";
  text += std::string("    ") + (data.has_tip_angle ? "true" : "false") + ",  // has_tip_angle\n";
  text += "    " + number(data.period) + ",  // period [s]\n";
  text += "    " + number(data.rate) + ",  // rate [1/s]\n";
  text += "    " + number(data.end_time) + ",  // end_time [s]\n";
  text += "    " + number(data.peak_torque) + ",  // peak_torque [N m]\n";
  text += "    " + number(data.inverse_inertia) + ",  // inverse_inertia [1/(kg m^2)]\n";
  text += "    " + array(data.input_gains) + ",  // input_gains\n";
  text += "    " + array(data.static_gains) + ",  // static_gains [s^2]\n";
  text += "    " + array(data.stiffness) + ",  // stiffness [1/s^2]\n";
  text += "    " + array(data.friction) + ",  // friction [1/s]\n";
  text += "    " + array(data.hub_gains) + ",  // hub_gains\n";
  text += "    " + array(data.tip_gains) + ",  // tip_gains\n";
  text += "    " + array(data.output_weights) + ",  // output_weights\n";
  text += "    " + array(data.free_motion) + ",  // free_motion: A then B of each mode, of T_k(u)\n";
  text += "    " + array(data.levels) + ",  // levels [N m]\n";
  text += "    // states: theta, theta', delta_i, delta_i' at each tick\n    ";
  const auto rows = static_cast<std::size_t>(ArmStateLayout{data.modes}.rows());
  text += array_literal(data.states, scalar, rows, [](std::size_t tick) { return "tick " + std::to_string(tick); });
  text += "};\n";
  return text;
}

}  // namespace detail

/// The text of a C++17 header defining `plan` as `inline constexpr flexarm::embedded::PlanTable<S, n_e, pieces,
/// degree + 1> NAME` at global scope (S float or double, coefficients rounded once from double), the table format
/// (table_format.hpp) before the coefficients. It includes only <flexarm/embedded/plan_table.hpp>. A held-torque plan
/// is written as a HeldTorqueTable (held_torque_table.hpp): its levels and tick states, a level and a state
/// (ArmStateLayout) a tick.
/// @throws InvalidInput when `name` is not a valid identifier (validate_identifier); NumericalLimit when the
///         coefficients overflow the scalar type.
template <int PlanModes>
std::string plan_table_header(const Plan<double, PlanModes>& plan, const std::string& name, TableScalar scalar) {
  validate_identifier(name);
  if (plan.held_torque()) return detail::held_torque_table_header(plan, name, scalar);
  detail::check_no_friction(plan);
  const detail::TableShape shape = detail::table_shape(plan);
  if (scalar == TableScalar::float32) {
    detail::check_range<float>(plan, shape);
  } else {
    detail::check_range<double>(plan, shape);
  }
  const char* type = table_scalar_name(scalar);
  const auto& model = plan.model();
  const auto& breakpoints = plan.breakpoints();

  std::vector<double> times(breakpoints.begin(), breakpoints.end()), scales, stiffness, friction;
  for (std::size_t p = 0; p + 1 < breakpoints.size(); ++p) scales.push_back(detail::piece_scale(plan, p));
  for (int i = 0; i < shape.modes; ++i) {
    stiffness.push_back(detail::mode_stiffness(model, i));
    friction.push_back(detail::mode_friction(model, i));
  }
  std::vector<double> coefficients, column(shape.rows());
  for (int piece = 0; piece < shape.pieces; ++piece)
    for (int k = 0; k < shape.coefficients; ++k) {
      detail::table_column(plan, piece, k, column.data());
      coefficients.insert(coefficients.end(), column.begin(), column.end());
    }

  const std::string table_type = "flexarm::embedded::PlanTable<" + std::string(type) + ", " +
                                 std::to_string(shape.modes) + ", " + std::to_string(shape.pieces) + ", " +
                                 std::to_string(shape.coefficients) + ">";
  std::string text = detail::header_start(
      name + ": " + std::to_string(shape.modes) + " modes, " + std::to_string(shape.pieces) +
          (shape.pieces == 1 ? " piece" : " pieces") + " of degree " + std::to_string(plan.degree()) + ", T = " +
          flexarm::detail::format_value(plan.duration()) + " s, peak torque " +
          flexarm::detail::format_value(plan.peak_torque()) + " N m, in " + type,
      "plan_table.hpp", table_type, name);
  text += "    " + std::to_string(shape.pieces) + ",  // pieces\n";
  text += "    " + std::to_string(shape.coefficients) + ",  // coefficient_count\n";
  text += std::string("    ") + (shape.parity_split ? "true" : "false") + ",  // parity_split\n";
  text += std::string("    ") + (shape.has_tip_angle ? "true" : "false") + ",  // has_tip_angle\n";
  text += "    " + detail::scalar_literal(plan.peak_torque(), scalar) + ",  // peak_torque [N m]\n";
  text += "    " + detail::array_literal(times, scalar) + ",  // breakpoints [s]\n";
  text += "    " + detail::array_literal(scales, scalar) + ",  // scales [1/s]\n";
  text += "    " + detail::array_literal(stiffness, scalar) + ",  // stiffness [1/s^2]\n";
  text += "    " + detail::array_literal(friction, scalar) + ",  // friction [1/s]\n";
  const int terms = shape.coefficients;
  text += "    flexarm::embedded::TableFormatVersion<" + std::to_string(kPlanTableFormat) +
          ">{},  // format: the row layout of the coefficients below\n";
  text += "    // coefficients: of T_k(u) on each piece, every row (tau, theta_c, y, theta, theta'', y_t, theta_m,\n"
          "    // delta_i, delta_i'', then theta_c', tau', y', theta', y_t', theta_m', delta_i'); k = 0 is the\n"
          "    // constant term\n    ";
  text += detail::array_literal(coefficients, scalar, shape.rows(), [terms](std::size_t term) {
    return "piece " + std::to_string(term / static_cast<std::size_t>(terms)) + ", T_" +
           std::to_string(term % static_cast<std::size_t>(terms));
  });
  text += "};\n";
  return text;
}

}  // namespace flexarm::embedded
