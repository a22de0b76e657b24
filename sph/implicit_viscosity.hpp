// The implicit viscous step (`time.viscous: implicit`, docs/physics.md sec. 22,
// eqs. (61)-(66) and (85)-(88)): a backward-Euler step of the Morris, Fox &
// Zhu viscous term (19), solved matrix-free by Jacobi-preconditioned
// conjugate gradients (BiCGSTAB with the quadratic wall, below) over the
// neighbour lists, as in Weiler, Koschier, Brand & Bender (2018),
// "A physically consistent implicit viscosity solver for SPH fluids",
// Computer Graphics Forum 37(2) 145-155 (docs/references.md [WKBB18]), who
// solve their own SPH Laplacian the same way; here the operator is (19), so
// the implicit and explicit runs share their steady state.
//
// Operator splitting, once a step (Lie): the integrator advances the state
// by dt with every force but viscosity, leaving v*; then, at the step's final
// positions, with theta = time.viscous_theta (1: backward Euler, the
// default; 0.5: Crank-Nicolson),
//   m_a v_a^{n+1} - dt m_a VI_a(theta v^{n+1} + (1 - theta) v^n) = m_a v*_a   (62)
// with the mass-weighted pairwise form of (19) for fluid a,
//   m_a VI_a = sum_b k_ab (v_a - v_b) + sum_B k_aB (g_aB v_a - w_aB),
//   k_ab = m_a m_b nu (1/rho_a + 1/rho_b) (r_ab . grad_a W_ab) / (r^2 + eta h^2)   (63)
// (b fluid, B boundary neighbours). k_ab = k_ba <= 0, so the matrix
//   (A x)_a = (m_a - dt sum_b k_ab - dt sum_B k_aB g_aB) x_a + dt sum_b k_ab x_b   (64)
// (every k times theta) is symmetric positive definite, and CG applies to u
// and v stacked, stopped at
//   |b - A x| <= tol |b|,   b_a = m_a v*_a - dt sum_B k_aB w_aB + (explicit share)   (65)
// (tol = time.viscous_tolerance; the explicit share (1 - theta) of (62) at
// v^n is in docs/physics.md eq. (64)). The new velocity is then the pairwise
// update at y = theta x + (1 - theta) v^n,
//   v_a^{n+1} = v*_a + (dt / m_a) [sum_b k_ab (y_a - y_b) + sum_B k_aB (g_aB y_a - w_aB)]   (66)
// which differs from x by (b - A x)_a / m_a and in which each fluid pair's
// terms cancel exactly: fluid-fluid pairs keep the linear momentum to
// round-off whatever the CG tolerance.
//
// The step's viscous acceleration (v^{n+1} - v*) / dt is added to P.ax,
// P.ay: the midpoint rule's next predictor, which reads them, then moves the
// particles with the half-step velocity viscosity included (lagged by a
// step), not with v^n + (dt/2) a_inviscid, which is off by (dt/2) times the
// viscous acceleration and shifted the Re = 0.03 lattice's steady flux by
// 1.4 % at the acoustic dt. The corrector takes fresh inviscid rates. (The
// leapfrog's second drift still takes the inviscid kick's velocity: first
// order there.)
//
// Why once a step, after the integrator: at a steady state v^{n+1} = v^n (66)
// gives a_inviscid + VI(v) = 0, the explicit scheme's steady state, whatever
// dt, with one solve a step for either integrator (per force evaluation would
// take two for the midpoint rule for the same fixed point). The transient is
// first order in dt.
//
// Walls (the wall treatment's implicit_split hook, sph/walls/wall.hpp): the
// velocity a fluid particle sees of boundary particle B is g_aB v_a - w_aB;
// the g_aB v_a part is implicit (on the diagonal, so the matrix stays
// symmetric) and w_aB goes to the right-hand side. Morris walls: g = beta of
// (23), w = beta v_wall, both exact for walls at constant velocity. Adami
// walls: g = 1 and w = the mirrored velocity (24) of the state at the start
// of the step (lag_walls(), before the integrator), lagged: it averages
// other fluid particles' velocities, and taking it implicitly would make the
// matrix unsymmetric. At a steady state v^n = v^{n+1} and the lag vanishes
// (the mirror of the integrator's last evaluation would not do: it sees v*,
// which differs from the steady v by dt times the inviscid acceleration,
// and shifts the steady profile).
//
// Quadratic walls (sph.wall: adami_quadratic, docs/physics.md eqs.
// (85)-(88)): their boundary velocity is a least-squares fit, linear in the
// fluid velocities, v_B = base_B + sum_f c_Bf v_f (85). Lagged a step like
// Adami's it did not settle (Poiseuille Linf 93 % at 50 across): the fit
// continues the first rows' velocities to boundary rows up to 3.5 dx deep,
// so a boundary row's weights sum to -1.34 down to -15.0 on the channels'
// lattice (Adami's mirror: exactly -1), and with dt >> h^2 / nu the lagged
// step is a block-Jacobi sweep whose fluid -> wall -> fluid gain can then
// exceed one (the 93 %). So the fit enters the operator:
//   (A x)_a = (64)_a + theta dt sum_B k_aB sum_f c_Bf x_f                    (86)
// with g = 1 and w_aB = theta base_B + (1 - theta) v_B(v^n) on the right
// (87). (86) is not symmetric (c_Bf != c_Ba k_fB / k_aB), so conjugate
// gradients do not apply; it is solved by Jacobi-preconditioned BiCGSTAB
// (van der Vorst 1992, docs/references.md [V92]), two applications of (86)
// an iteration, each a pass over the boundary rows (the fit of the iterate,
// sum_f c_Bf x_f, from stored c_Bf) and one over the fluid rows. An outer
// fixed-point iteration (fit, CG solve, fit again) would be the lagged
// sweep repeated within the step, with the same gain. The
// Adami and Morris walls keep conjugate gradients, unchanged. At a steady
// state (66) gives a_inviscid + VI(v) = 0 with the fit of v itself: the
// explicit scheme's steady state (the fit's weights reproduce (72)-(74) to
// round-off).
//
// The geometry (r, rho) is that of the last evaluation:
// the step's final state for the midpoint rule, the half step for the
// leapfrog (positions are the final ones).
//
// Cost: one pass computes k_ab dt for every fluid-fluid list entry (stored,
// reused by every CG iteration) and the wall parts; each iteration is one
// gather pass over the fluid part of the rows plus two vector updates (with
// the quadratic wall: the fit's weights c_Bf stored in the boundary rows'
// slots, and two applications of (86) a BiCGSTAB iteration). Rows
// are gathers (each particle writes only its own slots), OpenMP over fixed
// blocks of particles whose partial dot products are summed in block order:
// bit-identical on any thread count. No allocation once sized.
#pragma once

