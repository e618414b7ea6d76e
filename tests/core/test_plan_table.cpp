// The plan table (flexarm/embedded/plan_table.hpp) against the Plan it was filled from: every quantity, in double
// and in float, for the paper's plan (parity split), a bang-coast-bang plan (five pieces), a state-to-state plan
// and a damped one; the boundary behaviour; and the fill's capacity errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <flexarm/bang_coast_bang.hpp>
#include <flexarm/table_export/from_plan.hpp>
#include <flexarm/embedded/held_torque_table.hpp>
#include <flexarm/embedded/plan_table.hpp>
#include <flexarm/flexarm.hpp>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "paper_model.hpp"

namespace {

using flexarm::testing::kQuarterTurn;
using flexarm::testing::paper_model;

template <class Scalar, int Modes, int Pieces, int Coefficients>
using Table = flexarm::embedded::PlanTable<Scalar, Modes, Pieces, Coefficients>;

static_assert(std::is_trivially_copyable_v<Table<float, 3, 1, 20>>, "a table is copied as bytes");
static_assert(std::is_aggregate_v<Table<float, 3, 1, 20>>, "a table is written as a brace initializer");
static_assert(noexcept(std::declval<const Table<float, 3, 1, 20>&>().evaluate(
                  0.f, std::declval<Table<float, 3, 1, 20>::Sample&>())),
              "evaluate() is noexcept");
static_assert(noexcept(std::declval<const Table<double, 3, 1, 20>&>().control_reference(0.0)), "noexcept");
static_assert(noexcept(std::declval<const Table<double, 3, 1, 20>&>().torque(0.0)), "noexcept");

// A constant table is evaluated at compile time too: it can live in flash as `inline constexpr`.
// (One piece [0, 2] s, one mode, two terms: tau = 1 + 3 u; k = 0 holds the constant term itself.)
constexpr Table<float, 1, 1, 2> kTiny = {1, 2, false, false, 4.f, {{0.f, 2.f}}, {{1.f}}, {{1.f}}, {{0.f}},
                                         flexarm::embedded::TableFormatVersion<flexarm::embedded::kPlanTableFormat>{},
                                         {{1.f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,  //
                                           3.f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}}};
static_assert(Table<float, 1, 1, 2>::kRows == 16, "kTiny's columns: 9 odd rows and 7 even ones for one mode");
static_assert(kTiny.duration() == 2.f, "duration() is constexpr");

/// Every quantity of a sample, by name, as double: the plan's and the table's in the same order.
template <class PlanSample>
std::vector<std::pair<std::string, double>> quantities_of(const PlanSample& s) {
  std::vector<std::pair<std::string, double>> q = {
      {"torque", s.torque},         {"torque_rate", s.torque_rate},
      {"output", s.output},         {"output_rate", s.output_rate},
      {"angle", s.angle},           {"angle_rate", s.angle_rate},
      {"angle_acceleration", s.angle_acceleration},
      {"clamped_angle", s.clamped_angle}, {"clamped_angle_rate", s.clamped_angle_rate},
      {"tip_angle", s.tip_angle},   {"tip_angle_rate", s.tip_angle_rate},
      {"motor_angle", s.motor_angle}, {"motor_angle_rate", s.motor_angle_rate}};
  for (int i = 0; i < 3; ++i) {
    const auto index = static_cast<std::size_t>(i);
    const std::string suffix = "[" + std::to_string(i) + "]";
    q.emplace_back("deflection" + suffix, double(s.deflection[index]));
    q.emplace_back("deflection_rate" + suffix, double(s.deflection_rate[index]));
    q.emplace_back("deflection_acceleration" + suffix, double(s.deflection_acceleration[index]));
  }
  return q;
}

/// The plan's sample with std::array-like access.
struct PlanValues {
  double torque, torque_rate, output, output_rate, angle, angle_rate, angle_acceleration, clamped_angle,
      clamped_angle_rate, tip_angle, tip_angle_rate, motor_angle, motor_angle_rate;
  std::array<double, 3> deflection, deflection_rate, deflection_acceleration;
};

template <int Modes>
PlanValues values_of(const flexarm::PlanSample<double, Modes>& s) {
  PlanValues v{s.torque, s.torque_rate, s.output, s.output_rate, s.angle, s.angle_rate, s.angle_acceleration,
               s.clamped_angle, s.clamped_angle_rate, s.tip_angle, s.tip_angle_rate, s.motor_angle,
               s.motor_angle_rate, {}, {}, {}};
  for (int i = 0; i < 3; ++i) {
    v.deflection[static_cast<std::size_t>(i)] = s.deflection(i);
    v.deflection_rate[static_cast<std::size_t>(i)] = s.deflection_rate(i);
    v.deflection_acceleration[static_cast<std::size_t>(i)] = s.deflection_acceleration(i);
  }
  return v;
}

/// The largest |table - plan| of each quantity over a 1 ms grid (and the breakpoints), divided by that quantity's
/// scale (its largest |value| on the grid, and at least 1e-300 for an identically zero one).
template <class Scalar, int Pieces, int Coefficients>
std::vector<std::pair<std::string, double>> relative_errors(const flexarm::Plan<double>& plan,
                                                            const Table<Scalar, 3, Pieces, Coefficients>& table) {
  std::vector<double> times;
  for (int k = 0; k <= 2000; ++k) times.push_back(plan.duration() * k / 2000);
  for (double breakpoint : plan.breakpoints()) times.push_back(breakpoint);
  auto sample = plan.make_sample();
  typename Table<Scalar, 3, Pieces, Coefficients>::Sample table_sample;
  std::vector<double> scale, error;
  std::vector<std::string> names;
  for (double time : times) {
    const auto t = Scalar(time);  // both at the table's time, which the target has
    plan.evaluate(double(t), sample);
    table.evaluate(t, table_sample);
    const auto expected = quantities_of(values_of(sample));
    const auto actual = quantities_of(table_sample);
    if (names.empty()) {
      for (const auto& q : expected) names.push_back(q.first);
      scale.assign(names.size(), 1e-300);
      error.assign(names.size(), 0);
    }
    for (std::size_t q = 0; q < names.size(); ++q) {
      scale[q] = std::max(scale[q], std::abs(expected[q].second));
      error[q] = std::max(error[q], std::abs(actual[q].second - expected[q].second));
    }
  }
  std::vector<std::pair<std::string, double>> result;
  for (std::size_t q = 0; q < names.size(); ++q) result.emplace_back(names[q], error[q] / scale[q]);
  return result;
}

void require_all_below(const std::vector<std::pair<std::string, double>>& errors, double tolerance) {
  for (const auto& [name, error] : errors) {
    INFO(name << ": " << error << " of its scale");
    CHECK(error <= tolerance);
  }
}

// The Hermite transfer of eq. (10): one piece of the polynomial's degree, as these tables are sized.
const flexarm::StateToStateOptions kHermite{std::nullopt, true};

const flexarm::Plan<double>& paper_plan() {
  static const auto plan = flexarm::plan_rest_to_rest(paper_model(), flexarm::RestToRest<double>{0, kQuarterTurn, 2});
  return plan;
}

}  // namespace

