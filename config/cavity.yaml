# Lid-driven cavity at Re = V0 L / nu = 100 (docs/physics.md sec. 18),
# compared with Ghia, Ghia & Shin (1982)'s centreline velocities.
case: cavity
fluid:
  nu: 0.01            # m^2/s: Re = 1 * 1 / 0.01 = 100
  rho0: 1000.0        # kg/m^3
geometry:
  cell: 1.0           # side L, m
  particles_across: 100
forcing:
  wall_velocity: 1.0  # lid speed V0 along x, m/s
sph:
  pressure_gradient: asymmetric
  # sound_speed absent: Morris's rule, c = V0 / sqrt(density_variation) = 10 m/s
  density_variation: 0.01
  wall: adami
  # p = c^2 (rho - rho0): no background pressure to pull the lattice apart,
  # and shifting against the clustering that the vortex's strain makes
  # (docs/validation.md, "Lid-driven cavity").
  eos: relative
  regularisation: shifting
  shifting_coefficient: 10.0
time:
  t_end: 10.0         # s: ten lid transits