#include "sph/neighbor_grid.hpp"
#include "sph/particles.hpp"
#include "sph/simd.hpp"
#include "sph/viscosity.hpp"
#include "sph/walls/wall.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph {

template <class Kernel, class Wall>
class ImplicitViscosity {
 public:
  // The wall velocities w the next solve lags (Wall::mirrored_velocity),
  // from the state at the start of a step.
  void lag_walls(const WallContext<Kernel>& ctx, const Particles& P, const NeighborGrid& grid) {
    const int n = P.size();
    for (Eigen::ArrayXd* a : {&lag_u_, &lag_v_})
      if (a->size() != n) a->setZero(n);
    un_ = P.u;  // v^n for the explicit share of the theta scheme; no allocation once sized
    vn_ = P.v;
    if constexpr (!kFit) {
#pragma omp parallel for schedule(static)
      for (int w = P.fluid; w < n; ++w) Wall::mirrored_velocity(ctx, P, grid, w, lag_u_[w], lag_v_[w]);
    } else {
      (void)ctx;  // the fit is taken inside the operator: nothing to lag
      (void)grid;
    }
  }

  // Replaces the fluid velocities v* in P by v^{n+1} of (66), adds the
  // viscous wall force per unit mass of (66) to P.wall_ax, P.wall_ay (the
  // drag on the solids) and the viscous acceleration (v^{n+1} - v*) / dt
  // to P.ax, P.ay. inv_rho: the last evaluation's 1/rho of every
  // particle. Call lag_walls() first (at the step's start).
  ViscousSolve solve(const WallContext<Kernel>& ctx, Particles& P, const NeighborGrid& grid,
                     const double* inv_rho, double dt, double theta, double tolerance, int max_iterations) {
    const int nf = P.fluid;
    size(P, grid);
    assemble(ctx, P, grid, inv_rho, dt, theta);
    if constexpr (kFit) {
      const ViscousSolve out = bicgstab(grid, nf, P.size(), tolerance, max_iterations);
      ghosts(grid, nf, P.size(), xu_.data(), xv_.data());  // the fit of the solution, for (66)
      finish(P, grid, dt);
      return out;
    }
    // Conjugate gradients (the symmetric walls).
    const int blocks = block_count(nf);
    // r = b - A x0 with x0 of assemble(), p = z = r / diag.
#pragma omp parallel for schedule(static)
    for (int k = 0; k < blocks; ++k) {
      double rz = 0, rr = 0, bb = 0;
      for (int a = k * kBlock, end = std::min(nf, a + kBlock); a < end; ++a) {
        double au, av;
        apply(grid, a, xu_.data(), xv_.data(), au, av);
        ru_[a] = bu_[a] - au;
        rv_[a] = bv_[a] - av;
        pu_[a] = jacobi_[a] * ru_[a];
        pv_[a] = jacobi_[a] * rv_[a];
        rz += ru_[a] * pu_[a] + rv_[a] * pv_[a];
        rr += ru_[a] * ru_[a] + rv_[a] * rv_[a];
        bb += bu_[a] * bu_[a] + bv_[a] * bv_[a];
      }
      partial_[kSlots * k] = rz;
      partial_[kSlots * k + 1] = rr;
      partial_[kSlots * k + 2] = bb;
    }
    double rz = sum(blocks, 0), rr = sum(blocks, 1);
    const double bb = sum(blocks, 2), target = tolerance * tolerance * bb;
    ViscousSolve out;
    while (rr > target && out.iterations < max_iterations) {
      ++out.iterations;
#pragma omp parallel for schedule(static)
      for (int k = 0; k < blocks; ++k) {  // q = A p, p . q
        double pq = 0;
        for (int a = k * kBlock, end = std::min(nf, a + kBlock); a < end; ++a) {
          apply(grid, a, pu_.data(), pv_.data(), qu_[a], qv_[a]);
          pq += pu_[a] * qu_[a] + pv_[a] * qv_[a];
        }
        partial_[kSlots * k] = pq;
      }
      const double alpha = rz / sum(blocks, 0);
#pragma omp parallel for schedule(static)
      for (int k = 0; k < blocks; ++k) {  // x += alpha p, r -= alpha q
        double rz_k = 0, rr_k = 0;
        for (int a = k * kBlock, end = std::min(nf, a + kBlock); a < end; ++a) {
          xu_[a] += alpha * pu_[a];
          xv_[a] += alpha * pv_[a];
          ru_[a] -= alpha * qu_[a];
          rv_[a] -= alpha * qv_[a];
          rz_k += jacobi_[a] * (ru_[a] * ru_[a] + rv_[a] * rv_[a]);
          rr_k += ru_[a] * ru_[a] + rv_[a] * rv_[a];
        }
        partial_[kSlots * k] = rz_k;
        partial_[kSlots * k + 1] = rr_k;
      }
      const double rz_next = sum(blocks, 0);
      rr = sum(blocks, 1);
      if (rr <= target) break;
      const double beta = rz_next / rz;
      rz = rz_next;
#pragma omp parallel for schedule(static)
      for (int a = 0; a < nf; ++a) {  // p = z + beta p
        pu_[a] = jacobi_[a] * ru_[a] + beta * pu_[a];
        pv_[a] = jacobi_[a] * rv_[a] + beta * pv_[a];
      }
    }
    out.residual = bb > 0 ? std::sqrt(rr / bb) : 0.0;
    out.converged = rr <= target;
    finish(P, grid, dt);
    return out;
  }

