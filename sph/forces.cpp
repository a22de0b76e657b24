#include "sph/forces.hpp"

#include "sph/kernel.hpp"
#include "sph/pressure_gradient.hpp"
#include "sph/viscosity.hpp"

#include <cmath>

namespace sph {

namespace {

template <class Kernel, class PressureGradient, class Wall>
class PairLoop final : public ForceEvaluator {
 public:
  PairLoop(const ForceParams& params, const Box& box, std::vector<Solid> solids)
      : k_(params.h), prm_(params), box_(box), solids_(std::move(solids)),
        eps_h2_(params.viscosity_eta * params.h * params.h) {}

  double support() const override { return k_.support; }
  double kernel(double r) const override { return k_.w(r); }

  void evaluate(Particles& P, NeighborGrid& grid) const override {
    grid.update(P.x, P.y);
    if (prm_.density == DensityMethod::Summation) sum_density(P, grid);
    const int nf = P.fluid;
    for (int a = 0; a < nf; ++a) P.p[a] = prm_.eos.pressure(P.rho[a]);
    update_boundary(P, grid);
    accelerate(P, grid);
  }

 private:
  // rho_a = sum_b m_b W_ab over fluid and boundary neighbours, self included.
  void sum_density(Particles& P, const NeighborGrid& grid) const {
    const double w0 = k_.w(0.0);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < P.fluid; ++a) {
      double rho = P.m[a] * w0;
      grid.for_each_neighbor(a, P.x, P.y, [&](int b, double, double, double r2) {
        rho += P.m[b] * k_.w(std::sqrt(r2));
      });
      P.rho[a] = rho;
    }
  }

  void update_boundary(Particles& P, const NeighborGrid& grid) const {
    const int nf = P.fluid, n = P.size();
    if constexpr (std::is_same_v<Wall, MorrisWall>) {
      for (int w = nf; w < n; ++w) P.p[w] = prm_.eos.pressure(P.rho[w]);
    } else {
#pragma omp parallel for schedule(static)
      for (int w = nf; w < n; ++w) {
        double sw = 0, su = 0, sv = 0, sp = 0, srx = 0, sry = 0;
        grid.for_each_neighbor(w, P.x, P.y, [&](int f, double dx, double dy, double r2) {
          if (f >= nf) return;
          const double wf = k_.w(std::sqrt(r2));
          sw += wf;
          su += P.u[f] * wf;
          sv += P.v[f] * wf;
          sp += P.p[f] * wf;
          srx += P.rho[f] * dx * wf;  // (dx, dy) = r_w - r_f
          sry += P.rho[f] * dy * wf;
        });
        const Solid& s = solids_[P.solid[w - nf]];
        if (sw > 0) {
          // Solids move at constant velocity here, so a_wall = 0.
          const double p = (sp + prm_.gx * srx + prm_.gy * sry) / sw;
          P.p[w] = p;
          P.rho[w] = prm_.eos.density(p);
          P.wall_u[w - nf] = 2.0 * s.vx - su / sw;
          P.wall_v[w - nf] = 2.0 * s.vy - sv / sw;
        } else {
          P.rho[w] = prm_.rho0;
          P.p[w] = prm_.eos.pressure(prm_.rho0);
          P.wall_u[w - nf] = s.vx;
          P.wall_v[w - nf] = s.vy;
        }
      }
    }
  }

  // Velocity difference the viscous term uses for fluid a and boundary b.
  void wall_velocity_difference(const Particles& P, int a, int b, double dx, double dy,
                                double& du, double& dv) const {
    const int w = b - P.fluid;
    const Solid& s = solids_[P.solid[w]];
    if constexpr (std::is_same_v<Wall, MorrisWall>) {
      double da, db;
      s.morris_distances(box_, P.x[a], P.y[a], dx, dy, da, db);
      da = std::max(da, 1e-3 * prm_.h);  // a particle on the wall: beta -> cap
      const double beta = std::min(prm_.beta_max, 1.0 + std::max(db, 0.0) / da);
      du = beta * (P.u[a] - s.vx);
      dv = beta * (P.v[a] - s.vy);
    } else {
      (void)dx;
      (void)dy;
      du = P.u[a] - P.wall_u[w];
      dv = P.v[a] - P.wall_v[w];
    }
  }

