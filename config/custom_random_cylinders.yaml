# A described case (docs/physics.md sec. 21): a periodic box 1 mm across
# holding 20 cylinders of radius 60 um at random positions (solid fraction
# 0.23; config/random_cylinders_20.csv, from tools/random_cylinders.py),
# water driven through it by a body force along x.
case: custom
fluid:
  nu: 1.0e-6          # m^2/s
  rho0: 1000.0        # kg/m^3
geometry:
  particles_across: 64  # dx = 15.6 um: the kernel support (2 h) is 47 um < 60 um
forcing:
  body_force: 1.0e-4  # m/s^2 along x
custom:
  domain: {width: 1.0e-3, height: 1.0e-3}
  sides: {left: periodic, right: periodic, bottom: periodic, top: periodic}
  solids:
    - {shape: circles_csv, file: random_cylinders_20.csv}
  initial: {field: rest}
  profiles:
    - {name: middle, x: 0.5e-3}
sph:
  kernel: wendland_c2
  wall: adami
time:
  t_end: 1.0          # s