 private:
  static constexpr int kSlots = 3;     // dot products a block
  static constexpr int kBlock = 256;  // particles a block: the unit of the fixed-order sums
  static constexpr bool kFit = ImplicitFit<Wall>::value;  // the wall's fit inside the operator
  static int block_count(int nf) { return (nf + kBlock - 1) / kBlock; }

  void size(const Particles& P, const NeighborGrid& grid) {
    const int n = P.size();
    for (Eigen::ArrayXd* a : {&xu_, &xv_, &ru_, &rv_, &pu_, &pv_, &qu_, &qv_, &bu_, &bv_, &diag_, &jacobi_,
                              &wall_gain_, &wall_u_, &wall_v_, &lag_u_, &lag_v_, &un_, &vn_, &explicit_u_,
                              &explicit_v_})
      if (a->size() != n) a->setZero(n);  // boundary slots stay zero: rows read them past their end
    if constexpr (kFit)
      for (Eigen::ArrayXd* a : {&hu_, &hv_, &su_, &sv_, &tu_, &tv_, &zu_, &zv_, &gu_, &gv_, &base_u_, &base_v_})
        if (a->size() != n) a->setZero(n);
    const size_t entries = grid.entry_span() + NeighborGrid::kOverrun;
    if (coef_.capacity() < entries) coef_.reserve(entries + entries / 4);  // lists grow a little at rebuilds
    coef_.resize(std::max(coef_.size(), entries));
    partial_.resize(kSlots * static_cast<size_t>(block_count(P.fluid)));
  }

