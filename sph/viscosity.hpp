// Morris, Fox & Zhu (1997) viscous term, eq. (4) of the seed paper:
//   dv_a/dt += sum_b m_b (mu_a + mu_b) v_ab / (rho_a rho_b)
//              * (r_ab . grad_a W_ab) / (|r_ab|^2 + 0.01 h^2),   mu = rho nu.
#pragma once

#include <cmath>

namespace sph {

// Scalar multiplying v_ab for one pair; dw = dW/dr at r = sqrt(r2).
inline double morris_viscous_coefficient(double mb, double rhoa, double rhob, double nu, double r2,
                                         double dw, double eps_h2) {
  const double mu_sum = nu * (rhoa + rhob);
  const double r = std::sqrt(r2);
  return mb * mu_sum / (rhoa * rhob) * (r * dw) / (r2 + eps_h2);
}

}  // namespace sph
