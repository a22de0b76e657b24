#include "sph/profile.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

Profile bin_profile(int n, const double* y, const double* u, const int8_t* kind, double y_lo,
                    double y_hi, int bins) {
  return bin_line_profile(n, n, nullptr, y, u, kind, 0.0, 0.0, y_lo, y_hi, bins);
}

Profile bin_line_profile(int n, int fluid, const double* x, const double* y, const double* u,
                         const int8_t* kind, double x_line, double half_width, double y_lo,
                         double y_hi, int bins, const std::function<double(double, double)>& exact_u) {
  Profile p;
  p.y.assign(bins, 0.0);
  p.u.assign(bins, 0.0);
  p.u_exact.assign(bins, 0.0);
  p.count.assign(bins, 0);
  const double scale = bins / (y_hi - y_lo);
  for (int i = 0; i < n; ++i) {
    if ((kind ? kind[i] != 0 : i >= fluid) || (x && std::abs(x[i] - x_line) >= half_width)) continue;
    const int b = std::clamp(static_cast<int>(std::floor((y[i] - y_lo) * scale)), 0, bins - 1);
    p.y[b] += y[i];
    p.u[b] += u[i];
    if (exact_u) p.u_exact[b] += exact_u(x[i], y[i]);
    ++p.count[b];
  }
  for (int b = 0; b < bins; ++b) {
    const double k = std::max(p.count[b], 1);
    p.y[b] = p.count[b] ? p.y[b] / k : y_lo + (b + 0.5) / scale;
    p.u[b] /= k;
    p.u_exact[b] /= k;
  }
  return p;
}

void apply_exact(Profile& p, const std::function<double(double)>& exact_u) {
  for (size_t b = 0; b < p.y.size(); ++b) p.u_exact[b] = exact_u(p.y[b]);
}

ProfileErrors profile_errors(const Profile& p) {
  ProfileErrors e;
  double num = 0, den = 0, max_diff = 0, max_exact = 0;
  for (size_t b = 0; b < p.y.size(); ++b) {
    if (p.count[b] == 0) continue;
    const double d = p.u[b] - p.u_exact[b];
    num += d * d;
    den += p.u_exact[b] * p.u_exact[b];
    max_diff = std::max(max_diff, std::abs(d));
    max_exact = std::max(max_exact, std::abs(p.u_exact[b]));
    ++e.bins;
  }
  e.l2_rel = den > 0 ? std::sqrt(num / den) : std::sqrt(num);
  e.linf_rel = max_exact > 0 ? max_diff / max_exact : max_diff;
  return e;
}

}  // namespace sph
