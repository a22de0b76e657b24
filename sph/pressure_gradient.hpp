// Pressure-gradient formulations, the subject of Ma & Ge (2008). Each is a
// stateless functor giving the scalar s of a pair's contribution
//     dv_a/dt += -s * grad_a W_ab,
// and the pair loop is templated on it, so the choice costs nothing per pair.
#pragma once

namespace sph {

// Standard symmetric form (seed eq. 5):
//   PG_a = -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
struct SymmetricPressureGradient {
  static constexpr const char* kName = "symmetric";
  static double coefficient(double pa, double rhoa, double pb, double rhob, double mb) {
    return mb * (pa / (rhoa * rhoa) + pb / (rhob * rhob));
  }
};

// Asymmetric form (from seed eq. 7, dropping the B term):
//   PG_a = -(1/rho_a) sum_b (m_b/rho_b) p_b grad_a W_ab
struct AsymmetricPressureGradient {
  static constexpr const char* kName = "asymmetric";
  static double coefficient(double /*pa*/, double rhoa, double pb, double rhob, double mb) {
    return mb / rhob * pb / rhoa;
  }
};

// Difference form (zero for a uniform pressure on any particle set):
//   PG_a = -(1/rho_a) sum_b (m_b/rho_b) (p_b - p_a) grad_a W_ab
struct DifferencePressureGradient {
  static constexpr const char* kName = "difference";
  static double coefficient(double pa, double rhoa, double pb, double rhob, double mb) {
    return mb / rhob * (pb - pa) / rhoa;
  }
};

}  // namespace sph
