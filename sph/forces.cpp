#include "sph/forces.hpp"

#include "sph/gradient_correction.hpp"
#include "sph/implicit_viscosity.hpp"
#include "sph/kernel.hpp"
#include "sph/parallel.hpp"
#include "sph/pressure_gradient.hpp"
#include "sph/transport_velocity.hpp"
#include "sph/viscosity.hpp"
#include "sph/walls/adami_quadratic_wall.hpp"
#include "sph/walls/adami_wall.hpp"
#include "sph/walls/morris_wall.hpp"

#include <cmath>
#include <type_traits>

namespace sph {

namespace {

using simd::gather;
using simd::gather_fields;
using simd::kLanes;
using simd::reduce;
using simd::Vec;
using simd::zero_past;

// Each particle's fields the pair passes gather, packed in one 64-byte
// record (sph/simd.hpp, gather_fields): the pair-geometry pass reads x, y,
// m, the force pass m and the second half, the transport velocity's pass
// V^2 = (m / rho)^2. kQ holds the pressure's particle term q; with the
// transport velocity it holds m again, and the pressure rides in the stress
// record (T = A - p I below), so the force pass reads all it needs in two
// four-field groups.
enum Field : int { kX, kY, kM, kVol2, kU, kV, kInvRho, kQ, kRecord };
// With the transport velocity, the particle terms of T = A - p I (A the
// artificial stress; sph/transport_velocity.hpp): txx, txy, tyx, tyy, a
// 32-byte record. The pressure-gradient forms are linear in their particle
// terms, so one sum over T gives the pressure and div A terms together.
constexpr int kStressRecord = 4;
using PackedArray = std::vector<double, AlignedAllocator<double>>;

// Sums of one fluid particle's pair terms over a part of its row.
struct PairSums {
  double ax = 0, ay = 0;  // acceleration [m/s^2]
  double drho = 0;        // continuity density rate [kg/m^3/s]
  double bx = 0, by = 0;  // sum_b (m_b/rho_b) grad_a W_ab, for the residual [1/m]
};

template <class Kernel, class PressureGradient, class Wall, class Transport>
class PairLoop final : public ForceEvaluator {
 public:
  PairLoop(const ForceParams& params, const Box& box, std::vector<Solid> solids)
      : k_(params.h), prm_(params), box_(box), image_(box), solids_(std::move(solids)),
        eps_h2_(params.viscosity_eta * params.h * params.h) {}

  double support() const override { return k_.support; }
  double kernel(double r) const override { return k_.w(r); }
  void set_transport_step(double dt) override { tau_ = dt; }
  void set_residual(bool on) override { residual_ = on; }
  ViscousSolve viscous_step(Particles& P, NeighborGrid& grid, double dt, double theta, double tolerance,
                            int max_iterations) override {
    grid.update(P.x, P.y, P.fluid);
    return implicit_.solve(context(), P, grid, inv_rho_.data(), dt, theta, tolerance, max_iterations);
  }
  void lag_walls(const Particles& P, const NeighborGrid& grid) override { implicit_.lag_walls(context(), P, grid); }

