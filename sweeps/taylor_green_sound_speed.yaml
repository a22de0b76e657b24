# Taylor-Green vortex at Re = 100 (docs/physics.md sec. 17): decay-rate and L1
# errors as the sound speed grows, per pressure-gradient form, on a perturbed
# lattice, with and without the transport velocity (the question of Ma & Ge 2008
# where only the formulation and the disorder act).
#   build/bin/sph_sweep sweeps/taylor_green_sound_speed.yaml --jobs 2
description: Taylor-Green Re = 100, decay_rate_error / l1_velocity vs c (multiples of Morris's rule), per formulation and regularisation
base: ../config/taylor_green.yaml
axes:
  initial.perturbation: [0.1]
  sph.regularisation: [none, transport_velocity]
  sph.pressure_gradient: [symmetric, asymmetric, difference]
  sph.sound_speed_factor: [1, 2, 4, 8, 16]
