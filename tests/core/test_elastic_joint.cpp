// The elastic joint (docs/elastic_joint.md): a rotor I_R behind a torsional spring k drives the hub. Checked against
// a finite-element model written here, the rigid joint (k -> infinity), the free rotor (k -> 0), cpp_bin_float_50,
// and the kinetic-energy orthonormality that includes the rotor.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "flexarm/beam_modes.hpp"
#include "flexarm/modal_model.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using flexarm::ArmData;
using flexarm::ArmParameters;
using flexarm::BeamModes;

ArmData<double> elastic_data(double length, double density, double rigidity, double hub, double mass, double inertia,
                             double rotor, double stiffness) {
  ArmData<double> data{length, density, rigidity, hub, mass, inertia};
  data.rotor_inertia = rotor;
  data.joint_stiffness = stiffness;
  return data;
}

/// The arm of the public MATLAB project that extends the paper: EI = 0.6, l = 0.7, rho = 4, I_R = 1, k = 100.
ArmData<double> matlab_arm(double payload) { return elastic_data(0.7, 4.0, 0.6, 0.0, payload, 0.0, 1.0, 100.0); }

struct NamedData {
  std::string name;
  ArmData<double> data;
};

std::vector<NamedData> elastic_arms() {
  return {{"MATLAB arm, no payload", matlab_arm(0.0)},
          {"MATLAB arm, 2 kg payload", matlab_arm(2.0)},
          {"paper arm, soft gearbox", elastic_data(0.7, 2.975, 2.4507, 1.95e-3, 0.117, 0.0, 1e-3, 5.0)},
          {"payload inertia, stiff spring", elastic_data(0.8, 2.0, 5.0, 0.05, 0.5, 0.2, 0.02, 2000.0)},
          {"light rotor", elastic_data(1.2, 0.5, 3.0, 1e-4, 0.1, 1e-3, 1e-5, 1.0)}};
}

/// omega_i^2 of the first `count` flexible modes of a finite-element model: N Hermite cubic beam elements (y, y'
/// at each node, y(0) = 0 pinned at the axis, y'(0) the hub angle), the rotor's angle as one more DOF, the spring
/// k (theta_m - y'(0))^2 / 2, J0 on y'(0), Mp and Jp on the tip's y and y'. The rigid mode (omega = 0) is dropped.
std::vector<double> finite_element_eigenvalues(const ArmData<double>& arm, int elements, int count) {
  const int size = 2 + 2 * elements;  // rotor, y'(0), then (y, y') of nodes 1..N
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(size, size), mass = Eigen::MatrixXd::Zero(size, size);
  const double h = arm.length / elements, ei = arm.flexural_rigidity, rho = arm.linear_density;
  Eigen::Matrix4d element_k, element_m;
  element_k << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h * h, -6 * h, 2 * h * h, -12, -6 * h, 12, -6 * h, 6 * h, 2 * h * h,
      -6 * h, 4 * h * h;
  element_k *= ei / (h * h * h);
  element_m << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h * h, 13 * h, -3 * h * h, 54, 13 * h, 156, -22 * h, -13 * h,
      -3 * h * h, -22 * h, 4 * h * h;
  element_m *= rho * h / 420;
  for (int e = 0; e < elements; ++e) {
    // Element DOFs: (y, y') of node e and e+1; node 0's y is fixed (index -1).
    const int dofs[4] = {e == 0 ? -1 : 2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3};
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 4; ++c)
        if (dofs[a] >= 0 && dofs[c] >= 0) {
          stiffness(dofs[a], dofs[c]) += element_k(a, c);
          mass(dofs[a], dofs[c]) += element_m(a, c);
        }
  }
  const int rotor = 0, hub = 1, tip = size - 2, tip_slope = size - 1;
  stiffness(rotor, rotor) += arm.joint_stiffness;
  stiffness(hub, hub) += arm.joint_stiffness;
  stiffness(rotor, hub) -= arm.joint_stiffness;
  stiffness(hub, rotor) -= arm.joint_stiffness;
  mass(rotor, rotor) += arm.rotor_inertia;
  mass(hub, hub) += arm.hub_inertia;
  mass(tip, tip) += arm.payload_mass;
  mass(tip_slope, tip_slope) += arm.payload_inertia;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiffness, mass, Eigen::EigenvaluesOnly);
  std::vector<double> values;
  for (int i = 1; i <= count; ++i) values.push_back(solver.eigenvalues()(i));
  return values;
}

