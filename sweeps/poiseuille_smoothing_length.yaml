# Error against the exact Poiseuille profile as h/dx changes, at Morris's
# sound speed and at 16 times it, per formulation and resolution.
#   build/bin/sph_sweep sweeps/poiseuille_smoothing_length.yaml --jobs 2
description: Poiseuille L2/Linf error vs h/dx, per formulation, at c = 1x and 16x Morris's rule
base: ../config/poiseuille.yaml
axes:
  geometry.particles_across: [20, 50]
  sph.sound_speed_factor: [1, 16]
  sph.pressure_gradient: [symmetric, asymmetric, difference]
  sph.h_over_dx: [1.0, 1.2, 1.5, 2.0]
