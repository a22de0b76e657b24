# Error against the exact Poiseuille profile as the sound speed grows, for the
# three pressure-gradient formulations (Ma & Ge 2008: with p = c^2 rho the
# symmetric form carries c^2 times the zero-order residual B).
#   build/bin/sph_sweep sweeps/poiseuille_sound_speed.yaml --jobs 2
description: Poiseuille L2/Linf error vs c (multiples of Morris's rule), per formulation, density method and resolution
base: ../config/poiseuille.yaml
axes:
  geometry.particles_across: [20, 50]
  sph.density: [summation, continuity]
  sph.pressure_gradient: [symmetric, asymmetric, difference]
  sph.sound_speed_factor: [1, 2, 4, 8, 16, 32, 64]
