// The header writer (flexarm/table_export/table_header.hpp): headers written at build time by flexarm_plan_tool and
// compiled here define the same tables, bit for bit, as fill_plan_table() gives from the same plans; bad names and
// scalar types are refused.
#include <catch2/catch.hpp>

#include <flexarm/table_export/from_plan.hpp>
#include <flexarm/table_export/table_header.hpp>
#include <flexarm/flexarm.hpp>
#include <string>

#include "paper_plan_10_double.hpp"
#include "paper_plan_10_float.hpp"
#include "paper_plan_3_double.hpp"
#include "paper_plan_3_float.hpp"
#include "elastic_plan_3_double.hpp"
#include "elastic_plan_3_float.hpp"

namespace {

flexarm::Plan<double> paper_plan(int modes) {
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), modes);
  return flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 2.0});
}

/// Every member equal, the scalars exactly (the written decimals must read back as the rounded values).
template <class Table>
void require_same(const Table& compiled, const Table& filled) {
  CHECK(compiled.format.version == flexarm::embedded::kPlanTableFormat);
  CHECK(compiled.format.version == filled.format.version);
  CHECK(compiled.pieces == filled.pieces);
  CHECK(compiled.coefficient_count == filled.coefficient_count);
  CHECK(compiled.parity_split == filled.parity_split);
  CHECK(compiled.has_tip_angle == filled.has_tip_angle);
  CHECK(compiled.peak_torque == filled.peak_torque);
  CHECK(compiled.breakpoints == filled.breakpoints);
  CHECK(compiled.scales == filled.scales);
  CHECK(compiled.stiffness == filled.stiffness);
  CHECK(compiled.friction == filled.friction);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < filled.coefficients.size(); ++i)
    differing += compiled.coefficients[i] != filled.coefficients[i] ? 1 : 0;
  CHECK(differing == 0);
}

/// data/elastic_joint_arm.yaml (docs/elastic_joint.md), 90 deg in 1 s: the plan tests/embedded writes.
flexarm::Plan<double> elastic_plan() {
  flexarm::ArmData<double> data{0.7, 4.0, 0.6, 0.0, 0.0, 0.0};
  data.rotor_inertia = 1.0;
  data.joint_stiffness = 100.0;
  const auto model = flexarm::ModalModel<double>::from_arm(flexarm::ArmParameters<double>(data), 3);
  return flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, 1.5707963267948966, 1.0});
}

template <class Table>
void check_round_trip(const Table& compiled, const flexarm::Plan<double>& plan) {
  Table filled{};
  flexarm::embedded::fill_plan_table(plan, filled);
  require_same(compiled, filled);
}

template <class Table>
void check_round_trip(const Table& compiled, int modes) {
  check_round_trip(compiled, paper_plan(modes));
}

}  // namespace

TEST_CASE("a written header compiles to the table fill_plan_table gives", "[table_header]") {
  static_assert(paper_plan_3_float.coefficient_count == 20, "degree 19 for n_e = 3");
  static_assert(paper_plan_10_double.coefficient_count == 48, "degree 47 for n_e = 10");
  check_round_trip(paper_plan_3_float, 3);
  check_round_trip(paper_plan_3_double, 3);
  check_round_trip(paper_plan_10_float, 10);
  check_round_trip(paper_plan_10_double, 10);
  CHECK(paper_plan_3_float.parity_split);
  // Behind an elastic joint the header carries the motor angle's rows: its theta_m is the plan's.
  check_round_trip(elastic_plan_3_float, elastic_plan());
  check_round_trip(elastic_plan_3_double, elastic_plan());
  const auto plan = elastic_plan();
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    // The double table rounds nothing; its own Clenshaw-free sums against the Plan's: a few 1e-16 (1e-12 bounds it).
    CHECK(elastic_plan_3_double.control_reference(t).motor_angle ==
          Approx(plan.control_reference(t).motor_angle).epsilon(0).margin(1e-12));
  }
}

TEST_CASE("the written header is the one the tool wrote", "[table_header]") {
  const std::string text =
      flexarm::embedded::plan_table_header(paper_plan(3), "paper_plan_3_float", flexarm::embedded::TableScalar::float32);
  CHECK(text.find("#include <flexarm/embedded/plan_table.hpp>") != std::string::npos);
  CHECK(text.find("inline constexpr flexarm::embedded::PlanTable<float, 3, 1, 20> paper_plan_3_float = {") !=
        std::string::npos);
  CHECK(text.find("#include <Eigen") == std::string::npos);
}

TEST_CASE("numbers are written as literals of the table's type that read back exactly", "[table_header]") {
  using flexarm::embedded::TableScalar;
  using flexarm::embedded::detail::scalar_literal;
  CHECK(scalar_literal(1.0, TableScalar::float32) == "1.0f");
  CHECK(scalar_literal(-0.5, TableScalar::float64) == "-0.5");
  CHECK(scalar_literal(0.1, TableScalar::float32) == "0.1f");
  CHECK(scalar_literal(0.1, TableScalar::float64) == "0.1");
  CHECK(scalar_literal(1e-30, TableScalar::float64) == "1e-30");
  CHECK(scalar_literal(1e-30, TableScalar::float32) == "1e-30f");
  // The float literal is of the value rounded to float, not of the double.
  CHECK(std::stof(scalar_literal(0.1234567891234, TableScalar::float32)) == float(0.1234567891234));
  CHECK(std::stod(scalar_literal(0.1234567891234, TableScalar::float64)) == 0.1234567891234);
}

TEST_CASE("a name that is not a C++ identifier, or is a keyword, is refused", "[table_header]") {
  using Catch::Matchers::Contains;
  using flexarm::embedded::validate_identifier;
  for (const std::string bad : {"", "1plan", "my-plan", "plan table", "float", "class", "and", "__plan", "_Plan",
                                "plan__x", "pl\xc3\xa4n"}) {
    INFO("name = " << bad);
    CHECK_THROWS_AS(validate_identifier(bad), flexarm::InvalidInput);
    CHECK_THROWS_WITH(validate_identifier(bad), Contains("name = \"" + bad + "\" is invalid") &&
                                                    Contains("a C++ identifier"));
  }
  for (const std::string good : {"plan", "_plan", "paper_plan_3", "Plan90", "floats"}) CHECK_NOTHROW(validate_identifier(good));
  CHECK_THROWS_AS(flexarm::embedded::plan_table_header(paper_plan(3), "double", flexarm::embedded::TableScalar::float32),
                  flexarm::InvalidInput);
}

TEST_CASE("the scalar type is float or double", "[table_header]") {
  using Catch::Matchers::Contains;
  using flexarm::embedded::table_scalar_from_name;
  CHECK(table_scalar_from_name("float") == flexarm::embedded::TableScalar::float32);
  CHECK(table_scalar_from_name("double") == flexarm::embedded::TableScalar::float64);
  CHECK_THROWS_AS(table_scalar_from_name("half"), flexarm::InvalidInput);
  CHECK_THROWS_WITH(table_scalar_from_name("half"), Contains("scalar = \"half\" is invalid: allowed float or double"));
}