  void accelerate(Particles& P, const NeighborGrid& grid) const {
    const int nf = P.fluid;
    const bool continuity = prm_.density == DensityMethod::Continuity;
#pragma omp parallel for schedule(static)
    for (int a = 0; a < nf; ++a) {
      const double rhoa = P.rho[a], pa = P.p[a], ua = P.u[a], va = P.v[a];
      double ax = 0, ay = 0, drho = 0, bx = 0, by = 0, wx = 0, wy = 0;
      grid.for_each_neighbor(a, P.x, P.y, [&](int b, double dx, double dy, double r2) {
        const double r = std::sqrt(r2);
        const double dw = k_.dw(r);
        const double gx = dx / r * dw, gy = dy / r * dw;  // grad_a W_ab
        const double mb = P.m[b], rhob = P.rho[b];
        const double s = PressureGradient::coefficient(pa, rhoa, P.p[b], rhob, mb);
        const double visc = morris_viscous_coefficient(mb, rhoa, rhob, prm_.nu, r2, dw, eps_h2_);
        if (b < nf) {
          ax += -s * gx + visc * (ua - P.u[b]);
          ay += -s * gy + visc * (va - P.v[b]);
        } else {
          double du, dv;
          wall_velocity_difference(P, a, b, dx, dy, du, dv);
          const double fx = -s * gx + visc * du, fy = -s * gy + visc * dv;
          ax += fx;
          ay += fy;
          wx += fx;  // kept apart for the drag on the solid
          wy += fy;
        }
        if (continuity) drho += mb * ((ua - P.u[b]) * gx + (va - P.v[b]) * gy);
        bx += mb / rhob * gx;
        by += mb / rhob * gy;
      });
      P.ax[a] = ax + prm_.gx;
      P.ay[a] = ay + prm_.gy;
      P.drho[a] = drho;
      P.residual[a] = prm_.h * std::sqrt(bx * bx + by * by);
      P.wall_ax[a] = wx;
      P.wall_ay[a] = wy;
    }
    const int n = P.size();
    for (int b = nf; b < n; ++b) {
      P.ax[b] = P.ay[b] = P.drho[b] = P.residual[b] = 0.0;
    }
  }

  Kernel k_;
  ForceParams prm_;
  Box box_;
  std::vector<Solid> solids_;
  double eps_h2_;
};

// Turns run-time choices into types, one level at a time.
template <class F>
auto with_kernel(KernelKind kind, F&& f) {
  switch (kind) {
    case KernelKind::WendlandC2: return f(WendlandC2(1.0));
    case KernelKind::Quintic: break;
  }
  return f(QuinticSpline(1.0));
}

template <class F>
auto with_pressure_gradient(PressureGradientKind kind, F&& f) {
  switch (kind) {
    case PressureGradientKind::Symmetric: return f(SymmetricPressureGradient{});
    case PressureGradientKind::Difference: return f(DifferencePressureGradient{});
    case PressureGradientKind::Asymmetric: break;
  }
  return f(AsymmetricPressureGradient{});
}

template <class F>
auto with_wall(WallKind kind, F&& f) {
  switch (kind) {
    case WallKind::Morris: return f(MorrisWall{});
    case WallKind::Adami: break;
  }
  return f(AdamiWall{});
}

}  // namespace

std::unique_ptr<ForceEvaluator> make_force_evaluator(const SphConfig& sph, const ForceParams& params,
                                                     const Box& box, std::vector<Solid> solids) {
  return with_kernel(sph.kernel, [&](auto kernel) {
    return with_pressure_gradient(sph.pressure_gradient, [&](auto pg) {
      return with_wall(sph.wall, [&](auto wall) -> std::unique_ptr<ForceEvaluator> {
        using Loop = PairLoop<decltype(kernel), decltype(pg), decltype(wall)>;
        return std::make_unique<Loop>(params, box, solids);
      });
    });
  });
}

double kernel_support_factor(KernelKind kind) {
  return kind == KernelKind::WendlandC2 ? WendlandC2::kSupportFactor : QuinticSpline::kSupportFactor;
}

}  // namespace sph
