// Morris, Fox & Zhu (1997) viscous term, docs/physics.md eq. (19) (also the
// second sum of Ma & Ge 2008 eq. 4; docs/references.md):
//   dv_a/dt += sum_b m_b (mu_a + mu_b) v_ab / (rho_a rho_b)
//              * (r_ab . grad_a W_ab) / (|r_ab|^2 + eta h^2),   mu = rho nu.
#pragma once

namespace sph {

// Scalar multiplying v_ab for one pair, from the inverse densities and
// q = (r_ab . grad_a W_ab) / (|r_ab|^2 + eta h^2) = r (dW/dr) / (r^2 + eta h^2),
// a pair's geometry alone (the force pass reads it from the list's stored
// pair geometry). With mu = rho nu,
// (mu_a + mu_b) / (rho_a rho_b) = nu (1/rho_a + 1/rho_b).
// T: double or simd::Vec.
template <class T>
T morris_viscous_coefficient(T mb, double inv_rhoa, T inv_rhob, double nu, T q) {
  return mb * nu * (inv_rhoa + inv_rhob) * q;
}

// The same over nu: nu is one value for the whole fluid, so the force pass
// (sph/forces.cpp) multiplies a row's sum by it once instead of every pair.
template <class T>
T morris_viscous_coefficient_over_nu(T mb, double inv_rhoa, T inv_rhob, T q) {
  return mb * (inv_rhoa + inv_rhob) * q;
}

}  // namespace sph