  void evaluate(Particles& P, NeighborGrid& grid) override {
    grid.update(P.x, P.y, P.fluid);
    const int n = P.size();
    for (Eigen::ArrayXd* a : {&inv_rho_, &seen_u_, &seen_v_}) a->resize(n);  // no-op once sized
    pack_.resize(kRecord * n);  // no-op once sized
    // The records' first half now (the density pass reads it); the second
    // where the particle terms are set.
    for_blocks(n, [&](int lo, int hi) {
      for (int i = lo; i < hi; ++i) {
        double* r = &pack_[kRecord * i];
        r[kX] = P.x[i];
        r[kY] = P.y[i];
        r[kM] = P.m[i];
        r[kVol2] = 0.0;  // set with the particle terms
      }
    });
    const bool summation = prm_.density == DensityMethod::Summation;
    summation ? pair_geometry<true>(P, grid) : pair_geometry<false>(P, grid);
    for_blocks(P.fluid, [&](int lo, int hi) {
      for (int a = lo; a < hi; ++a) {
        P.p[a] = prm_.eos.pressure(P.rho[a]);
        set_particle_terms(P, a, P.u[a], P.v[a]);
      }
    });
    update_boundary(P, grid);
    if (prm_.gradient_correction) correction_.update(k_, image_, P, grid, inv_rho_.data(), w_.data(), gx_.data(), gy_.data());
    if constexpr (Transport::kOn) transport_terms(P, grid);
    with_flags(
        [&](auto visc, auto corr, auto cont, auto resid) {
          accelerate<decltype(visc)::value, decltype(corr)::value, decltype(cont)::value, decltype(resid)::value>(P, grid);
        },
        prm_.explicit_viscosity, prm_.gradient_correction, !summation, residual_);
  }

 private:
  // Calls f with a std::bool_constant of each flag: the run-time options
  // become template arguments once per evaluation.
  template <class F>
  static void with_flags(F&& f) { f(); }
  template <class F, class... Flags>
  static void with_flags(F&& f, bool first, Flags... rest) {
    auto next = [&](auto t) { with_flags([&](auto... ts) { f(t, ts...); }, rest...); };
    first ? next(std::true_type{}) : next(std::false_type{});
  }

  // One pass over the fluid rows (fluid and boundary entries) that gives
  // every entry its pair geometry, which the later passes of the evaluation
  // read instead of computing it again from the positions (the same list:
  // the grid changes only in update()): grad_a W_ab = (gx, gy), the viscous
  // term's q = r dW/dr / (r^2 + eta h^2) (explicit viscosity only) and, for
  // the gradient correction, W_ab. With kSummation also rho_a = sum_b m_b W_ab, self included.
  // r2 = max(d2, floor) keeps 1/r finite for the entries past a row's end,
  // which may be a itself (their terms are zeroed where they are read); for
  // the rows' own entries the floor (1e-6 h in r) is never reached.
  template <bool kSummation>
  void pair_geometry(Particles& P, const NeighborGrid& grid) {
    const size_t entries = grid.entry_span() + NeighborGrid::kOverrun;
    // q only for the explicit viscous term, W only for the correction.
    const bool keep_q = prm_.explicit_viscosity, keep_w = prm_.gradient_correction;
    for (PackedArray* v : {&gx_, &gy_, &q_, &w_}) {
      if ((v == &q_ && !keep_q) || (v == &w_ && !keep_w)) continue;
      if (entries > v->capacity()) v->reserve(entries * 9 / 8);  // headroom: no reallocation each rebuild
      v->resize(entries);
    }
    for_blocks(P.fluid, [&](int lo, int hi) { pair_geometry_rows<kSummation>(P, grid, lo, hi); });
  }