  // theta dt k_ab of every fluid-fluid entry (63), the wall parts, the
  // diagonal of (64), b of (65) with the explicit share (1 - theta) of the
  // theta scheme at v^n, and the first guess x = v* + dt a_visc, a_visc the
  // last step's viscous acceleration (P.visc_ax; zero at the first step).
  void assemble(const WallContext<Kernel>& ctx, const Particles& P, const NeighborGrid& grid,
                const double* inv_rho, double dt, double theta) {
    const double *un = un_.data(), *vn = vn_.data();
    const double *lag_u = lag_u_.data(), *lag_v = lag_v_.data();
    const int nf = P.fluid;
    const double *x = P.x.data(), *y = P.y.data(), *m = P.m.data();
    const double nu = ctx.params.nu, eps_h2 = ctx.params.viscosity_eta * ctx.params.h * ctx.params.h;
    const double r2_floor = 1e-12 * ctx.params.h * ctx.params.h;  // as in the pair loop
    const int* base = grid.first_slot();
    if constexpr (kFit) {
      // The fit's weights c_wf into w's row slots, its base, and the fit of
      // v^n (gu_, gv_) for the explicit share (87).
#pragma omp parallel for schedule(static)
      for (int w = nf; w < P.size(); ++w)
        Wall::fit_weights(ctx, P, grid, w, coef_.data() + (grid.row(w).begin - base), base_u_[w], base_v_[w]);
      ghosts(grid, nf, P.size(), un, vn);
    }
    // dt k_ab of a and neighbours given by their x, y, m, 1/rho: T = double
    // for one, simd::Vec for a block of them. Equal for (a, b) and (b, a) to
    // the last bit: every factor is, computed alike.
    auto coefficient = [&](int a, auto xb, auto yb, auto mb, auto ib, auto& dx, auto& dy) {
      using T = decltype(xb);
      using std::max;
      using std::sqrt;
      dx = x[a] - xb;
      dy = y[a] - yb;
      ctx.image.apply(dx, dy);
      const T r2 = max(dx * dx + dy * dy, T(r2_floor)), r = sqrt(r2);
      return dt * morris_viscous_coefficient(T(m[a]) * mb, inv_rho[a], ib, nu,
                                             r * ctx.kernel.dw(r) * (T(1.0) / (r2 + eps_h2)));
    };
#pragma omp parallel for schedule(static)
    for (int a = 0; a < nf; ++a) {
      using simd::Vec;
      const NeighborGrid::Row row = grid.row(a);
      double gain = 0, wu = 0, wv = 0, dx, dy;
      // Fluid neighbours four at a time (the pair loops' blocks, masked past the part).
      const int count = static_cast<int>(row.fluid_end - row.begin);
      double* e_row = coef_.data() + (row.begin - base);
      Vec sum = 0.0, su = 0.0, sv = 0.0;
      for (int k = 0; k < count; k += simd::kLanes) {
        const int* idx = row.begin + k;
        Vec bdx, bdy;
        Vec kk = coefficient(a, simd::gather(x, idx), simd::gather(y, idx), simd::gather(m, idx),
                             simd::gather(inv_rho, idx), bdx, bdy);
        simd::zero_past(kk, count - k);
        const Vec e = theta * kk, e_explicit = (1.0 - theta) * kk;
        simd::store_valid(e, e_row + k, count - k);
        sum += e;
        su += e_explicit * (un[a] - simd::gather(un, idx));  // antisymmetric pair by pair, as (66)
        sv += e_explicit * (vn[a] - simd::gather(vn, idx));
      }
      const double fluid_sum = simd::reduce(sum), eu = simd::reduce(su), ev = simd::reduce(sv);
      for (const int* j = row.fluid_end; j != row.end; ++j) {
        const double k = coefficient(a, x[*j], y[*j], m[*j], inv_rho[*j], dx, dy);
        if constexpr (kFit) {  // g = 1, w = theta base + (1 - theta) v_B(v^n); theta dt k_aB by entry
          const int b = *j;
          coef_[j - base] = theta * k;
          gain += k;
          wu += k * (theta * base_u_[b] + (1.0 - theta) * (base_u_[b] + gu_[b]));
          wv += k * (theta * base_v_[b] + (1.0 - theta) * (base_v_[b] + gv_[b]));
        } else {
          double g, cu, cv;
          Wall::implicit_split(ctx, P, a, *j, dx, dy, lag_u, lag_v, g, cu, cv);
          gain += k * g;
          wu += k * cu;
          wv += k * cv;
        }
      }
      wall_gain_[a] = theta * gain;  // theta dt sum_B k_aB g_aB
      wall_u_[a] = wu - (1.0 - theta) * gain * un[a];  // dt sum_B k_aB w_aB less the explicit share
      wall_v_[a] = wv - (1.0 - theta) * gain * vn[a];
      explicit_u_[a] = eu;
      explicit_v_[a] = ev;
      diag_[a] = m[a] - fluid_sum - wall_gain_[a];
      jacobi_[a] = 1.0 / diag_[a];
      bu_[a] = m[a] * P.u[a] + eu - wall_u_[a];
      bv_[a] = m[a] * P.v[a] + ev - wall_v_[a];
      xu_[a] = P.u[a] + dt * P.visc_ax[a];  // first guess: the last step's viscous increment at this dt
      xv_[a] = P.v[a] + dt * P.visc_ay[a];
    }
  }

