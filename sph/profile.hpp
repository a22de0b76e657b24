// Binned velocity profile u(y) and its errors against an exact solution,
// docs/physics.md eqs. (35)-(37). Cases measure with it (sph/case.hpp), so
// the solver's summary and the monitor report the same numbers.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace sph {

struct Profile {
  std::vector<double> y;        // mean y of the particles in each bin [m]
  std::vector<double> u;        // mean u of those particles [m/s]
  std::vector<double> u_exact;  // exact u at the bin's mean y [m/s]
  std::vector<int> count;       // particles in each bin [-]
};

struct ProfileErrors {
  // sqrt(sum_bins (u - u_exact)^2 / sum_bins u_exact^2)
  double l2_rel = 0;
  // max_bins |u - u_exact| / max_bins |u_exact|
  double linf_rel = 0;
  int bins = 0;  // non-empty bins used
};

// Bins fluid particles (kind == 0, or all when kind is null) by y into
// `bins` equal bins over [y_lo, y_hi], averaging u over x.
Profile bin_profile(int n, const double* y, const double* u, const int8_t* kind, double y_lo,
                    double y_hi, int bins);

// u(y) on the vertical line x = x_line: the fluid particles (kind == 0, or
// [0, fluid) when kind is null) within half_width of it (all of them when x
// is null), binned by y into
// `bins` bins over [y_lo, y_hi]. With exact_u, a bin's u_exact is the mean of
// exact_u(x, y) at its particles; otherwise zero. Empty bins keep their centre.
Profile bin_line_profile(int n, int fluid, const double* x, const double* y, const double* u,
                         const int8_t* kind, double x_line, double half_width, double y_lo,
                         double y_hi, int bins,
                         const std::function<double(double x, double y)>& exact_u = nullptr);

// Fills profile.u_exact from the exact u at each bin's mean y.
void apply_exact(Profile& profile, const std::function<double(double y)>& exact_u);

ProfileErrors profile_errors(const Profile& profile);

}  // namespace sph