TEST_CASE("a hand-written table evaluates its polynomial", "[plan_table]") {
  // tau = 1 + 3 u, u = t - 1 on [0, 2]: exact in float at these points.
  CHECK(kTiny.torque(0.f) == -2.f);
  CHECK(kTiny.torque(0.5f) == -0.5f);
  CHECK(kTiny.torque(2.f) == 4.f);
  CHECK(kTiny.torque(2.5f) == 0.f);
  CHECK(kTiny.control_reference(1.5f).torque == 2.5f);
}

TEST_CASE("a double table evaluates the paper's plan as the Plan does", "[plan_table]") {
  Table<double, 3, 1, 20> table{};
  flexarm::embedded::fill_plan_table(paper_plan(), table);
  CHECK(table.parity_split);  // symmetric, undamped, one piece
  CHECK(table.has_tip_angle);
  CHECK(table.duration() == 2.0);
  CHECK(table.peak_torque == paper_plan().peak_torque());
  // Both sum the same double coefficients by different recurrences (and the table its precombined rows): a few
  // ulps of each quantity's scale times the ~20 terms, well under 1e-14.
  require_all_below(relative_errors(paper_plan(), table), 1e-14);
}

TEST_CASE("a float table is within 1e-5 of the double plan", "[plan_table]") {
  Table<float, 3, 1, 20> table{};
  paper_plan().table(table);  // the Plan's own spelling of fill_plan_table, which it must equal bit for bit
  Table<float, 3, 1, 20> filled{};
  flexarm::embedded::fill_plan_table(paper_plan(), filled);
  CHECK(std::memcmp(&table, &filled, sizeof table) == 0);
  // Float eps 6e-8: each coefficient rounded once, then ~20 terms summed, growth ~degree: ~1e-6 of a quantity's
  // scale; 1e-5 leaves a factor of ten for the rounding of t and u. (The torque's scale is its peak, the clamped
  // angle's the move: the two numbers eq. (15) feeds on.)
  require_all_below(relative_errors(paper_plan(), table), 1e-5);
}