  // pair_geometry() of the fluid rows [lo, hi).
  template <bool kSummation>
  [[gnu::noinline]] void pair_geometry_rows(Particles& P, const NeighborGrid& grid, int lo, int hi) {
    const bool keep_q = prm_.explicit_viscosity, keep_w = prm_.gradient_correction;
    const int* first = grid.first_slot();  // entry e of the list is first[e]
    const Kernel kern = k_;  // a local copy, not reloaded after each store
    const double w0 = kern.w(0.0), eps_h2 = eps_h2_, w_scale = kern.w_scale(), dw_scale = kern.dw_scale();
    const double r2_floor = 1e-12 * prm_.h * prm_.h;
    const double *x = P.x.data(), *y = P.y.data(), *m = P.m.data(), *pack = pack_.data();
    double *gx = gx_.data(), *gy = gy_.data(), *q = q_.data(), *w_out = w_.data();
    // A particle at least the grid's pair reach from every periodic edge
    // has no listed neighbour across one, so its pairs skip the minimum
    // image, which would subtract an exact zero from each of them. Only a's
    // own position decides: one outside the box counts as near an edge.
    const double margin = grid.pair_reach();
    auto near_periodic_edge = [&](double xa, double ya) {
      return (box_.periodic_x && !(xa - box_.x0 >= margin && box_.x1 - xa >= margin)) ||
             (box_.periodic_y && !(ya - box_.y0 >= margin && box_.y1 - ya >= margin));
    };
    for (int a = lo; a < hi; ++a) {
      const NeighborGrid::Row row = grid.row(a);
      const int* nb = row.begin;
      const int count = static_cast<int>(row.end - row.begin);
      const double xa = x[a], ya = y[a];
      const bool image = near_periodic_edge(xa, ya);
      Vec rho = 0.0;
      // Full blocks store whole; the row's last, partial block masks its
      // stores (the entries past it are the next row's) and its density term.
      auto block = [&](int k, auto tail) {
        constexpr bool kTail = decltype(tail)::value;
        const int* idx = nb + k;
        const size_t e = static_cast<size_t>(idx - first);
        const int valid = count - k;
        auto store = [&](const Vec& v, double* p) {
          if constexpr (kTail) simd::store_valid(v, p, valid);
          else v.copy_to(p, simd::stdx::element_aligned);
        };
        [[maybe_unused]] const auto [xb, yb, mb, unset] = gather_fields<kRecord, kX>(pack, idx);
        Vec dx = xa - xb, dy = ya - yb;
        if (image) image_.apply(dx, dy);
        const Vec d2 = dx * dx + dy * dy, r2 = max(d2, Vec(r2_floor));
        const Vec r = sqrt(r2);  // W and dW/dr of the same r share their powers
        if (kSummation || keep_w) {
          const Vec w_shape = kern.w_shape(r);  // W / w_scale
          if (keep_w) store(w_scale * w_shape, w_out + e);
          if constexpr (kSummation) {
            Vec term = mb * w_shape;
            if constexpr (kTail) zero_past(term, valid);
            rho += term;
          }
        }
        // One division gives both 1/r and 1/(r^2 + eta h^2): with
        // g = (dW/dr) / (r (r^2 + eta h^2)), (dW/dr) / r = g (r^2 + eta h^2) and q = g r^2.
        const Vec t = r2 + eps_h2;
        const Vec inv = dw_scale / (r * t);  // of r alone: it runs beside the kernel's powers, not after them
        const Vec g = kern.dw_shape(r) * inv;
        const Vec f = g * t;  // grad_a W_ab = f (dx, dy)
        store(f * dx, gx + e);
        store(f * dy, gy + e);
        if (keep_q) store(g * r2, q + e);
      };
      int k = 0;
      for (; k + kLanes <= count; k += kLanes) block(k, std::false_type{});
      if (k < count) block(k, std::true_type{});
      if constexpr (kSummation) P.rho[a] = m[a] * w0 + w_scale * reduce(rho);
    }
  }

  // The stored pair geometry of entries [e, e + kLanes), zero past the
  // block's `valid` lanes (other rows' entries, or unset).
  SPH_INLINE static Vec stored(const PackedArray& v, size_t e, int valid) {
    Vec out(v.data() + e, simd::stdx::element_aligned);
    zero_past(out, valid);
    return out;
  }

  // Boundary pressure, density and seen velocity (the wall treatment's
  // update hook), then the boundary particles' pair-loop terms.
  void update_boundary(Particles& P, const NeighborGrid& grid) {
    const int nf = P.fluid, n = P.size();
    const WallContext<Kernel> ctx = context();
    for_blocks(n - nf, [&](int lo, int hi) {
      for (int w = nf + lo; w < nf + hi; ++w) {
        double seen_u, seen_v;
        Wall::update(ctx, P, grid, w, seen_u, seen_v);
        set_particle_terms(P, w, seen_u, seen_v);
      }
    });
  }

