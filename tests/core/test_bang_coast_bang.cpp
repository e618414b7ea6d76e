// Bang-coast-bang design outputs (the paper's remark at the end of Sect. III): exact rest-to-rest, smooth enough
// for the inversion, and a peak torque at least 70 % below the 19th-degree polynomial's on the paper's example.
#include <catch2/catch.hpp>

#include <cmath>
#include <flexarm/bang_coast_bang.hpp>
#include <flexarm/flexarm.hpp>
#include <flexarm/planner.hpp>

#include "modal_response.hpp"

using flexarm::BangCoastBangOptions;
using flexarm::BangCoastBangProfile;
using flexarm::ModalModel;
using flexarm::RestToRest;

namespace {
const ModalModel<double>& paper_model(int modes = 3) {
  static const auto ten = ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 10);
  static const auto three = ten.truncated(3);
  return modes == 3 ? three : ten;
}
const double kFinal = M_PI / 2;

/// Largest residual amplitude sqrt(delta^2 + (delta'/omega)^2) after T over the plant's modes (Duhamel's
/// integral, independent of the plan's own states), with every frequency scaled by (1 + error).
double residual(const flexarm::Plan<double>& plan, const ModalModel<double>& plant, double error = 0) {
  double worst = 0;
  for (int i = 0; i < plant.modes(); ++i) {
    const double omega = plant.frequencies()(i) * (1 + error);
    const auto end = flexarm::testing::mode_response<double>([&](double t) { return plan.torque(t); }, omega, 0.0,
                                                             plant.input_gains()(i), plan.duration(), 0, 0, 800);
    worst = std::max(worst, std::hypot(end.deflection, end.deflection_rate / omega));
  }
  return worst;
}
}  // namespace

TEST_CASE("the normalised profile: Y(0) = 0, Y(1) = 1, C^(r+2) across breakpoints, odd acceleration",
          "[bang-coast-bang]") {
  const double transition = GENERATE(0.05, 0.1, 0.25);
  const double coast = GENERATE(0.0, 0.2);
  if (4 * transition + coast > 1) return;
  const int r = GENERATE(3, 7);
  const BangCoastBangProfile<double> profile(transition, coast, r);
  CAPTURE(transition, coast, r);
  const auto points = profile.breakpoints();
  REQUIRE(points.size() == static_cast<std::size_t>(profile.pieces()) + 1);
  Eigen::VectorXd left(r + 5), right(r + 5);
  profile.derivatives(0, 0.0, left);
  CHECK(left(0) == Approx(0).margin(1e-15));  // Y(0) = 0 from polynomial pieces in closed form: a few ulps of Y = O(1)
  // derivatives k <= r + 2 vanish at 0; each is a sum scaled by w^-k, so rounding grows with k
  for (int k = 1; k <= r + 2; ++k) CHECK(left(k) == Approx(0).margin(1e-12));
  profile.derivatives(profile.pieces() - 1, 1.0, right);
  CHECK(right(0) == Approx(1).epsilon(1e-14));  // Y(1) = 1: a few ulps
  // the same at 1, after summing all pieces: rounding of Y^(k) ~ a w^-k, times the pieces' ~1e4 ulps
  for (int k = 1; k <= r + 2; ++k) CHECK(right(k) == Approx(0).margin(1e-9 * std::pow(transition, -k)));
  // Every derivative up to r + 2 agrees across each inner breakpoint (relative to its scale a / w^(k-2)).
  for (int piece = 1; piece < profile.pieces(); ++piece) {
    profile.derivatives(piece - 1, points[piece], left);
    profile.derivatives(piece, points[piece], right);
    for (int k = 0; k <= r + 2; ++k) {
      const double scale = profile.acceleration() * std::pow(transition, -std::max(0, k - 2));
      // the pieces are fitted apart: their derivatives agree to the fits' rounding, ~1e5 ulps of each scale
      CHECK(std::abs(left(k) - right(k)) <= 1e-11 * scale);
    }
    CHECK(std::abs(left(r + 3) - right(r + 3)) > 0);  // and no more: the next derivative jumps
  }
  // y'' = a sigma with |sigma| <= 1, reaching 1: a is the peak acceleration, 4 for the sharp bang-bang.
  double peak = 0;
  for (int piece = 0; piece < profile.pieces(); ++piece)
    for (int j = 0; j <= 50; ++j) {
      const double x = points[piece] + (points[piece + 1] - points[piece]) * j / 50.0;
      profile.derivatives(piece, x, left);
      peak = std::max(peak, std::abs(left(2)));
      Eigen::VectorXd mirror(3);
      const int other = profile.pieces() - 1 - piece;
      profile.derivatives(other, 1 - x, mirror);
      CHECK(mirror(2) == Approx(-left(2)).margin(1e-12));  // odd about 1/2
      CHECK(mirror(0) == Approx(1 - left(0)).margin(1e-13));  // the mirror's sum: a few hundred ulps of Y = O(1)
    }
  // the 50-point sampling reaches the exact peak of each piece's flat top: rounding only
  CHECK(peak == Approx(profile.acceleration()).epsilon(1e-12));
  CHECK(profile.acceleration() > 4);
  CHECK(profile.acceleration() < 4 / ((1 - 2 * transition - coast) * (1 - coast)) * 1.5);
}

