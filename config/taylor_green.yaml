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
  perturbation: 0.0   # random displacement, fraction of dx (0.1 for a perturbed lattice)
sph:
  pressure_gradient: asymmetric
  # sound_speed absent: Morris's rule, c = U / sqrt(density_variation) = 10 m/s
  density_variation: 0.01
  # With `--set sph.regularisation=transport_velocity --set sph.eos=relative`
  # the decay rate is within 0.7 % on the perturbed lattice (perturbation 0.1)
  # but 25 % on this square one (docs/results.md, "Taylor-Green vortex").
time:
  t_end: 2.0          # s: the velocity falls to exp(-1.58) = 0.21 U