  // The transport velocity's offset v~ - v = (dt/2) a_b (P.tu, P.tv; zero
  // for boundary particles, which move with their wall) and the artificial
  // stress A = rho v (v~ - v) of every particle, with the pressure as
  // T = A - p I, as the formulation's per-particle terms, one per component
  // (sph/transport_velocity.hpp).
  // grad_a W_ab is the pair geometry's.
  void transport_terms(Particles& P, const NeighborGrid& grid) {
    const int nf = P.fluid, n = P.size();
    stress_.resize(kStressRecord * n);  // no-op once sized
    for_blocks(nf, [&](int lo, int hi) { background_push_rows(P, grid, lo, hi); });
    for (int b = nf; b < n; ++b) P.tu[b] = P.tv[b] = 0.0;
    for_blocks(n, [&](int lo, int hi) {
      for (int i = lo; i < hi; ++i) {
        const double ru = P.rho[i] * P.u[i], rv = P.rho[i] * P.v[i], ir = inv_rho_[i], mi = P.m[i], p = P.p[i];
        double* t = &stress_[kStressRecord * i];  // txx, txy, tyx, tyy of T = A - p I
        t[0] = PressureGradient::particle_term(ru * P.tu[i] - p, ir, mi);
        t[1] = PressureGradient::particle_term(ru * P.tv[i], ir, mi);
        t[2] = PressureGradient::particle_term(rv * P.tu[i], ir, mi);
        t[3] = PressureGradient::particle_term(rv * P.tv[i] - p, ir, mi);
      }
    });
  }

  // The transport velocity's v~ - v = (dt/2) a_b of the fluid rows [lo, hi).
  [[gnu::noinline]] void background_push_rows(Particles& P, const NeighborGrid& grid, int lo, int hi) const {
    const double *m = P.m.data(), *inv_rho = inv_rho_.data();
    const double* pack = pack_.data();
    const int* first = grid.first_slot();
    const double scale = -0.5 * tau_ * prm_.transport_pressure;  // (dt/2) (-p_b)
    for (int a = lo; a < hi; ++a) {
      const NeighborGrid::Row row = grid.row(a);
      const int* nb = row.begin;
      const int count = static_cast<int>(row.end - row.begin);  // fluid and boundary
      const size_t e0 = static_cast<size_t>(row.begin - first);
      const double inv_ma = 1.0 / m[a], va = m[a] * inv_rho[a], va2_over_ma = va * va * inv_ma;
      // Two pairs of sums taking alternate blocks: with one, each block's
      // adds wait on the previous block's, and the pass has little else to do.
      Vec sx0 = 0.0, sy0 = 0.0, sx1 = 0.0, sy1 = 0.0;
      auto block = [&](int k, Vec& sx, Vec& sy) {
        const int* idx = nb + k;
        const Vec vb2 = simd::gather_field<kRecord, kVol2>(pack, idx);
        const Vec c = Transport::background_coefficient(va2_over_ma, inv_ma, vb2);
        sx += c * stored(gx_, e0 + k, count - k);
        sy += c * stored(gy_, e0 + k, count - k);
      };
      int k = 0;
      for (; k + kLanes < count; k += 2 * kLanes) {
        block(k, sx0, sy0);
        block(k + kLanes, sx1, sy1);
      }
      if (k < count) block(k, sx0, sy0);
      P.tu[a] = scale * reduce(sx0 + sx1);
      P.tv[a] = scale * reduce(sy0 + sy1);
    }
  }

  WallContext<Kernel> context() const { return {k_, prm_, box_, image_, solids_}; }