TEST_CASE("the paper's example: >= 70 % lower peak than the 19th degree, as exactly rest-to-rest",
          "[bang-coast-bang][paper]") {
  const auto& model = paper_model();
  const RestToRest<double> move{0, kFinal, 2.0};
  const auto polynomial = flexarm::plan_rest_to_rest(model, move);
  const auto bcb = flexarm::plan_bang_coast_bang(model, move);
  REQUIRE(bcb.pieces() == 5);
  REQUIRE(bcb.degree() == 17);  // r = 2 n_e + 1 = 7
  const double reduction = 1 - bcb.peak_torque() / polynomial.peak_torque();
  const double floor = 4 * model.total_inertia() * kFinal / 4;
  INFO("peak: polynomial " << polynomial.peak_torque() << " N m, bang-coast-bang " << bcb.peak_torque()
                           << " N m (" << 100 * reduction << " % lower; " << bcb.peak_torque() / floor
                           << " x the rigid floor)");
  CHECK(reduction >= 0.70);
  CHECK(bcb.peak_torque() >= floor);
  // Rest at both ends, by the plan's own states and by Duhamel's integral of its torque (3 and 10 modes).
  CHECK(bcb.final_state().angle == Approx(kFinal).epsilon(1e-13));
  CHECK(bcb.final_state().deflection.cwiseAbs().maxCoeff() < 1e-14);
  CHECK(bcb.final_state().deflection_rate.cwiseAbs().maxCoeff() < 1e-13);
  CHECK(bcb.torque(0) == Approx(0).margin(1e-12));
  CHECK(bcb.torque(2.0) == Approx(0).margin(1e-12));
  const double own = residual(bcb, model), own_polynomial = residual(polynomial, model);
  const double ten = residual(bcb, paper_model(10)), ten_polynomial = residual(polynomial, paper_model(10));
  INFO("residual amplitude after T, 3-mode plant: bang-coast-bang " << own << ", polynomial " << own_polynomial
                                                                      << "; 10-mode plant: " << ten << ", "
                                                                      << ten_polynomial);
  CHECK(own < 1e-12);  // rad: rounding of a plan exact for its own modes, ~1e4 ulps of the 1.57 rad move
  CHECK(own_polynomial < 1e-12);
  // The neglected modes 4..10 are another matter: the transitions last 0.2 s, a few periods of mode 4, where the
  // polynomial's torque is far smoother (measured 4.5e-6 against 3.5e-12; wider, smoother transitions trade
  // peak for it: transition 0.15, smoothness 14 leaves 3.7e-11 at 68.7 % lower peak).
  CHECK(ten < 1e-5);
  CHECK(ten_polynomial < 1e-10);  // measured 3.5e-12: the smooth torque barely excites modes 4..10
}

