#include "host/metrics/fourier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "driver/error.h"

namespace phosphor::metrics {
namespace {

using Complex = std::complex<double>;

// The definition, summed term by term.
std::vector<Complex> naive_dft(const std::vector<Complex>& x) {
  const size_t n = x.size();
  std::vector<Complex> out(n);
  for (size_t k = 0; k < n; ++k) {
    for (size_t j = 0; j < n; ++j) out[k] += x[j] * std::polar(1.0, -2.0 * M_PI * double(j * k % n) / double(n));
  }
  return out;
}

std::vector<Complex> signal(int n) {
  std::vector<Complex> x(n);
  for (int i = 0; i < n; ++i) x[i] = Complex(std::sin(0.37 * i) + 0.1 * (i % 3), std::cos(1.3 * i * i));
  return x;
}

TEST(Dft, MatchesTheDefinitionForPowersOfTwoAndOtherLengths) {
  for (int n : {1, 2, 3, 4, 5, 7, 8, 12, 16, 49, 64, 97, 300, 451, 480, 640, 1001}) {
    const std::vector<Complex> x = signal(n), want = naive_dft(x);
    std::vector<Complex> got = x;
    Dft(n).forward(got.data());
    for (int k = 0; k < n; ++k) EXPECT_LT(std::abs(got[k] - want[k]), 1e-9 * n) << "n " << n << " k " << k;
    Dft(n).inverse(got.data());
    for (int k = 0; k < n; ++k) EXPECT_LT(std::abs(got[k] - x[k]), 1e-12 * n) << "n " << n << " k " << k;
  }
}

TEST(Dft, AStridedColumnIsTransformedInPlace) {
  // Three interleaved signals; transforming the middle one leaves the others alone.
  const int n = 6;
  std::vector<Complex> data(3 * n, Complex(7.0, 0.0));
  for (int i = 0; i < n; ++i) data[3 * i + 1] = Complex(i == 0 ? 1.0 : 0.0, 0.0);  // a unit impulse
  Dft(n).forward(data.data() + 1, 3);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(std::abs(data[3 * i + 1] - Complex(1.0, 0.0)), 0.0, 1e-12);  // flat spectrum
    EXPECT_EQ(data[3 * i], Complex(7.0, 0.0));
    EXPECT_EQ(data[3 * i + 2], Complex(7.0, 0.0));
  }
}

TEST(Dft, FrequenciesAreSignedAndLengthsAreBounded) {
  EXPECT_DOUBLE_EQ(dft_frequency(0, 8), 0.0);
  EXPECT_DOUBLE_EQ(dft_frequency(3, 8), 0.375);
  EXPECT_DOUBLE_EQ(dft_frequency(4, 8), 0.5);
  EXPECT_DOUBLE_EQ(dft_frequency(5, 8), -0.375);
  EXPECT_DOUBLE_EQ(dft_frequency(3, 5), -0.4);
  EXPECT_THROW(Dft(0), Error);
}

}  // namespace
}  // namespace phosphor::metrics
