/// @file
/// The discrete cosine transform (DCT-I) between a Chebyshev series and its values on a Chebyshev-Lobatto grid,
/// by Eigen's FFT of the even extension: O(K log K) where summing the series at each of K points costs O(K N).
/// For the standard floating-point types only (Eigen's FFT needs them); other scalars sum the series.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <complex>
#include <type_traits>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace flexarm::detail {

/// Whether the FFT serves Scalar.
template <class Scalar>
constexpr bool has_fft = std::is_floating_point_v<Scalar>;

/// The smallest m >= n whose only prime factors are 2, 3 and 5: the sizes the FFT takes in O(m log m).
inline int smooth_size(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int rest = m;
    for (const int factor : {2, 3, 5})
      while (rest % factor == 0) rest /= factor;
    if (rest == 1) return m;
  }
}

/// This thread's FFT: it keeps the twiddle factors of the sizes it has transformed, which cost as much to compute as
/// tens of transforms. Cleared when a ninth size comes, so that a thread keeps at most eight sizes' tables.
template <class Scalar>
Eigen::FFT<Scalar>& thread_fft(int size) {
  thread_local Eigen::FFT<Scalar> fft(Eigen::default_fft_impl<Scalar>(), Eigen::FFT<Scalar>::HalfSpectrum);
  thread_local std::vector<int> sizes;
  if (std::find(sizes.begin(), sizes.end(), size) == sizes.end()) {
    if (sizes.size() >= 8) {
      fft.impl().clear();
      sizes.clear();
    }
    sizes.push_back(size);
  }
  return fft;
}

/// f(u_m) = sum' c_k T_k(u_m) (c_0 halved, as Boost's Chebyshev series) at u_m = -cos(pi m / K), m = 0..K, for
/// size <= K coefficients: T_k(u_m) = (-1)^k cos(pi k m / K), so f(u_m) is half the DFT of the even extension of
/// (-1)^k c_k over 2 K points. Its rounding is a few eps log K sum |c_k|, that of Clenshaw's recurrence.
template <class Scalar>
void chebyshev_values_on_grid(const Scalar* c, Eigen::Index size, int intervals, std::vector<Scalar>& out) {
  static_assert(has_fft<Scalar>, "the FFT takes float, double or long double");
  const auto K = static_cast<std::size_t>(intervals);
  std::vector<Scalar> extended(2 * K, Scalar(0));
  for (Eigen::Index k = 0; k < std::min<Eigen::Index>(size, intervals); ++k) {
    const Scalar term = k % 2 == 0 ? c[k] : -c[k];
    extended[static_cast<std::size_t>(k)] = term;
    if (k > 0) extended[2 * K - static_cast<std::size_t>(k)] = term;
  }
  std::vector<std::complex<Scalar>> spectrum;
  thread_fft<Scalar>(2 * intervals).fwd(spectrum, extended);
  out.resize(K + 1);
  for (std::size_t m = 0; m <= K; ++m) out[m] = spectrum[m].real() / 2;
}

/// Below this many intervals the DCT-I as a matrix product costs less than the FFTs.
constexpr int kSmallestFftTransform = 64;

/// Whether chebyshev_from_lobatto() takes the FFT for N intervals: a standard floating-point type and a smooth N.
template <class Scalar>
bool transform_by_fft(Eigen::Index intervals) {
  return has_fft<Scalar> && intervals >= kSmallestFftTransform && smooth_size(static_cast<int>(intervals)) == intervals;
}

/// The Chebyshev coefficients of each row of `values`, sampled at u_j = -cos(pi j / N), j = 0..N: with E_k the DFT
/// of the row's even extension over 2 N points, c_k = (-1)^k E_k / N, and c_N halved like c_0 (Boost's form).
template <class Scalar, class Values, class Coefficients>
void chebyshev_from_lobatto_by_fft(const Values& values, Coefficients& coefficients) {
  static_assert(has_fft<Scalar>, "the FFT takes float, double or long double");
  const Eigen::Index n = values.cols() - 1;
  const auto N = static_cast<std::size_t>(n);
  std::vector<Scalar> extended(2 * N);
  std::vector<std::complex<Scalar>> spectrum;
  Eigen::FFT<Scalar>& fft = thread_fft<Scalar>(static_cast<int>(2 * n));
  const Scalar scale = Scalar(1) / Scalar(n);
  for (Eigen::Index row = 0; row < values.rows(); ++row) {
    for (std::size_t j = 0; j <= N; ++j) extended[j] = values(row, static_cast<Eigen::Index>(j));
    for (std::size_t j = 1; j < N; ++j) extended[2 * N - j] = extended[j];
    fft.fwd(spectrum, extended);
    for (Eigen::Index k = 0; k <= n; ++k) {
      const Scalar c = spectrum[static_cast<std::size_t>(k)].real() * scale;
      coefficients(row, k) = k % 2 == 0 ? c : -c;
    }
    coefficients(row, n) /= 2;
  }
}

}  // namespace flexarm::detail
