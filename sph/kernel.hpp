// Smoothing kernels in 2D. Each is a small value type with w(r) and dw(r) =
// dW/dr, inlined into the pair loop, which is templated on the kernel type.
#pragma once

#include <cmath>

namespace sph {

// Quintic spline (Morris 1997), support 3h, sigma = 7 / (478 pi h^2).
struct QuinticSpline {
  static constexpr double kSupportFactor = 3.0;  // support radius / h
  static constexpr const char* kName = "quintic";
  double h, inv_h, sigma, support;

  explicit QuinticSpline(double h_)
      : h(h_), inv_h(1.0 / h_), sigma(7.0 / (478.0 * M_PI * h_ * h_)), support(3.0 * h_) {}

  double w(double r) const {
    const double s = r * inv_h;
    if (s >= 3.0) return 0.0;
    const double a = p5(3.0 - s);
    if (s >= 2.0) return sigma * a;
    const double b = p5(2.0 - s);
    if (s >= 1.0) return sigma * (a - 6.0 * b);
    return sigma * (a - 6.0 * b + 15.0 * p5(1.0 - s));
  }

  double dw(double r) const {
    const double s = r * inv_h;
    if (s >= 3.0) return 0.0;
    const double k = -5.0 * sigma * inv_h;
    const double a = p4(3.0 - s);
    if (s >= 2.0) return k * a;
    const double b = p4(2.0 - s);
    if (s >= 1.0) return k * (a - 6.0 * b);
    return k * (a - 6.0 * b + 15.0 * p4(1.0 - s));
  }

 private:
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
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q, t2 = t * t;
    return sigma * t2 * t2 * (2.0 * q + 1.0);
  }

  double dw(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * sigma * inv_h * q * t * t * t;
  }
};

}  // namespace sph
