// Smoothing kernels in 2D. Each is a small value type with w(r) and dw(r) =
// dW/dr, inlined into the pair loop, which is templated on the kernel type.
#pragma once

#include <algorithm>
#include <cmath>

namespace sph {

// Quintic spline (Morris 1997), support 3h, sigma = 7 / (478 pi h^2).
struct QuinticSpline {
  static constexpr double kSupportFactor = 3.0;  // support radius / h
  static constexpr const char* kName = "quintic";
  double h, inv_h, sigma, support;

  explicit QuinticSpline(double h_)
      : h(h_), inv_h(1.0 / h_), sigma(7.0 / (478.0 * M_PI * h_ * h_)), support(3.0 * h_) {}

  // Branch-free: each piece is max(0, k - s)^5, so the pair loop has no
  // unpredictable branch on r.
  double w(double r) const {
    const double s = r * inv_h;
    const double a = pos(3.0 - s), b = pos(2.0 - s), c = pos(1.0 - s);
    return sigma * (p5(a) - 6.0 * p5(b) + 15.0 * p5(c));
  }

  double dw(double r) const {
    const double s = r * inv_h;
    const double a = pos(3.0 - s), b = pos(2.0 - s), c = pos(1.0 - s);
    return -5.0 * sigma * inv_h * (p4(a) - 6.0 * p4(b) + 15.0 * p4(c));
  }

 private:
  static double pos(double x) { return x > 0.0 ? x : 0.0; }
  static double p4(double x) { const double x2 = x * x; return x2 * x2; }
  static double p5(double x) { return p4(x) * x; }
};

// Wendland C2 (Wendland 1995; Dehnen & Aly 2012 scaling), support 2h,
// W = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), q = r / h.
struct WendlandC2 {
  static constexpr double kSupportFactor = 2.0;
  static constexpr const char* kName = "wendland_c2";
  double h, inv_h, sigma, support;

  explicit WendlandC2(double h_)
      : h(h_), inv_h(1.0 / h_), sigma(7.0 / (4.0 * M_PI * h_ * h_)), support(2.0 * h_) {}

  double w(double r) const {
    const double q = r * inv_h;
    const double t = std::max(0.0, 1.0 - 0.5 * q), t2 = t * t;
    return sigma * t2 * t2 * (2.0 * q + 1.0);
  }

  double dw(double r) const {
    const double q = r * inv_h;
    const double t = std::max(0.0, 1.0 - 0.5 * q);
    return -5.0 * sigma * inv_h * q * t * t * t;
  }
};

}  // namespace sph