  // (A s)_a of (64) for both components: diag_a s_a + sum_b dt k_ab s_b.
  void apply(const NeighborGrid& grid, int a, const double* su, const double* sv, double& au,
             double& av) const {
    using simd::Vec;
    const NeighborGrid::Row row = grid.row(a);
    const int* base = grid.first_slot();
    const int count = static_cast<int>(row.fluid_end - row.begin);
    const double* e = coef_.data() + (row.begin - base);
    Vec acc_u = 0.0, acc_v = 0.0;
    for (int k = 0; k < count; k += simd::kLanes) {
      Vec ek(e + k, simd::stdx::element_aligned);
      simd::zero_past(ek, count - k);
      acc_u += ek * simd::gather(su, row.begin + k);
      acc_v += ek * simd::gather(sv, row.begin + k);
    }
    au = diag_[a] * su[a] + simd::reduce(acc_u);
    av = diag_[a] * sv[a] + simd::reduce(acc_v);
  }

  // (66): the pairwise update at the solution; its wall part as a force
  // per unit mass for the drag, and the whole as an acceleration added to
  // P.ax, P.ay (see the header).
  void finish(Particles& P, const NeighborGrid& grid, double dt) {
    const int nf = P.fluid;
    const int* base = grid.first_slot();
    const double inv_dt = 1.0 / dt;
#pragma omp parallel for schedule(static)
    for (int a = 0; a < nf; ++a) {
      const NeighborGrid::Row row = grid.row(a);
      const double xa = xu_[a], ya = xv_[a];
      double fu = 0, fv = 0;
      for (const int* j = row.begin; j != row.fluid_end; ++j) {
        const double e = coef_[j - base];
        fu += e * (xa - xu_[*j]);
        fv += e * (ya - xv_[*j]);
      }
      double wall_u = wall_gain_[a] * xa - wall_u_[a], wall_v = wall_gain_[a] * ya - wall_v_[a];
      if constexpr (kFit) {  // less theta dt sum_B k_aB (fit of x)_B, from ghosts() of the solution
        double cu, cv;
        coupling(grid, a, cu, cv);
        wall_u -= cu;
        wall_v -= cv;
      }
      const double inv_m = 1.0 / P.m[a];
      const double du = inv_m * (fu + explicit_u_[a] + wall_u), dv = inv_m * (fv + explicit_v_[a] + wall_v);
      P.u[a] += du;
      P.v[a] += dv;
      P.visc_ax[a] = inv_dt * du;  // the step's viscous acceleration: the next first guess
      P.visc_ay[a] = inv_dt * dv;
      P.ax[a] += P.visc_ax[a];  // and the next predictor's
      P.ay[a] += P.visc_ay[a];
      P.wall_ax[a] += inv_m * inv_dt * wall_u;
      P.wall_ay[a] += inv_m * inv_dt * wall_v;
    }
  }

