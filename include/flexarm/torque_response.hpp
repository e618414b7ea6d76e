/// @file
/// The exact response of the modal model (eqs. (2)-(3), with modal damping) to a torque given piece by piece as
/// Chebyshev series: the independent check that a plan's torque, and not only its tabulated states, ends the move
/// in the state asked for. Each piece is integrated in closed form (rigid motion) or by the better conditioned of
/// two exact methods (each mode): the polynomial particular solution when the mode oscillates fast over the piece,
/// Duhamel's integral in closed form against the torque's Chebyshev moments when it does not.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/math/special_functions/chebyshev.hpp>
#include <boost/math/special_functions/fpclassify.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "flexarm/arm_state.hpp"
#include "flexarm/modal_model.hpp"

namespace flexarm::detail {

/// delta and delta' of one mode.
template <class Scalar>
struct OscillatorState {
  Scalar deflection{0};
  Scalar rate{0};
};

/// Free motion of delta'' + 2 zeta omega delta' + omega^2 delta = 0 over a time h (0 <= zeta < 1).
template <class Scalar>
OscillatorState<Scalar> free_motion(const Scalar& omega, const Scalar& zeta, const OscillatorState<Scalar>& x,
                                    const Scalar& h) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const Scalar damped = omega * sqrt(1 - zeta * zeta), decay = zeta * omega;
  const Scalar envelope = exp(-decay * h), c = cos(damped * h), s = sin(damped * h) / damped;
  return {envelope * (x.deflection * c + (x.rate + decay * x.deflection) * s),
          envelope * (x.rate * c - (decay * x.rate + omega * omega * x.deflection) * s)};
}

/// Replaces the first `size` Chebyshev coefficients (Boost's c_0/2 convention) by those of the derivative in u,
/// in place: c'_(k-1) = c'_(k+1) + 2 k c_k (the last one becomes zero).
template <class Scalar>
void differentiate_chebyshev(Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c, Eigen::Index size) {
  Scalar above(0), current(0);  // c'_(k+1), c'_k
  for (Eigen::Index k = size - 1; k >= 1; --k) {
    const Scalar below = above + 2 * Scalar(k) * c(k);  // c'_(k-1)
    c(k) = current;
    above = current;
    current = below;
  }
  c(0) = current;
}

/// sum' c_k T_k(1) and sum' c_k T_k(-1) over the first `size` coefficients.
template <class Scalar>
void chebyshev_ends(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c, Eigen::Index size, Scalar& at_right,
                    Scalar& at_left) {
  at_right = at_left = c(0) / 2;
  for (Eigen::Index k = 1; k < size; ++k) {
    at_right += c(k);
    at_left += k % 2 == 0 ? c(k) : Scalar(-c(k));
  }
}

/// One mode over one piece of width `width` under tau(u) = sum' c_k T_k(u), u = 2 (t - t_0) / width - 1:
/// delta = delta_p + (free motion of what remains), delta_p = g / omega^2 sum_j beta_j tau^(j) / omega^j with
/// 1 / (1 + 2 zeta s + s^2) = sum_j beta_j s^j (beta_j = -2 zeta beta_(j-1) - beta_(j-2)). Exact for a polynomial;
/// its rounding is eps times the largest term, returned in `rounding`. The largest term only grows: once the
/// rounding exceeds `give_up` the step stops and returns that rounding with no usable state.
template <class Scalar>
OscillatorState<Scalar> particular_solution_step(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c,
                                                 const Scalar& omega, const Scalar& zeta, const Scalar& gain,
                                                 const OscillatorState<Scalar>& start, const Scalar& width,
                                                 Scalar& rounding,
                                                 const Scalar& give_up = std::numeric_limits<Scalar>::infinity()) {
  using std::abs;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  // current = (2 / (width omega))^j d^j tau / du^j = tau^(j) / omega^j in t: scaled as it goes, so that high
  // derivatives of a high degree neither overflow nor meet an underflowed scale.
  Vector current = c;
  const Scalar step = 2 / (width * omega);
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  Scalar beta_before(0), beta(1);
  Scalar at_right, at_left, rate_right, rate_left;
  Eigen::Index size = c.size();
  chebyshev_ends(current, size, at_right, at_left);
  OscillatorState<Scalar> left, right;  // delta_p and delta_p' / omega at both ends, without g / omega^2
  Scalar largest(0);
  const Scalar rounding_per_term = 8 * eps * abs(gain / (omega * omega)) * Scalar(c.size());  // as returned below
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    differentiate_chebyshev(current, size);
    --size;  // one degree less
    current.head(size) *= step;
    chebyshev_ends(current, std::max<Eigen::Index>(size, 1), rate_right, rate_left);
    left.deflection += beta * at_left;
    right.deflection += beta * at_right;
    left.rate += beta * rate_left;
    right.rate += beta * rate_right;
    largest = std::max({largest, Scalar(abs(beta * at_left)), Scalar(abs(beta * at_right)),
                        Scalar(abs(beta * rate_left)), Scalar(abs(beta * rate_right))});
    const Scalar beta_after = -2 * zeta * beta - beta_before;
    beta_before = beta;
    beta = beta_after;
    at_right = rate_right;
    at_left = rate_left;
    if (rounding_per_term * largest > give_up) {
      rounding = rounding_per_term * largest;
      return {std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::quiet_NaN()};
    }
    if (size == 0) break;
    // Each derivative's sum |c_k| is at most size^2 step times the last one, and |beta_j| <= j + 1: once that
    // ratio is below 1/2, the terms still to come add at most 2 (degree + 1) sum |c_k|.
    const Scalar remaining = current.head(size).cwiseAbs().sum();
    if (Scalar(size * size) * step <= Scalar(0.5) && 2 * Scalar(c.size()) * remaining <= eps * largest) break;
  }
  left.rate *= omega;
  right.rate *= omega;
  const Scalar k = gain / (omega * omega);
  const OscillatorState<Scalar> homogeneous =
      free_motion(omega, zeta, {start.deflection - k * left.deflection, start.rate - k * left.rate}, width);
  rounding = rounding_per_term * largest;
  return {k * right.deflection + homogeneous.deflection, k * right.rate + homogeneous.rate};
}