  // Per-particle values the pair loop reads: 1/rho, the formulation's
  // pressure term, and the velocity the particle shows in the viscous term
  // (its own for fluid, the Adami ghost velocity for boundary particles);
  // the record's second half.
  void set_particle_terms(const Particles& P, int i, double seen_u, double seen_v) {
    inv_rho_[i] = 1.0 / P.rho[i];
    seen_u_[i] = seen_u;
    seen_v_[i] = seen_v;
    double* r = &pack_[kRecord * i];
    r[kU] = P.u[i];
    r[kV] = P.v[i];
    r[kInvRho] = inv_rho_[i];
    r[kQ] = Transport::kOn ? P.m[i] : PressureGradient::particle_term(P.p[i], inv_rho_[i], P.m[i]);
    const double vol = P.m[i] * inv_rho_[i];
    r[kVol2] = vol * vol;
  }

  // Sums the pair terms of fluid particle a over neighbours nb[0..count),
  // list entries e0... (their pair geometry: pair_geometry()).
  // rel(idx, valid, dx, dy, ub, vb, du, dv) gives, for the block of neighbours idx[0..
  // kLanes) of which the first `valid` belong to the row, the velocity
  // difference the viscous term uses; the continuity term always takes
  // v_a - v_b. Without kViscous the viscous term is left out (and rel unused).
  // dx, dy (r_a - r_b) are computed only with kOffsets (else zero): the wall
  // treatments' rel may take them, the fluid part's does not.
  // With kCorrected the pressure and div A terms take the corrected gradient
  // (83) of sph/gradient_correction.hpp; the self pair is added by accelerate.
  // With kContinuity the continuity rate too, with kResidual the residual sums (bx, by).
  template <bool kViscous, bool kCorrected, bool kContinuity, bool kResidual, bool kOffsets, class RelativeVelocity>
  PairSums sum_pairs(int a, const int* nb, int count, size_t e0, RelativeVelocity&& rel) const {
    const double* pack = pack_.data();
    const double* ra = pack + kRecord * a;
    const double xa = ra[kX], ya = ra[kY], ua = ra[kU], va = ra[kV], ia = ra[kInvRho], qa = ra[kQ];
    [[maybe_unused]] const double nu = prm_.nu;
    // The pressure-like terms (sx, sy) apart from the viscous ones (ax, ay):
    // the formulation's row factor multiplies their sums once.
    Vec ax = 0.0, ay = 0.0, sx = 0.0, sy = 0.0, drho = 0.0, bx = 0.0, by = 0.0;
    for (int k = 0; k < count; k += kLanes) {
      const int* idx = nb + k;
      const int valid = count - k;
      const size_t e = e0 + static_cast<size_t>(k);
      const auto [ub, vb, ib, qb] = gather_fields<kRecord, kU>(pack, idx);
      Vec mb;  // with the transport velocity in the q slot (Field)
      if constexpr (Transport::kOn) mb = qb;
      else mb = simd::gather_field<kRecord, kM>(pack, idx);
      Vec dx = 0.0, dy = 0.0;
      if constexpr (kOffsets) {
        [[maybe_unused]] const auto [xb, yb, m_unused, vol2] = gather_fields<kRecord, kX>(pack, idx);
        dx = xa - xb;
        dy = ya - yb;
        image_.apply(dx, dy);
      }
      // Entries past the row add exact zeros: through m_b, and through grad W
      // (stored(), zero there) in the pressure-like terms, some of which have no m_b.
      zero_past(mb, valid);
      const Vec gx = stored(gx_, e, valid), gy = stored(gy_, e, valid);
      Vec px = gx, py = gy;  // the gradient the pressure-like terms take
      if constexpr (kCorrected) {
        const KernelGradientCorrection& c = correction_;
        const Vec w = stored(w_, e, valid);  // zero past the row, like gx and gy: not every coefficient has m_b
        px = c.a00[a] * gx + c.a01[a] * gy + w * c.cx[a];
        py = c.a10[a] * gx + c.a11[a] * gy + w * c.cy[a];
      }
      using PG = PressureGradient;
      if constexpr (!Transport::kOn) {
        const Vec s = PG::pair_coefficient(qa, qb, ib, mb);
        sx -= s * px;
        sy -= s * py;
      }
      if constexpr (kViscous) {
        const Vec visc = morris_viscous_coefficient_over_nu(mb, ia, ib, Vec(q_.data() + e, simd::stdx::element_aligned));
        Vec du, dv;
        rel(idx, valid, dx, dy, ub, vb, du, dv);
        ax += visc * du;
        ay += visc * dv;
      }
      if constexpr (Transport::kOn) {
        // The pressure and div A in the formulation's shape: T = A - p I in
        // the place of -p I.
        const double* ta = &stress_[kStressRecord * a];
        const auto [txx, txy, tyx, tyy] = gather_fields<kStressRecord, 0>(stress_.data(), idx);
        sx += PG::pair_coefficient(ta[0], txx, ib, mb) * px + PG::pair_coefficient(ta[1], txy, ib, mb) * py;
        sy += PG::pair_coefficient(ta[2], tyx, ib, mb) * px + PG::pair_coefficient(ta[3], tyy, ib, mb) * py;
      }
      if constexpr (kContinuity) drho += mb * ((ua - ub) * gx + (va - vb) * gy);
      if constexpr (kResidual) {
        const Vec vol = mb * ib;
        bx += vol * gx;
        by += vol * gy;
      }
    }
    const double row = PressureGradient::row_factor(ia);
    return {nu * reduce(ax) + row * reduce(sx), nu * reduce(ay) + row * reduce(sy), reduce(drho), reduce(bx), reduce(by)};
  }