  double sum(int blocks, int which) const {
    double s = 0;
    for (int k = 0; k < blocks; ++k) s += partial_[kSlots * k + which];
    return s;
  }

  // (kFit) The fit's linear part sum_f c_wf s_f of every boundary particle w
  // into gu_, gv_ (85); each w's own slots, in its row's order.
  void ghosts(const NeighborGrid& grid, int nf, int n, const double* su, const double* sv) {
    const int* base = grid.first_slot();
#pragma omp parallel for schedule(static)
    for (int w = nf; w < n; ++w) {
      const NeighborGrid::Row row = grid.row(w);
      const double* c = coef_.data() + (row.begin - base);
      double gu = 0, gv = 0;
      for (const int* j = row.begin; j != row.end; ++j, ++c) {
        gu += *c * su[*j];
        gv += *c * sv[*j];
      }
      gu_[w] = gu;
      gv_[w] = gv;
    }
  }

  // (kFit) theta dt sum_B k_aB (gu_, gv_)_B: the boundary columns of (86).
  void coupling(const NeighborGrid& grid, int a, double& cu, double& cv) const {
    const NeighborGrid::Row row = grid.row(a);
    const double* e = coef_.data() + (row.fluid_end - grid.first_slot());
    cu = 0;
    cv = 0;
    for (const int* j = row.fluid_end; j != row.end; ++j, ++e) {
      cu += *e * gu_[*j];
      cv += *e * gv_[*j];
    }
  }