/// The Chebyshev moments nu_j = int_{-1}^{1} tau(u) T_j(u) du of one piece's torque, shared by every mode and
/// extended on demand: T_k T_j = (T_(k+j) + T_|k-j|) / 2 and int T_n = 2 / (1 - n^2) (n even, else 0), so each
/// moment is a sum over the degree + 1 coefficients of terms at most 2 |c_k|: its rounding is below
/// (degree + 1) eps sum |c_k|.
template <class Scalar>
class TorqueMoments {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  explicit TorqueMoments(const Vector& c) : c_(c) { c_(0) /= 2; }

  /// nu_0 .. nu_(count-1).
  const Vector& up_to(Eigen::Index count) {
    const Eigen::Index known = moments_.size();
    if (count <= known) return moments_;
    const Eigen::Index size = c_.size(), formed = integrals_.size();
    integrals_.conservativeResize(size + count);  // int T_n, n = 0 .. degree + count - 1
    for (Eigen::Index n = formed; n < integrals_.size(); ++n)
      integrals_(n) = n % 2 == 1 ? Scalar(0) : Scalar(2) / Scalar(1 - n * n);
    moments_.conservativeResize(count);
    for (Eigen::Index j = known; j < count; ++j) {
      Scalar sum(0);
      for (Eigen::Index k = j % 2; k < size; k += 2)  // k + j odd: both integrals vanish
        sum += c_(k) * (integrals_(k + j) + integrals_(k > j ? k - j : j - k));
      moments_(j) = sum / 2;
    }
    return moments_;
  }

 private:
  Vector c_;  // with c_0 halved
  Vector moments_;
  Vector integrals_;  // int T_n as far as the moments so far needed them
};

/// Where Miller's recurrence below starts for |z| = omega w / 2 (before any doubling).
template <class Scalar>
Eigen::Index quadrature_length(const Scalar& size) {
  using std::cbrt;
  using std::ceil;
  return static_cast<Eigen::Index>(static_cast<double>(ceil(size + 12 * cbrt(size))) + 32);
}

