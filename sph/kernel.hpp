// Smoothing kernels in 2D. Each is a small value type with w(r) and dw(r) =
// dW/dr, inlined into the pair loop, which is templated on the kernel type.
// w and dw take a double or a simd::Vec of distances (branch-free either way).
#pragma once

#include "sph/config.hpp"
#include "sph/simd.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

// W(r) = w_scale() * w_shape(r) and dW/dr = dw_scale() * dw_shape(r) of a
// kernel K that defines the four (its scale apart so that a pass over many
// pairs can apply the constants once a row or fold them into its other
// factors: the pair geometry pass of sph/forces.cpp).
template <class K>
struct KernelValues {
  double w(double r) const { return self().w_scale() * self().w_shape(r); }
  double dw(double r) const { return self().dw_scale() * self().dw_shape(r); }
  SPH_INLINE simd::Vec w(const simd::Vec& r) const { return self().w_scale() * self().w_shape(r); }
  SPH_INLINE simd::Vec dw(const simd::Vec& r) const { return self().dw_scale() * self().dw_shape(r); }

 private:
  SPH_INLINE const K& self() const { return static_cast<const K&>(*this); }
};

// Quintic spline (Morris, Fox & Zhu 1997), support 3h, sigma = 7 / (478 pi h^2):
//   W = sigma [(3-s)+^5 - 6 (2-s)+^5 + 15 (1-s)+^5], s = r/h, docs/physics.md eqs. (4)-(5).
struct QuinticSpline : KernelValues<QuinticSpline> {
  static constexpr double kSupportFactor = 3.0;  // support radius / h
  static constexpr const char* kName = "quintic";
  double h, inv_h, sigma, support;

  explicit QuinticSpline(double h_)
      : h(h_), inv_h(1.0 / h_), sigma(7.0 / (478.0 * M_PI * h_ * h_)), support(3.0 * h_) {}

  double w_scale() const { return sigma; }
  double dw_scale() const { return -5.0 * sigma * inv_h; }
  // Branch-free: each piece is max(0, k - s)^5, so the pair loop has no
  // unpredictable branch on r.
  template <class T>
  SPH_INLINE T w_shape(T r) const {
    const T s = r * inv_h;
    const T a = pos(3.0 - s), b = pos(2.0 - s), c = pos(1.0 - s);
    return p5(a) - 6.0 * p5(b) + 15.0 * p5(c);
  }
  template <class T>
  SPH_INLINE T dw_shape(T r) const {
    const T s = r * inv_h;
    const T a = pos(3.0 - s), b = pos(2.0 - s), c = pos(1.0 - s);
    return p4(a) - 6.0 * p4(b) + 15.0 * p4(c);
  }

 private:
  template <class T>
  SPH_INLINE static T pos(T x) {
    using std::max;  // stdx::max for vectors, by argument-dependent lookup
    return max(x, T(0.0));
  }
  template <class T>
  SPH_INLINE static T p4(T x) { const T x2 = x * x; return x2 * x2; }
  template <class T>
  SPH_INLINE static T p5(T x) { return p4(x) * x; }
};

// Wendland C2 (Wendland 1995; Dehnen & Aly 2012 scaling), support 2h,
// W = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), q = r / h; docs/physics.md eqs. (6)-(7),
// citations in docs/references.md.
struct WendlandC2 : KernelValues<WendlandC2> {
  static constexpr double kSupportFactor = 2.0;
  static constexpr const char* kName = "wendland_c2";
  double h, inv_h, sigma, support;

  explicit WendlandC2(double h_)
      : h(h_), inv_h(1.0 / h_), sigma(7.0 / (4.0 * M_PI * h_ * h_)), support(2.0 * h_) {}

  double w_scale() const { return sigma; }
  double dw_scale() const { return -5.0 * sigma * inv_h; }
  template <class T>
  SPH_INLINE T w_shape(T r) const {
    using std::max;
    const T q = r * inv_h;
    const T t = max(T(0.0), 1.0 - 0.5 * q), t2 = t * t;
    return t2 * t2 * (2.0 * q + 1.0);
  }
  template <class T>
  SPH_INLINE T dw_shape(T r) const {
    using std::max;
    const T q = r * inv_h;
    const T t = max(T(0.0), 1.0 - 0.5 * q);
    return q * t * t * t;
  }
};

// Support radius / h of a kernel kind.
inline double kernel_support_factor(KernelKind kind) {
  return kind == KernelKind::WendlandC2 ? WendlandC2::kSupportFactor : QuinticSpline::kSupportFactor;
}

}  // namespace sph