TEST_CASE("multi-piece, state-to-state and damped plans fill general (not parity-split) tables", "[plan_table]") {
  SECTION("bang-coast-bang with a coast, seven pieces") {
    const auto plan = flexarm::plan_bang_coast_bang(paper_model(), flexarm::RestToRest<double>{0, kQuarterTurn, 2},
                                                    flexarm::BangCoastBangOptions{0.1, 0.2, std::nullopt, 1});
    REQUIRE(plan.pieces() == 7);
    Table<double, 3, 7, 18> table{};
    flexarm::embedded::fill_plan_table(plan, table);
    CHECK_FALSE(table.parity_split);
    require_all_below(relative_errors(plan, table), 1e-14);
    Table<float, 3, 8, 24> roomy{};  // spare capacity stays unused
    flexarm::embedded::fill_plan_table(plan, roomy);
    require_all_below(relative_errors(plan, roomy), 1e-5);
  }
  SECTION("state to state from a vibrating state") {
    auto initial = flexarm::ArmState<double>::rest(0, 3);
    initial.deflection << 1e-3, -2e-4, 1e-5;
    const auto final_state = flexarm::ArmState<double>::rest(kQuarterTurn, 3);
    const auto plan = flexarm::plan_state_to_state(paper_model(), {initial, final_state, 2.0}, kHermite);
    Table<double, 3, 1, 20> table{};
    flexarm::embedded::fill_plan_table(plan, table);
    CHECK_FALSE(table.parity_split);
    require_all_below(relative_errors(plan, table), 1e-14);
  }
  SECTION("state to state from a vibrating state by the free response (the default)") {
    auto initial = flexarm::ArmState<double>::rest(0, 3);
    initial.deflection << 1e-3, -2e-4, 1e-5;
    const auto plan = flexarm::plan_state_to_state(paper_model(), {initial,
                                                   flexarm::ArmState<double>::rest(kQuarterTurn, 3), 2.0});
    // One piece of degree 19 + 25 + omega_3 T / 2 = 188, to 192 = 2^6 3 (state_to_state.hpp).
    REQUIRE(plan.degree() == 192);
    static Table<double, 3, 1, 193> table{};
    flexarm::embedded::fill_plan_table(plan, table);
    CHECK_FALSE(table.parity_split);
    // 193 terms summed by Clenshaw in another order than the Plan's (measured 1.1e-13): 1e-12 of each scale.
    require_all_below(relative_errors(plan, table), 1e-12);
  }
  SECTION("damped modes") {
    const auto model = paper_model().with_damping(Eigen::Vector3d(0.02, 0.01, 0.005));
    const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2});
    Table<double, 3, 1, 20> table{};
    flexarm::embedded::fill_plan_table(plan, table);
    CHECK_FALSE(table.parity_split);
    require_all_below(relative_errors(plan, table), 1e-14);
  }
}

TEST_CASE("outside [0, T] a table holds the boundary state as the Plan does", "[plan_table]") {
  using flexarm::embedded::EvalStatus;
  auto initial = flexarm::ArmState<double>::rest(0, 3);
  initial.deflection << 1e-3, -2e-4, 1e-5;  // a vibrating start: the free-motion deflection acceleration shows
  const auto plan = flexarm::plan_state_to_state(paper_model(), {initial,
                                                 flexarm::ArmState<double>::rest(kQuarterTurn, 3), 2.0}, kHermite);
  Table<double, 3, 1, 20> table{};
  flexarm::embedded::fill_plan_table(plan, table);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<double, EvalStatus>> cases = {{-1, EvalStatus::before_start},
                                                            {-inf, EvalStatus::not_finite_time},
                                                            {3, EvalStatus::after_end},
                                                            {inf, EvalStatus::not_finite_time},
                                                            {nan, EvalStatus::not_finite_time},
                                                            {1, EvalStatus::ok}};
  auto sample = plan.make_sample();
  Table<double, 3, 1, 20>::Sample table_sample;
  for (const auto& [t, status] : cases) {
    INFO("t = " << t);
    CHECK(static_cast<int>(plan.evaluate(t, sample)) == static_cast<int>(status));
    CHECK(table.evaluate(t, table_sample) == status);
    const auto expected = quantities_of(values_of(sample));
    const auto actual = quantities_of(table_sample);
    for (std::size_t q = 0; q < expected.size(); ++q) {
      INFO(expected[q].first);
      // (the same 1e-14 of the scale as inside; the scales here are the move and the deflections' 1e-3)
      CHECK(actual[q].second == Approx(expected[q].second).epsilon(0).margin(1e-14 * 2e3));
    }
    const auto reference = plan.control_reference(t);
    const auto table_reference = table.control_reference(t);
    // the control reference by the table's and the plan's own sums: the same 1e-14 of the scale as above (N m, rad)
    CHECK(table_reference.torque == Approx(reference.torque).epsilon(0).margin(1e-13));
    CHECK(table_reference.clamped_angle == Approx(reference.clamped_angle).epsilon(0).margin(1e-14));
    CHECK(table_reference.clamped_angle_rate == Approx(reference.clamped_angle_rate).epsilon(0).margin(1e-13));
    CHECK(table_reference.motor_angle == Approx(reference.motor_angle).epsilon(0).margin(1e-14));
    CHECK(table_reference.motor_angle_rate == Approx(reference.motor_angle_rate).epsilon(0).margin(1e-13));
    CHECK(table.torque(t) == Approx(plan.torque(t)).epsilon(0).margin(1e-13));
  }
}