/// omega_i^2 Richardson-extrapolated over N, 2N, 4N elements: the Hermite cubic eigenvalue error is
/// C h^4 + D h^6 + ..., so two eliminations leave O(h^8).
std::vector<double> extrapolated_eigenvalues(const ArmData<double>& arm, int elements, int count) {
  const auto coarse = finite_element_eigenvalues(arm, elements, count);
  const auto medium = finite_element_eigenvalues(arm, 2 * elements, count);
  const auto fine = finite_element_eigenvalues(arm, 4 * elements, count);
  std::vector<double> result;
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    const double first = (16 * medium[i] - coarse[i]) / 15, second = (16 * fine[i] - medium[i]) / 15;
    result.push_back((64 * second - first) / 63);
  }
  return result;
}

template <class Scalar>
ArmParameters<Scalar> arm_of(const ArmData<double>& data) {
  ArmData<Scalar> wide{Scalar(data.length),       Scalar(data.linear_density), Scalar(data.flexural_rigidity),
                       Scalar(data.hub_inertia),  Scalar(data.payload_mass),   Scalar(data.payload_inertia)};
  wide.rotor_inertia = Scalar(data.rotor_inertia);
  wide.joint_stiffness = Scalar(data.joint_stiffness);
  return ArmParameters<Scalar>(wide);
}

}  // namespace

TEST_CASE("the elastic joint's fields are validated with their names and ranges", "[elastic_joint]") {
  ArmData<double> data = matlab_arm(0.0);
  data.rotor_inertia = -1;
  CHECK_THROWS_WITH(ArmParameters<double>(data), Contains("rotor_inertia") && Contains("-1") && Contains(">= 0"));
  data = matlab_arm(0.0);
  data.joint_stiffness = 0;
  CHECK_THROWS_WITH(ArmParameters<double>(data), Contains("joint_stiffness") && Contains("> 0"));
  data.joint_stiffness = std::nan("");
  CHECK_THROWS_WITH(ArmParameters<double>(data), Contains("joint_stiffness"));
  // Absent (the default, infinite): the paper's rigid joint.
  CHECK_FALSE(ArmParameters<double>(ArmData<double>{0.7, 4.0, 0.6, 0.0, 0.0, 0.0}).has_elastic_joint());
  CHECK(ArmParameters<double>(matlab_arm(0.0)).has_elastic_joint());
}

TEST_CASE("the frequency equation agrees with a finite-element model of rotor, spring, hub, beam and payload",
          "[elastic_joint]") {
  const int count = 4;
  for (const NamedData& named : elastic_arms()) {
    SECTION(named.name) {
      const BeamModes<double> modes(arm_of<double>(named.data), count);
      for (int i = 0; i < count; ++i) {
        // The mesh grows with the mode (6 (i+1), 12 (i+1), 24 (i+1) elements): the extrapolated mesh error,
        // O((beta h)^8), and the dense eigensolver's rounding, which grows as N^4 (eps times the stiffest element
        // over omega_i^2), then both stay near 1e-10 (observed); 1e-8 relative in omega^2 leaves room for both.
        const double reference = extrapolated_eigenvalues(named.data, 6 * (i + 1), i + 1).back();
        CAPTURE(i, modes[i].frequency, std::sqrt(reference));
        CHECK_THAT(modes[i].frequency * modes[i].frequency, WithinRel(reference, 1e-8));
      }
    }
  }
}