  // The self pair b = a of the corrected pressure and div A terms: grad^ W_aa
  // = W(0) c_a by (83) (the plain gradient of W_aa is zero).
  void add_corrected_self_pair(int a, double ma, double& ax, double& ay) const {
    using PG = PressureGradient;
    const double gx = k_.w(0.0) * correction_.cx[a], gy = k_.w(0.0) * correction_.cy[a];
    const double ia = inv_rho_[a], row = PG::row_factor(ia);
    double sx, sy;
    if constexpr (Transport::kOn) {
      const double* t = &stress_[kStressRecord * a];  // txx, txy, tyx, tyy of T = A - p I
      sx = PG::pair_coefficient(t[0], t[0], ia, ma) * gx + PG::pair_coefficient(t[1], t[1], ia, ma) * gy;
      sy = PG::pair_coefficient(t[2], t[2], ia, ma) * gx + PG::pair_coefficient(t[3], t[3], ia, ma) * gy;
    } else {
      const double qa = pack_[kRecord * a + kQ], s = PG::pair_coefficient(qa, qa, ia, ma);
      sx = -s * gx;
      sy = -s * gy;
    }
    ax += row * sx;
    ay += row * sy;
  }

  template <bool kViscous, bool kCorrected, bool kContinuity, bool kResidual>
  void accelerate(Particles& P, const NeighborGrid& grid) const {
    const int nf = P.fluid;
    for_blocks(nf, [&](int lo, int hi) { accelerate_rows<kViscous, kCorrected, kContinuity, kResidual>(P, grid, lo, hi); });
    const int n = P.size();
    for (int b = nf; b < n; ++b) {
      P.ax[b] = P.ay[b] = P.drho[b] = P.residual[b] = P.grad_cx[b] = P.grad_cy[b] = 0.0;
    }
  }

