// Exact transient solutions of the channel cases, docs/physics.md eqs. (33)
// and (34) (Morris, Fox & Zhu 1997 secs. 3.1-3.2; docs/references.md), as
// Fourier series summed until the terms fall below round-off; at t <= 0
// the initial state itself (fluid at rest), where the series converges slowest.
#pragma once


namespace sph {

// Plane Poiseuille flow started from rest by body force F between plates
// at y = 0 and y = L:
//   u = F/(2 nu) y (L - y) - sum_{n>=0} 4 F L^2 / (nu pi^3 (2n+1)^3)
//         sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t / L^2)
double poiseuille_velocity(double y, double t, double F, double nu, double L);

// Couette flow started from rest by the upper plate moving at V0:
//   u = V0 y / L + sum_{n>=1} (2 V0 / (n pi)) (-1)^n sin(n pi y / L)
//         exp(-n^2 pi^2 nu t / L^2)
double couette_velocity(double y, double t, double V0, double nu, double L);

}  // namespace sph
