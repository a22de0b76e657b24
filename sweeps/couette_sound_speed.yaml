# Couette flow (Morris 1997 sec. 3.1: within 0.5 % at 50 across, about 2 %
# at 20) per formulation, at Morris's sound speed and at 16 times it.
#   build/bin/sph_sweep sweeps/couette_sound_speed.yaml --jobs 2
description: Couette L2/Linf error at c = 1x and 16x Morris's rule, per formulation and resolution
base: ../config/couette.yaml
axes:
  geometry.particles_across: [20, 50]
  sph.pressure_gradient: [symmetric, asymmetric, difference]
  sph.sound_speed_factor: [1, 16]
