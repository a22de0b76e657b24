# Periodic cylinder lattice, Morris, Fox & Zhu (1997) sec. 3.3, the
# Re = 0.03 case. Morris's SPH flux (superficial velocity) was 1.70e-4 m/s.
case: cylinder_lattice
fluid:
  nu: 1.0e-4          # m^2/s
  rho0: 1000.0        # kg/m^3
geometry:
  cell: 0.1           # L, m
  radius: 0.02        # a, m
  spacing: 2.0e-3     # m (50 particles per cell side)
  lattice: square
forcing:
  body_force: 5.0e-5  # F, m/s^2
sph:
  pressure_gradient: asymmetric
  sound_speed: 1.0e-2   # m/s, Morris's value
  h_over_dx: 1.5
  kernel: quintic
  density: summation
  wall: adami
time:
  t_end: 40.0         # s; dt = 0.125 h^2/nu = 0.01125 s, about 3600 steps
output:
  state_every: 100
  diagnostics_every: 10
