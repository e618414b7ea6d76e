/// @file
/// Bang-coast-bang design outputs (the paper's remark at the end of Sect. III): the acceleration of the design
/// output is shaped as accelerate / (coast) / decelerate,
///   y_d''(x) = a sigma(x),   x = t / T,   sigma: 0 -> +1 -> (0 ->) -1 -> 0,
/// with each change of level a smooth step sigma_0 + (sigma_1 - sigma_0) s(u) built from the symmetric
/// rest-to-rest polynomial s(u) = I_u(r+1, r+1) (rest_profile.hpp) over its own transition piece. sigma is then
/// C^r across every breakpoint and y_d is C^(r+2); with r >= 2 m n_e the inversion of eq. (13) stays exact and
/// the torque continuous, with r >= 2 m n_e + 1 the torque rate too.
///
/// y_d and y_d' follow by exact double integration of the step on each piece (incomplete beta identities):
///   S1(u) = int_0^u s = u I_u(p,p) - 1/2 I_u(p+1,p),
///   S2(u) = int_0^u S1 = u^2/2 I_u(p,p) - u/2 I_u(p+1,p) + (p+1)/(4(2p+1)) I_u(p+2,p),   p = r + 1,
/// and the level a follows from the move length. sigma is odd about x = 1/2, so y_d'(1) = 0 by construction.
#pragma once

#include <Eigen/Core>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/fpclassify.hpp>
#include <optional>
#include <string>
#include <vector>

#include "flexarm/arm_state.hpp"
#include "flexarm/end_check.hpp"
#include "flexarm/error.hpp"
#include "flexarm/modal_model.hpp"
#include "flexarm/plan.hpp"
#include "flexarm/profile.hpp"
#include "flexarm/rest_profile.hpp"

namespace flexarm {

/// The shape of y_d'' (fractions of the move time T).
struct BangCoastBangOptions {
  /// Length of each of the four transitions (start, end of acceleration, start of deceleration, end), as a
  /// fraction of T; without coast the two middle ones merge into one transition +1 -> -1 of twice this length.
  /// (0, 0.25]; 4 transition + coast <= 1.
  double transition = 0.1;
  /// Length of the coast phase (y_d'' = 0) as a fraction of T, [0, 1). 0 (the default) is the smooth bang-bang
  /// profile, the lowest peak torque for a given T; a coast trades peak torque for a lower peak speed.
  double coast = 0;
  /// r: each transition is a step of degree 2r + 1, C^r at its ends (when absent, the default 2 m n_e + 1, which
  /// keeps the torque rate continuous; at least 2 m n_e). The profile pieces have degree 2r + 3.
  std::optional<int> smoothness;
  /// m of the robust plans (1, 2 or 3): each mode factor raised to the power m.
  int robust_order = 1;
};

/// r = 2 m n_e + 1: torque and torque rate continuous.
inline int default_bang_coast_bang_smoothness(int modes, int robust_order = 1) {
  return 2 * robust_order * modes + 1;
}

/// The normalised design output Y(x) with Y(0) = 0, Y(1) = 1, Y^(k)(0) = Y^(k)(1) = 0 for k = 1..r+2, as
/// polynomial pieces of degree 2r + 3.
template <class Scalar = double>
class BangCoastBangProfile {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  /// @throws InvalidInput when transition, coast or smoothness is outside its range.
  BangCoastBangProfile(const Scalar& transition, const Scalar& coast, int smoothness) : step_(smoothness) {
    detail::require(boost::math::isfinite(transition) && transition > 0 && transition <= Scalar(0.25),
                    "transition", transition, "a fraction of the move time in (0, 0.25]");
    detail::require(boost::math::isfinite(coast) && coast >= 0 && coast < 1, "coast", coast,
                    "a fraction of the move time in [0, 1)");
    detail::require(4 * transition + coast <= Scalar(1) + Scalar(16) * std::numeric_limits<Scalar>::epsilon(),
                    "coast", coast,
                    "at most 1 - 4 transition = " + detail::format_value(Scalar(1) - 4 * transition) +
                        " (four transitions and the coast must fit in the move)");
    detail::require(smoothness >= 1 && 2 * smoothness + 3 < kMaxCoefficients, "smoothness", smoothness,
                    "1 to " + std::to_string((kMaxCoefficients - 4) / 2));
    const Scalar w = transition, half = (1 - coast) / 2;
    const Scalar gap = std::numeric_limits<Scalar>::epsilon() * 64;
    auto add = [&](const Scalar& from, const Scalar& to, const Scalar& level_from, const Scalar& level_to) {
      if (to - from > gap) pieces_.push_back(Piece{from, to, level_from, level_to});
    };
    add(Scalar(0), w, Scalar(0), Scalar(1));
    add(w, half - w, Scalar(1), Scalar(1));
    if (coast > gap) {
      add(half - w, half, Scalar(1), Scalar(0));
      add(half, 1 - half, Scalar(0), Scalar(0));
      add(1 - half, 1 - half + w, Scalar(0), Scalar(-1));
    } else {
      add(half - w, half + w, Scalar(1), Scalar(-1));
    }
    add(1 - half + w, 1 - w, Scalar(-1), Scalar(-1));
    add(1 - w, Scalar(1), Scalar(-1), Scalar(0));
    pieces_.front().from = Scalar(0);
    pieces_.back().to = Scalar(1);
    for (std::size_t k = 1; k < pieces_.size(); ++k) pieces_[k].from = pieces_[k - 1].to;
    // Integrate sigma twice with a = 1, then scale so that Y(1) = 1.
    Scalar value(0), rate(0);
    for (auto& piece : pieces_) {
      piece.value = value;
      piece.rate = rate;
      Vector end(2);
      piece_derivatives(piece, piece.to, end, Scalar(1));
      value = end(0);
      rate = end(1);
    }
    level_ = 1 / value;
  }