/// The same by Duhamel's integral, int_0^w tau(t) e^(lambda (w - t)) dt with lambda = -zeta omega + i omega_d, in
/// closed form against the torque's Chebyshev moments (`moments`: this piece's, shared by its modes): with
/// u = 2 t / w - 1 the kernel is g(u) = e^(beta (1 - u)), beta = lambda w / 2, whose Chebyshev coefficients are
/// a_j = 2 e^beta I_j(-beta) (modified Bessel functions), so the integral is w / 2 sum' a_j nu_j.
/// The a_j come from Miller's backward recurrence I_(j-1) = I_(j+1) + (2 j / z) I_j, z = -beta, normalised by
/// g(1) = sum' a_j = 1. I_j is its minimal solution, so the recurrence is stable, and started at
/// S = |z| + 12 |z|^(1/3) + 32 -- beyond the turning point j = |z| by twelve widths |z|^(1/3) of its Airy region,
/// where |I_j| has fallen by e^-38 -- it is exact to a few eps (checked: the normalised |a_S| must be below
/// eps / 1e3, else S doubles). |g| <= 1 on [-1, 1], so |a_j| <= 2: the result's rounding is a few
/// (degree + S) eps w sum |c_k|, the same as a quadrature of the same integrand.
template <class Scalar>
OscillatorState<Scalar> quadrature_step(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c, const Scalar& omega,
                                        const Scalar& zeta, const Scalar& gain, const OscillatorState<Scalar>& start,
                                        const Scalar& width, TorqueMoments<Scalar>* shared = nullptr) {
  using std::abs;
  using std::sqrt;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  TorqueMoments<Scalar> own(shared ? Vector::Zero(1) : c);
  TorqueMoments<Scalar>& moments = shared ? *shared : own;
  const Scalar damped = omega * sqrt(1 - zeta * zeta), decay = zeta * omega;
  // z = -beta = (decay - i damped) w / 2; 1 / z = (z_r + i damped w / 2) / |z|^2.
  const Scalar z_re = decay * width / 2, z_im = -damped * width / 2;
  const Scalar size = omega * width / 2;  // |z|
  const Scalar inverse_re = z_re / (size * size), inverse_im = -z_im / (size * size);
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar big = sqrt(std::numeric_limits<Scalar>::max()), small = 1 / big;
  auto count = quadrature_length(size);
  Vector re, im;
  Scalar norm_re(0), norm_im(0);
  for (int attempt = 0; attempt < 8; ++attempt, count *= 2) {
    re.setZero(count + 1);
    im.setZero(count + 1);
    re(count - 1) = Scalar(1);
    for (Eigen::Index j = count - 1; j >= 1; --j) {
      // y_(j-1) = (2 j / z) y_j + y_(j+1), complex, written out (no library complex product).
      const Scalar f_re = 2 * Scalar(j) * inverse_re, f_im = 2 * Scalar(j) * inverse_im;
      re(j - 1) = f_re * re(j) - f_im * im(j) + re(j + 1);
      im(j - 1) = f_re * im(j) + f_im * re(j) + im(j + 1);
      if (abs(re(j - 1)) + abs(im(j - 1)) > big) {  // rescale what is stored; the tail may underflow harmlessly
        re.segment(j - 1, count + 2 - j) *= small;
        im.segment(j - 1, count + 2 - j) *= small;
      }
    }
    norm_re = re(0) / 2 + re.segment(1, count).sum();
    norm_im = im(0) / 2 + im.segment(1, count).sum();
    if ((abs(re(count - 1)) + abs(im(count - 1))) * 1000 <= eps * (abs(norm_re) + abs(norm_im))) break;
  }
  const Vector& nu = moments.up_to(count + 1);
  Scalar sum_re = re(0) * nu(0) / 2, sum_im = im(0) * nu(0) / 2;
  for (Eigen::Index j = 1; j <= count; ++j) {
    sum_re += re(j) * nu(j);
    sum_im += im(j) * nu(j);
  }
  // Z = w / 2 sum' a_j nu_j, a_j = y_j / (sum' y_j).
  const Scalar norm2 = norm_re * norm_re + norm_im * norm_im;
  const Scalar integral_re = width / 2 * (sum_re * norm_re + sum_im * norm_im) / norm2;
  const Scalar integral_im = width / 2 * (sum_im * norm_re - sum_re * norm_im) / norm2;
  // Im e^(lambda h) = e^(-decay h) sin(damped h); Re = e^(-decay h) cos(damped h).
  const Scalar deflection = integral_im / damped, rate = integral_re - decay * integral_im / damped;
  const OscillatorState<Scalar> free = free_motion(omega, zeta, start, width);
  return {free.deflection + gain * deflection, free.rate + gain * rate};
}

/// The most phase (omega times the piece's width) the quadrature integrates: 1e4 Chebyshev moments.
constexpr double kMaxQuadraturePhase = 2e4;

