# Couette flow, Morris, Fox & Zhu (1997) sec. 3.1.
# Plates at y = 0 and y = L, periodic in x, fluid at rest at t = 0; the upper
# plate moves at V0 along x from t = 0.
case: couette
fluid:
  nu: 1.0e-6            # m^2/s
  rho0: 1000.0          # kg/m^3
geometry:
  width: 1.0e-3         # L, m
  particles_across: 50
  lattice: square
forcing:
  wall_velocity: 1.25e-5  # V0, m/s
sph:
  pressure_gradient: asymmetric
  # sound_speed absent: Morris's rule with density_variation
  density_variation: 0.01
  h_over_dx: 1.5
  kernel: quintic
  density: summation
  # Adami's wall pressure with the wall velocity of a quadratic fit along the
  # normal (docs/physics.md sec. 24) and a vanishing eta h^2 in the viscous
  # term: with the former defaults (adami, eta = 0.01) the error stopped
  # falling with resolution (docs/validation.md, "Channel convergence"); eta
  # = 1e-6 still left a bias of about 6e-7 of the peak, 1e-8 (the smallest
  # the key takes) leaves none measurable.
  wall: adami_quadratic
  viscosity_eta: 1.0e-8
  # Bonet & Lok's kernel gradient correction in the pressure term (docs/physics.md
  # sec. 26): without it the asymmetric form's lattice sum of the shearing rows
  # left a floor of 0.03 % in Linf at every resolution (docs/validation.md,
  # "Channel convergence"); with it the three forms give the same profile.
  gradient_correction: bonet_lok
time:
  t_end: 1.5            # s, steady state