  /// a: the peak of |Y''| (the rigid bang-bang profile has 4).
  Scalar acceleration() const noexcept { return level_; }
  int smoothness() const noexcept { return step_.half_order(); }
  int degree() const noexcept { return 2 * step_.half_order() + 3; }
  int pieces() const noexcept { return static_cast<int>(pieces_.size()); }
  std::vector<Scalar> breakpoints() const {
    std::vector<Scalar> points{Scalar(0)};
    for (const auto& piece : pieces_) points.push_back(piece.to);
    return points;
  }

  /// out(k) = Y^(k)(x), k = 0..out.size()-1, from piece `piece`'s own polynomial.
  void derivatives(int piece, const Scalar& x, Vector& out) const {
    piece_derivatives(pieces_[static_cast<std::size_t>(piece)], x, out, level_);
  }

  /// The ProfileShape of y_d = start + travel Y(t / T) for the Plan.
  ProfileShape<Scalar> shape(const Scalar& start, const Scalar& travel) const {
    ProfileShape<Scalar> profile;
    profile.breakpoints = breakpoints();
    profile.degree = degree();
    const BangCoastBangProfile copy = *this;
    profile.derivatives = [copy, start, travel](int piece, const Scalar& x, Vector& out) {
      copy.derivatives(piece, x, out);
      out *= travel;
      out(0) += start;
    };
    return profile;
  }

 private:
  struct Piece {
    Scalar from, to, level_from, level_to;
    Scalar value{0}, rate{0};  // Y, Y' at `from` for a = 1
  };

  void piece_derivatives(const Piece& piece, const Scalar& x, Vector& out, const Scalar& a) const {
    using boost::math::ibeta;
    const Scalar w = piece.to - piece.from;
    const Scalar h = x - piece.from;
    const Scalar jump = piece.level_to - piece.level_from;
    const Eigen::Index count = out.size();
    if (jump == 0) {
      const Scalar level = piece.level_from;
      out.setZero();
      out(0) = a * (piece.value + piece.rate * h + level * h * h / 2);
      if (count > 1) out(1) = a * (piece.rate + level * h);
      if (count > 2) out(2) = a * level;
      return;
    }
    const int r = step_.half_order();
    const Scalar p(r + 1);
    Scalar u = h / w;
    u = u < 0 ? Scalar(0) : (u > 1 ? Scalar(1) : u);
    const Scalar i0 = ibeta(p, p, u), i1 = ibeta(p + 1, p, u), i2 = ibeta(p + 2, p, u);
    const Scalar s1 = u * i0 - i1 / 2;
    const Scalar s2 = u * u / 2 * i0 - u / 2 * i1 + (p + 1) / (4 * (2 * p + 1)) * i2;
    out(0) = a * (piece.value + piece.rate * h + w * w * (piece.level_from * u * u / 2 + jump * s2));
    if (count > 1) out(1) = a * (piece.rate + w * (piece.level_from * u + jump * s1));
    if (count > 2) out(2) = a * (piece.level_from + jump * i0);
    Scalar scale = a * jump;
    for (Eigen::Index k = 3; k < count; ++k) {
      scale /= w;
      out(k) = scale * step_.derivative(static_cast<int>(k - 2), u);
    }
  }

  RestProfile<Scalar> step_;
  std::vector<Piece> pieces_;
  Scalar level_{4};
};

/// The rest-to-rest plan with a bang-coast-bang design output y_d = theta_i + (theta_f - theta_i) Y(t / T).
/// The move is exactly rest-to-rest on the model (as plan_rest_to_rest); what changes is the torque: close to the
/// rigid bang-bang torque +-4 J (theta_f - theta_i) / T^2 instead of the polynomial's late, high peak.
/// @throws InvalidInput for a bad duration, angle, robust order, transition, coast or smoothness
///         (smoothness below 2 m n_e would make the torque jump); NumericalLimit when the plan overflows or
///         misses the rest states (docs/accuracy.md, Numerical limits).
template <class Scalar, int Modes>
Plan<Scalar, Modes> plan_bang_coast_bang(const ModalModel<Scalar, Modes>& model, const RestToRest<Scalar>& move,
                                         const BangCoastBangOptions& options = {}) {
  detail::validate_move(model, move);
  const int m = options.robust_order;
  detail::require(m >= 1 && m <= 3, "robust_order", m, "1, 2 or 3");
  const int n = model.modes();
  const int r = options.smoothness.value_or(default_bang_coast_bang_smoothness(n, m));
  const int lowest = 2 * m * n;
  detail::require(r >= lowest && 2 * r + 3 < kMaxCoefficients, "smoothness", r,
                  std::to_string(lowest) + " (2 m n_e, for a continuous torque) to " +
                      std::to_string((kMaxCoefficients - 4) / 2));
  const BangCoastBangProfile<Scalar> shape(Scalar(options.transition), Scalar(options.coast), r);
  return Plan<Scalar, Modes>(model, move.duration,
                             shape.shape(move.initial_angle, move.final_angle - move.initial_angle), m,
                             ArmState<Scalar, Modes>::rest(move.initial_angle, n),
                             ArmState<Scalar, Modes>::rest(move.final_angle, n));
}

}  // namespace flexarm