TEST_CASE("without tip gains the table's tip angle is NaN, as the Plan's", "[plan_table]") {
  const auto& m = paper_model();
  const flexarm::ModalModel<double> model(m.total_inertia(), m.frequencies(), m.input_gains());
  const auto plan = flexarm::plan_rest_to_rest(model, flexarm::RestToRest<double>{0, kQuarterTurn, 2});
  Table<float, 3, 1, 20> table{};
  flexarm::embedded::fill_plan_table(plan, table);
  Table<float, 3, 1, 20>::Sample sample;
  table.evaluate(1.f, sample);
  CHECK(std::isnan(sample.tip_angle));
  CHECK(std::isnan(sample.tip_angle_rate));
  CHECK(std::isfinite(sample.clamped_angle));
}

TEST_CASE("a plan that does not fit the table is refused with the capacity named", "[plan_table]") {
  using Catch::Matchers::Contains;
  using flexarm::embedded::fill_plan_table;
  const auto five_pieces = flexarm::plan_bang_coast_bang(paper_model(), flexarm::RestToRest<double>{0, kQuarterTurn, 2});
  Table<float, 3, 1, 20> one_piece{};
  CHECK_THROWS_AS(fill_plan_table(five_pieces, one_piece), flexarm::InvalidInput);
  CHECK_THROWS_WITH(fill_plan_table(five_pieces, one_piece),
                    Contains("5 pieces") && Contains("at most 1 (its Pieces parameter)"));
  Table<float, 3, 1, 16> short_table{};
  CHECK_THROWS_AS(fill_plan_table(paper_plan(), short_table), flexarm::InvalidInput);
  CHECK_THROWS_WITH(fill_plan_table(paper_plan(), short_table),
                    Contains("20 Chebyshev coefficients") && Contains("at most 16 (its Coefficients parameter)"));
  Table<float, 2, 1, 20> two_modes{};
  CHECK_THROWS_AS(fill_plan_table(paper_plan(), two_modes), flexarm::InvalidInput);
  CHECK_THROWS_WITH(fill_plan_table(paper_plan(), two_modes),
                    Contains("3 modes") && Contains("exactly 2 (its Modes parameter)"));
}

// A default-constructed table holds no plan, and says so: empty(), at compile time too.
static_assert(Table<float, 1, 1, 2>{}.empty() && Table<float, 1, 1, 2>{}.duration() == 0.f, "empty by default");
static_assert(!kTiny.empty(), "a filled table is not empty");

