# Taylor-Green vortex at Re = 100: errors against h/dx, per formulation, on a
# perturbed lattice, at Morris's c.
#   build/bin/sph_sweep sweeps/taylor_green_smoothing_length.yaml --jobs 2
description: Taylor-Green Re = 100, decay_rate_error / l1_velocity vs h/dx, per formulation
base: ../config/taylor_green.yaml
axes:
  initial.perturbation: [0.1]
  sph.pressure_gradient: [symmetric, asymmetric, difference]
  sph.h_over_dx: [1.0, 1.25, 1.5, 2.0]
