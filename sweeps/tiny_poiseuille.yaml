# A 2 x 2 sweep that runs in seconds: the end-to-end test of sph_sweep
# (tests/tools/sweep_end_to_end.sh). Not a result.
#   build/bin/sph_sweep sweeps/tiny_poiseuille.yaml --jobs 2
description: smoke test, 8 across, 0.02 s
base: ../config/poiseuille.yaml
set:
  geometry.particles_across: 8
  time.t_end: 0.02
  output.state_every: 2
axes:
  sph.pressure_gradient: [symmetric, asymmetric]
  sph.sound_speed_factor: [1, 4]