TEST_CASE("an empty table: zero duration, torque and reference, evaluate says empty_table", "[plan_table]") {
  using flexarm::EvalStatus;
  static const Table<double, 3, 2, 20> empty{};
  CHECK(empty.empty());
  CHECK(empty.duration() == 0);
  CHECK(empty.torque(0.0) == 0);
  const auto reference = empty.control_reference(0.0);
  CHECK((reference.torque == 0 && reference.clamped_angle == 0 && reference.clamped_angle_rate == 0 &&
         reference.motor_angle == 0 && reference.motor_angle_rate == 0));
  Table<double, 3, 2, 20>::Sample sample;
  sample.angle = sample.deflection[2] = 7;  // overwritten
  for (const double t : {-1.0, 0.0, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    CHECK(empty.evaluate(t, sample) == EvalStatus::empty_table);
    CHECK((sample.torque == 0 && sample.angle == 0 && sample.deflection[2] == 0));
  }
  static const flexarm::embedded::HeldTorqueTable<double, 3, 10, 8> held{};
  CHECK(held.empty());
  CHECK(held.duration() == 0);
  CHECK(held.torque(0.0) == 0);
  CHECK(held.evaluate(0.0, sample) == EvalStatus::empty_table);
  CHECK(held.evaluate_tick(0, sample) == EvalStatus::empty_table);
  CHECK((sample.torque == 0 && sample.angle == 0));
}

namespace {

/// Every row the layout names, present or not: the quantity, its index and whether it is odd about T/2.
std::vector<std::pair<int, bool>> named_rows(const flexarm::PlanLayout& rows) {
  std::vector<std::pair<int, bool>> named = {
      {rows.torque(), true},          {rows.clamped_angle(), true},       {rows.output(), true},
      {rows.angle(), true},           {rows.angle_acceleration(), true},  {rows.tip_angle(), true},
      {rows.motor_angle(), true},     {rows.clamped_angle_rate(), false}, {rows.torque_rate(), false},
      {rows.output_rate(), false},    {rows.angle_rate(), false},         {rows.tip_angle_rate(), false},
      {rows.motor_angle_rate(), false}, {rows.friction_torque(), false}};
  for (int i = 0; i < rows.modes; ++i) {
    named.emplace_back(rows.deflection(i), true);
    named.emplace_back(rows.deflection_acceleration(i), true);
    named.emplace_back(rows.deflection_rate(i), false);
  }
  return named;
}

}  // namespace

static_assert(flexarm::PlanLayout{3}.rows() == flexarm::Plan<double, 3>::kQuantities, "Plan reads the layout");
static_assert(flexarm::PlanLayout{3}.rows() == static_cast<int>(Table<float, 3, 1, 20>::kRows),
              "and so does the table");

TEST_CASE("every kind of plan's layout names each row once, odd rows first", "[plan_table][plan_layout]") {
  for (int kind = 0; kind < 8; ++kind)
    for (int modes = 0; modes <= 4; ++modes) {
      const flexarm::PlanLayout rows{modes, {(kind & 1) != 0, (kind & 2) != 0, (kind & 4) != 0}};
      std::vector<int> seen(static_cast<std::size_t>(rows.rows()), 0);
      int present = 0;
      for (const auto& [row, odd] : named_rows(rows)) {
        if (row == flexarm::PlanLayout::kAbsent) continue;
        REQUIRE((row >= 0 && row < rows.rows()));
        ++seen[static_cast<std::size_t>(row)];
        CHECK(rows.is_odd(row) == odd);
        ++present;
      }
      CHECK(present == rows.rows());
      CHECK(std::all_of(seen.begin(), seen.end(), [](int count) { return count == 1; }));
      CHECK((rows.tip_angle() == flexarm::PlanLayout::kAbsent) == !rows.kind.tip_angle);
      CHECK((rows.motor_angle() == flexarm::PlanLayout::kAbsent) == !rows.kind.motor_angle);
      CHECK((rows.friction_torque() == flexarm::PlanLayout::kAbsent) == !rows.kind.friction_torque);
    }
}

TEST_CASE("a Plan holds the table's rows: filling a table halves the constant term and copies", "[plan_table]") {
  const auto& plan = paper_plan();
  const auto& c = plan.coefficients();
  const flexarm::PlanLayout rows = plan.layout();
  REQUIRE(c.rows() == rows.rows());
  // theta_c and y_t are the combinations of eqs. (4), (5), formed from the coefficients in this order: exactly.
  const auto& model = plan.model();
  for (Eigen::Index k = 0; k < c.cols(); ++k) {
    double clamped = c(rows.angle(), k), tip = c(rows.angle(), k);
    for (int i = 0; i < rows.modes; ++i) {
      clamped += model.hub_gains()(i) * c(rows.deflection(i), k);
      tip += model.tip_gains()(i) * c(rows.deflection(i), k);
    }
    CHECK(c(rows.clamped_angle(), k) == clamped);
    CHECK(c(rows.tip_angle(), k) == tip);
  }
  Table<double, 3, 1, 20> table{};
  flexarm::embedded::fill_plan_table(plan, table);
  for (Eigen::Index k = 0; k < c.cols(); ++k)
    for (Eigen::Index r = 0; r < c.rows(); ++r)
      CHECK(table.coefficients[static_cast<std::size_t>(k * c.rows() + r)] == (k == 0 ? 0.5 : 1.0) * c(r, k));
}