TEST_CASE("the rotor inertia changes the frequencies (it enters through the spring)", "[elastic_joint]") {
  ArmData<double> heavier = matlab_arm(0.0);
  heavier.rotor_inertia = 2.0;
  const BeamModes<double> light(arm_of<double>(matlab_arm(0.0)), 3), heavy(arm_of<double>(heavier), 3);
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    // As the finite-element test above.
    const double reference = extrapolated_eigenvalues(heavier, 6 * (i + 1), i + 1).back();
    CHECK_THAT(heavy[i].frequency * heavy[i].frequency, WithinRel(reference, 1e-8));
  }
  // Doubling I_R lowers the first frequency by 10 % (3.623 -> 3.278 rad/s), far beyond any tolerance above.
  CHECK(light[0].frequency > 1.05 * heavy[0].frequency);
}

TEST_CASE("a stiff joint (k -> infinity) is the rigid joint with J0 + I_R", "[elastic_joint]") {
  const int count = 6;
  for (const NamedData& named : elastic_arms()) {
    SECTION(named.name) {
      ArmData<double> stiff = named.data, rigid = named.data;
      // The spring's correction to omega_i^2 is relative ~ I_R omega_i^2 / k: below 1e-11 with k = 1e18 here.
      stiff.joint_stiffness = 1e18;
      rigid.hub_inertia += rigid.rotor_inertia;
      rigid.rotor_inertia = 0;
      rigid.joint_stiffness = std::numeric_limits<double>::infinity();
      const BeamModes<double> elastic(arm_of<double>(stiff), count), reference(arm_of<double>(rigid), count);
      for (int i = 0; i < count; ++i) {
        CAPTURE(i);
        // k = 1e18 differs from a rigid joint by ~omega^2 I_R / k relative, far below 1e-10; the roots converge to
        // ~1e-13
        CHECK_THAT(elastic[i].frequency, WithinRel(reference[i].frequency, 1e-10));
        // The rotor turns with the hub: psi_R = phi'(0) of the rigid joint's mode.
        CHECK_THAT(elastic[i].rotor_angle(), WithinRel(reference[i].base_slope(), 1e-10));
        CHECK_THAT(elastic[i].base_slope(), WithinRel(reference[i].base_slope(), 1e-10));
        CHECK_THAT(elastic[i].tip_value(), WithinRel(reference[i].tip_value(), 1e-10));
      }
      // An infinite k with I_R is exactly the rigid hub J0 + I_R (the same dimensionless arm).
      ArmData<double> infinite = named.data;
      infinite.joint_stiffness = std::numeric_limits<double>::infinity();
      const BeamModes<double> same(arm_of<double>(infinite), count);
      for (int i = 0; i < count; ++i) CHECK(same[i].frequency == reference[i].frequency);
      CHECK(same.total_inertia() == reference.total_inertia());
    }
  }
}

