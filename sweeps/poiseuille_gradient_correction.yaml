# The sweep of sweeps/poiseuille_sound_speed.yaml at 20 across with the
# shipped channel numerics (quadratic Adami wall, eta = 1e-6), with and
# without Bonet & Lok's gradient correction (docs/physics.md sec. 26): does
# the symmetric form's growth with c survive once the B term is corrected away?
#   build/bin/sph_sweep sweeps/poiseuille_gradient_correction.yaml --jobs 2
description: Poiseuille L2/Linf error vs c, per formulation, with and without the kernel gradient correction, 20 across
base: ../config/poiseuille.yaml
axes:
  geometry.particles_across: [20]
  sph.gradient_correction: [none, bonet_lok]
  sph.pressure_gradient: [symmetric, asymmetric, difference]
  sph.sound_speed_factor: [1, 2, 4, 8, 16, 32, 64]