  // accelerate() of the fluid rows [lo, hi).
  template <bool kViscous, bool kCorrected, bool kContinuity, bool kResidual>
  [[gnu::noinline]] void accelerate_rows(Particles& P, const NeighborGrid& grid, int lo, int hi) const {
    const int* first = grid.first_slot();
    auto entry = [&](const int* part) { return static_cast<size_t>(part - first); };
    const double *seen_u = seen_u_.data(), *seen_v = seen_v_.data();
    const WallContext<Kernel> ctx = context();
    for (int a = lo; a < hi; ++a) {
      const NeighborGrid::Row row = grid.row(a);
      const double ua = P.u[a], va = P.v[a];
      PairSums fluid = sum_pairs<kViscous, kCorrected, kContinuity, kResidual, false>(
          a, row.begin, static_cast<int>(row.fluid_end - row.begin), entry(row.begin),
          [&](const int*, int, const Vec&, const Vec&, const Vec& ub, const Vec& vb, Vec& du, Vec& dv) {
            du = ua - ub;
            dv = va - vb;
          });
      const int walls = static_cast<int>(row.end - row.fluid_end);
      // Most rows have no wall entries: no call, whose reductions would cost
      // about a block's work.
      const PairSums wall = walls == 0 ? PairSums{} : sum_pairs<kViscous, kCorrected, kContinuity, kResidual, true>(
          a, row.fluid_end, walls, entry(row.fluid_end),
          [&](const int* idx, int valid, const Vec& dx, const Vec& dy, const Vec&, const Vec&, Vec& du, Vec& dv) {
            Wall::velocity_difference(ctx, P, a, seen_u, seen_v, idx, valid, dx, dy, du, dv);
          });
      if constexpr (kCorrected) add_corrected_self_pair(a, P.m[a], fluid.ax, fluid.ay);
      P.ax[a] = fluid.ax + wall.ax + prm_.gx;
      P.ay[a] = fluid.ay + wall.ay + prm_.gy;
      P.drho[a] = fluid.drho + wall.drho;  // zero without kContinuity
      if constexpr (kResidual) {
        const double bx = fluid.bx + wall.bx, by = fluid.by + wall.by;
        P.residual[a] = prm_.h * std::sqrt(bx * bx + by * by);
        P.grad_cx[a] = bx;
        P.grad_cy[a] = by;
      }
      P.wall_ax[a] = wall.ax;  // kept apart for the drag on the solid
      P.wall_ay[a] = wall.ay;
    }
  }

  Kernel k_;
  ForceParams prm_;
  Box box_;
  PeriodicImage image_;
  std::vector<Solid> solids_;
  double eps_h2_;
  double tau_ = 0.0;  // the step dt of the transport velocity [s]
  bool residual_ = true;  // set_residual()
  Eigen::ArrayXd inv_rho_, seen_u_, seen_v_;  // per-particle scratch, sized once
  PackedArray pack_;    // kRecord doubles a particle (Field), sized once
  PackedArray stress_;  // T = A - p I, kStressRecord terms a particle (transport velocity only)
  // Each list entry's pair geometry (entry e at [e]; pair_geometry()):
  // grad_a W_ab = (gx, gy), q = r dW/dr / (r^2 + eta h^2) (explicit viscosity
  // only), W_ab (gradient correction only).
  PackedArray gx_, gy_, q_, w_;
  KernelGradientCorrection correction_;           // sph.gradient_correction: bonet_lok only
  ImplicitViscosity<Kernel, Wall> implicit_;      // time.viscous: implicit only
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
    case WallKind::AdamiQuadratic: return f(AdamiQuadraticWall{});
    case WallKind::Adami: break;
  }
  return f(AdamiWall{});
}

template <class F>
auto with_transport(bool on, F&& f) {
  if (on) return f(TransportVelocity{});
  return f(NoTransportVelocity{});
}

}  // namespace

std::unique_ptr<ForceEvaluator> make_force_evaluator(const SphConfig& sph, const ForceParams& params,
                                                     const Box& box, std::vector<Solid> solids) {
  return with_kernel(sph.kernel, [&](auto kernel) {
    return with_pressure_gradient(sph.pressure_gradient, [&](auto pg) {
      return with_wall(sph.wall, [&](auto wall) {
        return with_transport(params.transport_velocity, [&](auto tv) -> std::unique_ptr<ForceEvaluator> {
          using Loop = PairLoop<decltype(kernel), decltype(pg), decltype(wall), decltype(tv)>;
          return std::make_unique<Loop>(params, box, solids);
        });
      });
    });
  });
}

}  // namespace sph