/// One mode over one piece: the quadrature when its Bessel series is at most twice as long as the torque's (then it
/// costs less than the particular solution's repeated differentiation, and is exact to rounding); else the
/// particular solution when its rounding is below `accuracy` (or, for accuracy 0, below the quadrature's own),
/// which holds for a mode fast against the piece and the torque's degree; the quadrature otherwise, unless it would
/// be too long. `unvouched` gets 0 when the chosen method is exact to rounding
/// here; else the particular solution's rounding estimate (in delta; delta' takes omega times it), or infinity when
/// neither method gives a finite answer.
template <class Scalar>
OscillatorState<Scalar> oscillator_step(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c, const Scalar& omega,
                                        const Scalar& zeta, const Scalar& gain, const OscillatorState<Scalar>& start,
                                        const Scalar& width, const Scalar& accuracy, Scalar& unvouched,
                                        TorqueMoments<Scalar>* moments = nullptr) {
  using std::abs;
  using boost::math::isfinite;
  Scalar rounding;
  // The quadrature's rounding: eps times |g| times the integral of |tau| |h| <= width sum |c_k| / omega.
  const Scalar quadrature_rounding =
      16 * std::numeric_limits<Scalar>::epsilon() * abs(gain) * width * c.cwiseAbs().sum() / omega;
  // Where the quadrature can take over, the particular solution need not finish once it is known to lose.
  const bool quadrature_possible = omega * width <= Scalar(kMaxQuadraturePhase);
  if (quadrature_possible && quadrature_length(omega * width / 2) <= 2 * c.size()) {
    unvouched = Scalar(0);
    return quadrature_step(c, omega, zeta, gain, start, width, moments);
  }
  const Scalar give_up = quadrature_possible ? std::max(accuracy, quadrature_rounding)
                                             : std::numeric_limits<Scalar>::infinity();
  const OscillatorState<Scalar> fast = particular_solution_step(c, omega, zeta, gain, start, width, rounding, give_up);
  const bool fast_is_finite = isfinite(fast.deflection) && isfinite(fast.rate);
  unvouched = Scalar(0);
  if (fast_is_finite && rounding <= std::max(accuracy, quadrature_rounding)) return fast;
  if (quadrature_possible) return quadrature_step(c, omega, zeta, gain, start, width, moments);
  unvouched = fast_is_finite ? rounding : std::numeric_limits<Scalar>::infinity();
  return fast;
}

/// The rigid motion J theta'' = tau (eq. (2)) over one piece, in closed form: int T_k = 2 / (1 - k^2) (k even)
/// and int u T_k = (int T_(k+1) + int T_(k-1)) / 2.
template <class Scalar>
void rigid_step(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& c, const Scalar& inertia, const Scalar& width,
                Scalar& angle, Scalar& angle_rate) {
  auto moment = [](Eigen::Index k) { return k % 2 == 1 ? Scalar(0) : Scalar(2) / Scalar(1 - k * k); };
  Scalar impulse = c(0) / 2 * moment(0), lever = c(0) / 2 * moment(0);  // int tau du, int (1 - u) tau du
  for (Eigen::Index k = 1; k < c.size(); ++k) {
    impulse += c(k) * moment(k);
    lever += c(k) * (moment(k) - (moment(k + 1) + moment(k - 1)) / 2);
  }
  const Scalar half = width / 2;
  angle += angle_rate * width + half * half * lever / inertia;
  angle_rate += half * impulse / inertia;
}

/// The state at the last breakpoint of the modal model driven from `initial` by a torque given as one Chebyshev
/// series a piece (`torque`: degree + 1 coefficients per piece, in the piece's own u), piece p spanning
/// breakpoints[p]..breakpoints[p + 1] of a move of length `duration`. `accuracy` and `error` as in
/// Plan::response_to_torque().
template <class Scalar, int Modes>
ArmState<Scalar, Modes> piecewise_response(const ModalModel<Scalar, Modes>& model,
                                           const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& torque,
                                           const std::vector<Scalar>& breakpoints, int degree,
                                           const Scalar& duration, const ArmState<Scalar, Modes>& initial,
                                           const Scalar& accuracy, Scalar* error) {
  using std::abs;
  const int n = model.modes();
  ArmState<Scalar, Modes> state = initial;
  const Eigen::Index width = degree + 1;
  const auto pieces = static_cast<int>(breakpoints.size()) - 1;
  Scalar rounding_sum(0);
  for (int piece = 0; piece < pieces; ++piece) {
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> c = torque.segment(piece * width, width);
    const auto left = static_cast<std::size_t>(piece);
    const Scalar length = breakpoints[left + 1] - breakpoints[left];
    rigid_step(c, model.total_inertia(), length, state.angle, state.angle_rate);
    Scalar worst(0);
    TorqueMoments<Scalar> moments(c);  // computed once a mode needs them, shared by the rest
    for (int i = 0; i < n; ++i) {
      const Scalar omega = model.frequencies()(i), gain = model.input_gains()(i);
      Scalar unvouched;
      const auto next = oscillator_step<Scalar>(c, omega, model.damping()(i), gain,
                                                {state.deflection(i), state.deflection_rate(i)}, length, accuracy,
                                                unvouched, &moments);
      state.deflection(i) = next.deflection;
      state.deflection_rate(i) = next.rate;
      if (unvouched > 0)
        worst = std::max(worst, Scalar(abs(gain) * unvouched * std::max(Scalar(1), Scalar(omega * duration))));
    }
    rounding_sum += worst;  // a piece's rounding is carried, not damped, by the pieces after it
  }
  if (error) *error = rounding_sum;
  return state;
}

}  // namespace flexarm::detail