TEST_CASE("a soft joint (k -> 0) separates into a free rotor and the arm with the hub alone", "[elastic_joint]") {
  const int count = 5;
  for (const NamedData& named : elastic_arms()) {
    SECTION(named.name) {
      ArmData<double> soft = named.data, arm_alone = named.data;
      const double k = 1e-9;
      soft.joint_stiffness = k;
      arm_alone.rotor_inertia = 0;
      arm_alone.joint_stiffness = std::numeric_limits<double>::infinity();
      const BeamModes<double> elastic(arm_of<double>(soft), count + 1), reference(arm_of<double>(arm_alone), count);
      // The first mode: rotor against the (rigid) arm, omega^2 = k (I_R + J_a)/(I_R J_a), J_a the arm's inertia;
      // the arm's flexibility corrects it by a relative ~ k/(J_a omega_flex^2) < 1e-8.
      const double rotor = named.data.rotor_inertia, arm_inertia = ArmParameters<double>(arm_alone).total_inertia();
      CHECK_THAT(elastic[0].frequency * elastic[0].frequency,
                 WithinRel(k * (rotor + arm_inertia) / (rotor * arm_inertia), 1e-7));
      // Its rotor angle, normalised with I_R psi^2 + J_a (psi I_R/J_a)^2 = 1.
      CHECK_THAT(elastic[0].rotor_angle(), WithinRel(std::sqrt(arm_inertia / (rotor * (rotor + arm_inertia))), 1e-7));
      for (int i = 0; i < count; ++i) {
        CAPTURE(i);
        // The spring shifts the arm's omega_i^2 by a relative ~ k/(J0_eff omega_i^2): below 1e-7 here.
        CHECK_THAT(elastic[i + 1].frequency, WithinRel(reference[i].frequency, 1e-7));
        // Above the rotor's frequency the hub turns against the rotor: phi'(0) < 0 when psi_R > 0.
        CHECK_THAT(std::abs(elastic[i + 1].base_slope()), WithinRel(reference[i].base_slope(), 1e-6));
        // The rotor barely moves in the arm's modes: psi_R = phi'(0) k/(k - I_R omega^2).
        CHECK(std::abs(elastic[i + 1].rotor_angle()) < 1e-6 * reference[i].base_slope());
      }
    }
  }
}

TEST_CASE("elastic-joint roots and gains agree with cpp_bin_float_50", "[elastic_joint][multiprecision]") {
  using Wide = boost::multiprecision::cpp_bin_float_50;
  const int count = 20;
  for (const NamedData& named : elastic_arms()) {
    SECTION(named.name) {
      const BeamModes<double> narrow(arm_of<double>(named.data), count);
      const BeamModes<Wide> wide(arm_of<Wide>(named.data), count);
      for (int i = 0; i < count; ++i) {
        CAPTURE(i);
        // Roots to 1e-13 relative (TOMS 748 stops at ~4 eps, simple roots); gains to 1e-11 relative to the largest
        // gain of the mode (they lose up to ~b eps through the cofactors).
        CHECK_THAT(narrow[i].beta, WithinRel(static_cast<double>(wide[i].beta), 1e-13));
        const double size = std::max(std::abs(static_cast<double>(wide[i].rotor_angle())),
                                     std::abs(static_cast<double>(wide[i].base_slope())));
        CHECK_THAT(narrow[i].rotor_angle(), WithinAbs(static_cast<double>(wide[i].rotor_angle()), 1e-11 * size));
        CHECK_THAT(narrow[i].base_slope(), WithinAbs(static_cast<double>(wide[i].base_slope()), 1e-11 * size));
      }
    }
  }
}