TEST_CASE("the torque is continuous with its rate across the breakpoints; a coast lowers the peak speed",
          "[bang-coast-bang]") {
  const auto& model = paper_model();
  const RestToRest<double> move{0.2, -1.0, 1.5};
  BangCoastBangOptions options;
  options.coast = GENERATE(0.0, 0.3);
  const auto plan = flexarm::plan_bang_coast_bang(model, move, options);
  auto before = plan.make_sample(), after = plan.make_sample();
  for (std::size_t k = 1; k + 1 < plan.breakpoints().size(); ++k) {
    const double t = plan.breakpoints()[k];
    // just before the breakpoint: 1e-12 of t, far inside the torque's smooth variation
    plan.evaluate(t * (1 - 1e-12), before);
    plan.evaluate(t, after);
    // across a breakpoint the torque is continuous (C^(r+2)): the 1e-12 step of t changes it by ~1e-12 tau' t, and the
    // rate by ~1e-12 tau'' t, far below these bounds
    CHECK(before.torque == Approx(after.torque).margin(1e-8 * plan.peak_torque()));
    CHECK(before.torque_rate == Approx(after.torque_rate).margin(1e-6 * plan.peak_torque()));
  }
  // the move's end from the pieces' sums: ~400 ulps of 1 rad
  CHECK(plan.final_state().angle == Approx(-1.0).epsilon(1e-13));
  CHECK(plan.final_state().deflection.cwiseAbs().maxCoeff() < 1e-13);  // rounding of the tables' end columns
  if (options.coast > 0) {
    const auto no_coast = flexarm::plan_bang_coast_bang(model, move);
    plan.evaluate(0.75, before);
    no_coast.evaluate(0.75, after);
    CHECK(std::abs(before.output_rate) < std::abs(after.output_rate));
    CHECK(plan.peak_torque() > no_coast.peak_torque());
  }
}

TEST_CASE("robust bang-coast-bang plans, and validation by field", "[bang-coast-bang][errors]") {
  const auto& model = paper_model();
  const RestToRest<double> move{0, kFinal, 2.0};
  BangCoastBangOptions robust;
  robust.robust_order = 2;
  const auto plan = flexarm::plan_bang_coast_bang(model, move, robust);
  CHECK(plan.degree() == 2 * 13 + 3);
  CHECK(residual(plan, model) < 1e-12);  // rad: exact rest-to-rest but for rounding, as the non-robust plan
  CHECK(residual(plan, model, 0.01) < residual(flexarm::plan_bang_coast_bang(model, move), model, 0.01));

  using Catch::Matchers::Contains;
  auto with = [&](auto change) {
    BangCoastBangOptions options;
    change(options);
    return flexarm::plan_bang_coast_bang(model, move, options);
  };
  CHECK_THROWS_WITH(with([](auto& o) { o.transition = 0; }), Contains("transition = 0 is invalid"));
  CHECK_THROWS_WITH(with([](auto& o) { o.transition = 0.3; }), Contains("(0, 0.25]"));
  CHECK_THROWS_WITH(with([](auto& o) { o.coast = -0.1; }), Contains("coast = -0.1 is invalid"));
  CHECK_THROWS_WITH(with([](auto& o) { o.coast = 0.7; }), Contains("at most 1 - 4 transition = 0.6"));
  CHECK_THROWS_WITH(with([](auto& o) { o.smoothness = 5; }), Contains("smoothness = 5 is invalid: allowed 6"));
  CHECK_THROWS_WITH(with([](auto& o) { o.robust_order = 4; }), Contains("robust_order = 4"));
  CHECK_THROWS_AS(flexarm::plan_bang_coast_bang(model, RestToRest<double>{0, 1, -1}), flexarm::InvalidInput);
}
