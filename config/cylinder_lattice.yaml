# Flow through a periodic square lattice of cylinders, Morris, Fox & Zhu
# (1997) sec. 3.3, the Re = 1 case (Re = V0 a / nu, V0 ~ 5e-5 m/s).
# Square cell of side L, periodic in x and y, a cylinder of radius a at its
# centre, body force F along x. 2e-3 m spacing: 2184 fluid + 228 boundary particles.
# Morris's numerics (c = 5.77e-4, absolute EOS, no regularisation) do not hold
# a steady flux run long: U_s = 4.66e-5 m/s at 13 500 s, 5.8 % below
# Sangani & Acrivos's Stokes value 4.95e-5, wandering by 2.3 % over the last
# third with 3.1 % density variation (F L / c^2 = 4.5 %). The Re = 0.03
# recipe (config/cylinder_lattice_re003.yaml) holds it: c = 2.5e-3 (F L / c^2
# = 0.24 %; at 3x Morris's, 1.73e-3, the density peaked at 1.2 % over the last
# third), the relative EOS and the transport velocity give U_s = 4.92e-5
# (0.57 % below the Stokes value at Re = 0.98), 0.14 % spread and at most
# 0.71 % density variation over the last third (docs/validation.md). The old numerics:
#   --set sph.sound_speed=5.77e-4 --set sph.eos=absolute --set sph.regularisation=none --set time.t_end=4500
case: cylinder_lattice
fluid:
  nu: 1.0e-6          # m^2/s
  rho0: 1000.0        # kg/m^3
geometry:
  cell: 0.1           # L, m
  radius: 0.02        # a, m
  spacing: 2.0e-3     # m (50 particles per cell side)
  lattice: square
forcing:
  body_force: 1.5e-7  # F, m/s^2
sph:
  pressure_gradient: asymmetric
  sound_speed: 2.5e-3   # m/s, 4.3x Morris's 5.77e-4
  eos: relative         # p = c^2 (rho - rho0)
  regularisation: transport_velocity  # p_b = rho0 c^2 = 6.25e-3 Pa
  h_over_dx: 1.5
  kernel: quintic
  density: summation
  wall: adami
time:
  # s; dt = 0.25 h/c = 0.3 s (the acoustic limit, below the viscous 1.125 s),
  # 45 001 steps: 34 viscous times a^2/nu = 400 s, so the last third is 11 of them
  t_end: 13500.0
output:
  state_every: 300
  diagnostics_every: 10