TEST_CASE("elastic-joint modes are orthonormal with the rotor and satisfy the hub's and rotor's equations",
          "[elastic_joint]") {
  const int count = 20;
  for (const NamedData& named : elastic_arms()) {
    SECTION(named.name) {
      const ArmData<double>& d = named.data;
      const BeamModes<double> modes(arm_of<double>(d), count);
      // Panels of width <= 1/beta_max, 20 Gauss points each: exact to ~1e-25 relative for these shapes.
      const int panels = static_cast<int>(std::ceil(modes[count - 1].beta * d.length));
      const double width = d.length / panels;
      const auto integral = [&](const auto& f) {
        double sum = 0;
        for (int p = 0; p < panels; ++p)
          sum += boost::math::quadrature::gauss<double, 20>::integrate(f, p * width, (p + 1) * width);
        return sum;
      };
      for (int i = 0; i < count; ++i) {
        const auto& mi = modes[i];
        CAPTURE(i);
        for (int j = 0; j <= i; ++j) {
          const auto& mj = modes[j];
          CAPTURE(j);
          const double inner =
              integral([&](double x) { return d.linear_density * mi.shape(x) * mj.shape(x); }) +
              d.hub_inertia * mi.base_slope() * mj.base_slope() + d.rotor_inertia * mi.rotor_angle() * mj.rotor_angle() +
              d.payload_mass * mi.tip_value() * mj.tip_value() + d.payload_inertia * mi.tip_slope() * mj.tip_slope();
          // Kinetic-energy orthonormality with the rotor; 1e-10 leaves room for rounding (observed ~1e-13).
          CHECK_THAT(inner, WithinAbs(i == j ? 1.0 : 0.0, 1e-10));
        }
        // No net angular momentum: orthogonal to the rigid rotation (rotor, hub and link turning together).
        const double rigid = integral([&](double x) { return d.linear_density * x * mi.shape(x); }) +
                             d.hub_inertia * mi.base_slope() + d.rotor_inertia * mi.rotor_angle() +
                             d.payload_mass * d.length * mi.tip_value() + d.payload_inertia * mi.tip_slope();
        CHECK_THAT(rigid, WithinAbs(0.0, 1e-10 * std::sqrt(ArmParameters<double>(d).total_inertia())));
        // The rotor: -I_R omega^2 psi_R + k (psi_R - phi'(0)) = 0; the hub: EI phi''(0) + J0 omega^2 phi'(0) +
        // k (psi_R - phi'(0)) = 0; each relative to its largest term.
        const double omega2 = mi.frequency * mi.frequency, k = d.joint_stiffness;
        const double spring = k * (mi.rotor_angle() - mi.base_slope());
        const double rotor_size = std::abs(d.rotor_inertia * omega2 * mi.rotor_angle()) + std::abs(spring);
        CHECK_THAT((-d.rotor_inertia * omega2 * mi.rotor_angle() + spring) / rotor_size, WithinAbs(0.0, 1e-9));
        const double bending = d.flexural_rigidity * mi.shape(0, 2), hub = d.hub_inertia * omega2 * mi.base_slope();
        const double hub_size = std::abs(bending) + std::abs(hub) + std::abs(spring);
        CHECK_THAT((bending + hub + spring) / hub_size, WithinAbs(0.0, 1e-9));
        CHECK(mi.rotor_angle() > 0);
      }
    }
  }
}

TEST_CASE("the modal model's input gains are the rotor's angles, its hub gains phi'(0)", "[elastic_joint]") {
  const ArmParameters<double> arm = arm_of<double>(matlab_arm(2.0));
  const BeamModes<double> modes(arm, 3);
  const auto model = flexarm::ModalModel<double>::from_arm(arm, 3);
  REQUIRE(model.has_hub_gains());
  // J = I_R + J0 + rho l^3/3 + Mp l^2 + Jp, by hand: 1 + 0 + 4 * 0.343/3 + 2 * 0.49 + 0.
  CHECK_THAT(model.total_inertia(), WithinRel(1 + 4 * 0.343 / 3 + 2 * 0.49, 1e-15));
  Eigen::VectorXd delta(3);
  delta << 0.1, -0.2, 0.3;
  double motor = 0.5, hub = 0.5;
  for (int i = 0; i < 3; ++i) {
    CHECK(model.input_gains()(i) == modes[i].rotor_angle());
    CHECK(model.hub_gains()(i) == modes[i].base_slope());
    motor += modes[i].rotor_angle() * delta(i);
    hub += modes[i].base_slope() * delta(i);
  }
  // sums of three products, the same terms in another order: a few ulps
  CHECK_THAT(flexarm::motor_angle(model, 0.5, delta), WithinRel(motor, 1e-14));
  CHECK_THAT(flexarm::clamped_angle(model, 0.5, delta), WithinRel(hub, 1e-14));
  // Truncation and new damping keep the hub gains; the rigid joint has none apart from its input gains.
  CHECK(model.truncated(2).hub_gains()(1) == model.hub_gains()(1));
  CHECK(model.with_damping(Eigen::VectorXd::Constant(3, 0.01)).has_hub_gains());
  CHECK_FALSE(flexarm::ModalModel<double>::from_arm(flexarm::paper_arm<double>(), 3).has_hub_gains());
}
