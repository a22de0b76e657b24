// Kernels: normalisation, gradient against finite differences, support.
#include "sph/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

template <class K>
double integral_2d(const K& k) {
  // int W dA = int_0^R 2 pi r W(r) dr, Simpson with many panels.
  const int n = 20000;
  const double R = k.support, dr = R / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr, f = 2 * M_PI * r * k.w(r);
    sum += f * ((i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * dr / 3;
}

template <class K>
void check_kernel(double h) {
  const K k(h);
  EXPECT_NEAR(integral_2d(k), 1.0, 1e-10) << K::kName;
  // Gradient: central differences at points in every piece of the spline.
  for (double s = 0.05; s < K::kSupportFactor; s += 0.0731) {
    const double r = s * h, e = 1e-6 * h;
    const double fd = (k.w(r + e) - k.w(r - e)) / (2 * e);
    EXPECT_NEAR(k.dw(r), fd, 1e-7 * std::abs(k.w(0)) / h) << K::kName << " s=" << s;
  }
  // Compact support, continuity at its edge, no slope at the origin.
  EXPECT_EQ(k.w(k.support), 0.0);
  EXPECT_EQ(k.dw(k.support * 1.01), 0.0);
  EXPECT_NEAR(k.w(k.support * (1 - 1e-9)), 0.0, 1e-20 / (h * h));
  EXPECT_NEAR(k.dw(0.0), 0.0, 1e-12 / (h * h * h));
  EXPECT_GT(k.w(0.0), k.w(0.5 * h));
  // The vector forms give the scalar values lane by lane (the pair loops use
  // them), to round-off: the compiler may fuse multiply-adds differently.
  const sph::simd::Vec r([&](auto i) { return (0.3 + 0.7 * static_cast<double>(i)) * h; });
  const sph::simd::Vec w = k.w(r), dw = k.dw(r);
  for (int i = 0; i < sph::simd::kLanes; ++i) {
    EXPECT_NEAR(w[i], k.w(r[i]), 1e-14 * std::abs(k.w(0.0))) << K::kName;
    EXPECT_NEAR(dw[i], k.dw(r[i]), 1e-14 * std::abs(k.w(0.0)) / h) << K::kName;
  }
}

TEST(Kernel, QuinticNormalisedWithExactGradientAndSupport) { check_kernel<sph::QuinticSpline>(1.3e-5); }
TEST(Kernel, WendlandC2NormalisedWithExactGradientAndSupport) { check_kernel<sph::WendlandC2>(0.7); }

TEST(Kernel, QuinticNormalisationConstantMatchesMorris) {
  const double h = 2.0;
  const sph::QuinticSpline k(h);
  // W(0) = 7/(478 pi h^2) (3^5 - 6 * 2^5 + 15) = 66 * 7 / (478 pi h^2)
  EXPECT_NEAR(k.w(0), 66.0 * 7.0 / (478.0 * M_PI * h * h), 1e-15);
}

TEST(Kernel, LatticeSumIsNearOnePerArea) {
  // On a square lattice with h = 1.5 dx the kernel sums to 1/dx^2 closely.
  const double dx = 1.0;
  const sph::QuinticSpline k(1.5 * dx);
  double sum = 0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) sum += k.w(std::hypot(i * dx, j * dx));
  EXPECT_NEAR(sum * dx * dx, 1.0, 1e-3);
}

}  // namespace