  // (kFit) (A s)_a of (86) into (au, av) for every fluid a, with the dot
  // products (r0 . As, As . As, As . t) of each block in partial_: the ghost
  // pass, then the fluid rows. t may be null (then only r0 . As).
  void apply_fit(const NeighborGrid& grid, int nf, int n, const double* su, const double* sv, double* au,
                 double* av, const double* tu, const double* tv) {
    ghosts(grid, nf, n, su, sv);
    const int blocks = block_count(nf);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < blocks; ++k) {
      double r0q = 0, qq = 0, qt = 0;
      for (int a = k * kBlock, end = std::min(nf, a + kBlock); a < end; ++a) {
        double cu, cv;
        apply(grid, a, su, sv, au[a], av[a]);
        coupling(grid, a, cu, cv);
        au[a] += cu;
        av[a] += cv;
        r0q += hu_[a] * au[a] + hv_[a] * av[a];
        qq += au[a] * au[a] + av[a] * av[a];
        if (tu) qt += au[a] * tu[a] + av[a] * tv[a];
      }
      partial_[kSlots * k] = r0q;
      partial_[kSlots * k + 1] = qq;
      partial_[kSlots * k + 2] = qt;
    }
  }

  // (kFit) Jacobi-preconditioned BiCGSTAB (van der Vorst 1992, eq. (88)) on
  // (86) from the first guess of assemble(), to the bound (65); u and v stacked. Arrays: r (ru_),
  // the shadow residual r0 (hu_), p (pu_), v = A K^-1 p (qu_), s (su_),
  // t = A K^-1 s (tu_), K^-1 p and K^-1 s (zu_).
  ViscousSolve bicgstab(const NeighborGrid& grid, int nf, int n, double tolerance, int max_iterations) {
    const int blocks = block_count(nf);
    ghosts(grid, nf, n, xu_.data(), xv_.data());
#pragma omp parallel for schedule(static)
    for (int k = 0; k < blocks; ++k) {  // r = r0 = p = b - A x
      double rr = 0, bb = 0;
      for (int a = k * kBlock, end = std::min(nf, a + kBlock); a < end; ++a) {
        double au, av, cu, cv;
        apply(grid, a, xu_.data(), xv_.data(), au, av);
        coupling(grid, a, cu, cv);
        ru_[a] = hu_[a] = pu_[a] = bu_[a] - au - cu;
        rv_[a] = hv_[a] = pv_[a] = bv_[a] - av - cv;
        rr += ru_[a] * ru_[a] + rv_[a] * rv_[a];
        bb += bu_[a] * bu_[a] + bv_[a] * bv_[a];
      }
      partial_[kSlots * k] = rr;
      partial_[kSlots * k + 1] = bb;
    }
    double rr = sum(blocks, 0), rho = rr;
    const double bb = sum(blocks, 1), target = tolerance * tolerance * bb;
    ViscousSolve out;
    while (rr > target && out.iterations < max_iterations && rho != 0) {
      ++out.iterations;
#pragma omp parallel for schedule(static)
      for (int a = 0; a < nf; ++a) {
        zu_[a] = jacobi_[a] * pu_[a];
        zv_[a] = jacobi_[a] * pv_[a];
      }
      apply_fit(grid, nf, n, zu_.data(), zv_.data(), qu_.data(), qv_.data(), nullptr, nullptr);
      const double r0v = sum(blocks, 0);
      if (r0v == 0) break;
      const double alpha = rho / r0v;
#pragma omp parallel for schedule(static)
      for (int a = 0; a < nf; ++a) {  // x += alpha K^-1 p, s = r - alpha v, K^-1 s
        xu_[a] += alpha * zu_[a];
        xv_[a] += alpha * zv_[a];
        su_[a] = ru_[a] - alpha * qu_[a];
        sv_[a] = rv_[a] - alpha * qv_[a];
        zu_[a] = jacobi_[a] * su_[a];
        zv_[a] = jacobi_[a] * sv_[a];
      }
      apply_fit(grid, nf, n, zu_.data(), zv_.data(), tu_.data(), tv_.data(), su_.data(), sv_.data());
      const double tt = sum(blocks, 1), ts = sum(blocks, 2);
      const double omega = tt > 0 ? ts / tt : 0.0;
#pragma omp parallel for schedule(static)
      for (int k = 0; k < blocks; ++k) {  // x += omega K^-1 s, r = s - omega t
        double rr_k = 0, r0r = 0;
        for (int a = k * kBlock, end = std::min(nf, a + kBlock); a < end; ++a) {
          xu_[a] += omega * zu_[a];
          xv_[a] += omega * zv_[a];
          ru_[a] = su_[a] - omega * tu_[a];
          rv_[a] = sv_[a] - omega * tv_[a];
          rr_k += ru_[a] * ru_[a] + rv_[a] * rv_[a];
          r0r += hu_[a] * ru_[a] + hv_[a] * rv_[a];
        }
        partial_[kSlots * k] = rr_k;
        partial_[kSlots * k + 1] = r0r;
      }
      rr = sum(blocks, 0);
      const double rho_next = sum(blocks, 1);
      if (rr <= target || omega == 0) break;
      const double beta = (rho_next / rho) * (alpha / omega);
      rho = rho_next;
#pragma omp parallel for schedule(static)
      for (int a = 0; a < nf; ++a) {  // p = r + beta (p - omega v)
        pu_[a] = ru_[a] + beta * (pu_[a] - omega * qu_[a]);
        pv_[a] = rv_[a] + beta * (pv_[a] - omega * qv_[a]);
      }
    }
    out.residual = bb > 0 ? std::sqrt(rr / bb) : 0.0;
    out.converged = rr <= target;
    return out;
  }

  std::vector<double, AlignedAllocator<double>> coef_;  // dt k_ab by list entry (fluid-fluid entries)
  std::vector<double> partial_;                         // per-block dot products
  Eigen::ArrayXd xu_, xv_, ru_, rv_, pu_, pv_, qu_, qv_, bu_, bv_, diag_, jacobi_;
  Eigen::ArrayXd wall_gain_, wall_u_, wall_v_;  // dt sum_B k_aB g_aB, dt sum_B k_aB w_aB
  Eigen::ArrayXd lag_u_, lag_v_;                // lag_walls(): boundary particles' lagged velocity
  Eigen::ArrayXd un_, vn_;                      // lag_walls(): v^n
  Eigen::ArrayXd explicit_u_, explicit_v_;      // (1 - theta) dt sum_b k_ab (v^n_a - v^n_b)
  // kFit only: BiCGSTAB's shadow residual (h), s, t, K^-1 p or K^-1 s (z);
  // the fit's linear part of the last ghosts() (g) and its base (85).
  Eigen::ArrayXd hu_, hv_, su_, sv_, tu_, tv_, zu_, zv_, gu_, gv_, base_u_, base_v_;
};

}  // namespace sph
