# Lid-driven cavity at Re = 100 against Ghia, Ghia & Shin (1982): the largest
# centreline deviation as the sound speed and h/dx change, per formulation,
# at 50 x 50 (a point takes minutes; config/cavity.yaml's 100 x 100 is the
# validation resolution, docs/validation.md).
#   build/bin/sph_sweep sweeps/cavity_sound_speed.yaml --jobs 2
description: Cavity Re = 100, ghia_u_max_error / ghia_v_max_error vs c and h/dx, per formulation, 50 x 50
base: ../config/cavity.yaml
axes:
  geometry.particles_across: [50]
  sph.pressure_gradient: [symmetric, asymmetric, difference]
  sph.sound_speed_factor: [1, 2, 4]
  sph.h_over_dx: [1.25, 1.5]
