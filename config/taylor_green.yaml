# Taylor-Green vortex at Re = U L / nu = 100 (docs/physics.md sec. 17).
# Periodic unit box, no walls, no body force; started from the exact field
#   u = -U cos(2 pi x) sin(2 pi y), v = U sin(2 pi x) cos(2 pi y),
# which decays as exp(-8 pi^2 t / Re).
case: taylor_green
fluid:
  nu: 0.01            # m^2/s: Re = 1 * 1 / 0.01 = 100
  rho0: 1000.0        # kg/m^3
geometry:
  cell: 1.0           # box side L, m
  particles_across: 50
initial:
  velocity: 1.0       # U, m/s
  # random displacement, fraction of dx: a perturbed lattice. On the perfect
  # square lattice (0.0) the strained lattice stays point-symmetric, the
  # transport velocity cannot act, and the decay rate is 25 % off.
  perturbation: 0.1
sph:
  pressure_gradient: asymmetric
  # sound_speed absent: Morris's rule, c = U / sqrt(density_variation) = 10 m/s
  density_variation: 0.01
  # Re = 100 needs both: p = c^2 (rho - rho0), no background pressure in the
  # momentum equation, and the transport velocity (docs/physics.md sec. 20)
  # against the clustering the vortex's strain makes: decay rate within
  # 0.7 % at t = 2 (docs/results.md, "Taylor-Green vortex").
  eos: relative
  regularisation: transport_velocity
time:
  t_end: 2.0          # s: the velocity falls to exp(-1.58) = 0.21 U
