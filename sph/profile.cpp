#include "sph/profile.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

Profile bin_profile(int n, const double* y, const double* u, const int8_t* kind, double y_lo,
                    double y_hi, int bins) {
  Profile p;
  p.y.assign(bins, 0.0);
  p.u.assign(bins, 0.0);
  p.u_exact.assign(bins, 0.0);
  p.count.assign(bins, 0);
  const double scale = bins / (y_hi - y_lo);
  for (int i = 0; i < n; ++i) {
    if (kind && kind[i] != 0) continue;
    const int b = std::clamp(static_cast<int>(std::floor((y[i] - y_lo) * scale)), 0, bins - 1);
    p.y[b] += y[i];
    p.u[b] += u[i];
    ++p.count[b];
  }
  for (int b = 0; b < bins; ++b) {
    if (p.count[b] > 0) {
      p.y[b] /= p.count[b];
      p.u[b] /= p.count[b];
    } else {
      p.y[b] = y_lo + (b + 0.5) / scale;
    }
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
