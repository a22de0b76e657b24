// Pressure-gradient formulations, the subject of Ma & Ge (2008)
// (docs/references.md), docs/physics.md eqs. (14)-(17). Each is a
// stateless functor giving the scalar s of a pair's contribution
//     dv_a/dt += -s * grad_a W_ab,   s = row_factor(1/rho_a) * pair_coefficient(...),
// and the pair loop is templated on it, so the choice costs nothing per pair.
// The loop hands each functor per-particle values it computed once per
// evaluation: q = particle_term(p, 1/rho, m) and the inverse density, and
// multiplies a row's sum by row_factor once, so a pair costs as few
// multiplications as the form allows. T is double or simd::Vec (a block of
// neighbours b).
#pragma once

namespace sph {

// Standard symmetric form (Ma & Ge 2008 eq. 5; docs/physics.md eq. (14)):
//   PG_a = -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
struct SymmetricPressureGradient {
  static constexpr const char* kName = "symmetric";
  static double particle_term(double p, double inv_rho, double /*m*/) { return p * inv_rho * inv_rho; }
  static double row_factor(double /*inv_rhoa*/) { return 1.0; }
  template <class T>
  static T pair_coefficient(double qa, T qb, T /*inv_rhob*/, T mb) {
    return mb * (qa + qb);
  }
};

// Asymmetric form (Ma & Ge 2008 eq. 7 without the B term; docs/physics.md
// eqs. (15)-(16)):
//   PG_a = -(1/rho_a) sum_b (m_b/rho_b) p_b grad_a W_ab
// The particle term is V_b p_b with V_b = m_b / rho_b, so a pair's
// coefficient is q_b alone.
struct AsymmetricPressureGradient {
  static constexpr const char* kName = "asymmetric";
  static double particle_term(double p, double inv_rho, double m) { return m * inv_rho * p; }
  static double row_factor(double inv_rhoa) { return inv_rhoa; }
  template <class T>
  static T pair_coefficient(double /*qa*/, T qb, T /*inv_rhob*/, T /*mb*/) {
    return qb;
  }
};

// Difference form (zero for a uniform pressure on any particle set;
// docs/physics.md eq. (17)):
//   PG_a = -(1/rho_a) sum_b (m_b/rho_b) (p_b - p_a) grad_a W_ab
struct DifferencePressureGradient {
  static constexpr const char* kName = "difference";
  static double particle_term(double p, double /*inv_rho*/, double /*m*/) { return p; }
  static double row_factor(double inv_rhoa) { return inv_rhoa; }
  template <class T>
  static T pair_coefficient(double qa, T qb, T inv_rhob, T mb) {
    return mb * inv_rhob * (qb - qa);
  }
};

}  // namespace sph
