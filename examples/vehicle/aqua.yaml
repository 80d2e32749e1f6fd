# Aqua six-paddle vehicle: body + paddle model parameters (thesis ch. 2), SI units and radians.
# Fossen's sign convention: hydrodynamic derivatives are negative. Every value carries its
# source; "derived" values follow docs/aqua-model.md (with its errata),
# "calibrated" values were fitted here and are explained in docs/aqua-model.md section 4.
# The compiled-in defaults (aqua::default_parameters) are identical; a test checks it.
format: aqua-vehicle/1
rho: 1000.0        # source: thesis "rho water"; fresh water (use 1025 for sea trials)
gravity: 9.81      # source: standard gravity
body:
  mass: 12.39                  # source: thesis 1.1.1 (varies with batteries)
  dims: [0.66, 0.21, 0.13]     # source: thesis 1.1.1, L x B x H, semicircular ends (radius 0.105)
  Ixx: 0.063       # source: derived, uniform box m(B^2+H^2)/12; uncertain (0.02-0.063)
  Iyy: 0.150       # source: thesis Table 2-3 "new" (old 0.124)
  Izz: 0.178       # source: derived, CAD Iyy with box y-spread; uncertain (0.16-0.18)
  Xu_dot: -1.37    # source: derived, prolate spheroid k1 = 0.082 x rho V (Fossen/Lamb)
  Yv_dot: -14.4    # source: derived, strip theory, 2-D rectangle C_A = 1.64
  Zw_dot: -32.2    # source: derived, strip theory, 2-D rectangle C_A = 1.41
  Lp_dot: -0.048   # source: derived, 2-D rectangle rotation beta ~ 0.19 (0.15-0.23)
  Mq_dot: -1.25    # source: thesis Table 2-3 "new" (strip theory gives -1.17, old -1.19)
  Nr_dot: -0.52    # source: derived, strip theory (same recipe as Mq_dot)
  Xu2: -4.2        # source: calibrated with the inflow below on Table 2-2 (Cd 0.31 on the frontal area); design note -5.8 fitted (2.22) thrust instead
  Yv2: -55.0       # source: derived, -1/2 rho Cd H L with Cd = 1.285 back-solved from Mq2
  Zw2: -89.0       # source: derived, -1/2 rho Cd B L, Cd = 1.285
  Lp2: -0.05       # source: derived, strip estimate; negligible against the paddles' damping
  Mq2: -0.800      # source: thesis Table 2-3 "new" (printed as +0.800, a magnitude; old 0.673)
  Nr2: -0.50       # source: derived, -1/2 rho Cd H int|x|^3 dx, Cd = 1.285
  Yuv_lift: -21.8  # source: derived (not in the thesis), slender-body stern lift: -Yv_dot/L, the sectional sway added mass shed at the stern (docs/aqua-model.md 5.1)
  x_lift: -0.33    # source: derived (not in the thesis), where it is shed: the stern, -L/2
  net_buoyancy: 0.0            # source: thesis 2.1 (neutrally buoyant); N, buoyancy - weight
  cb_offset: [0.0, 0.0, 0.0]   # source: thesis 2.1 (centre of buoyancy at the CG, so g + b = 0)
paddle:
  length: 0.20     # source: thesis 2.4.1
  w1: 0.04         # source: thesis 2.4.1 (hip end)
  w2: 0.07         # source: thesis 2.4.1 (tip end)
  CDmax: 1.11      # source: thesis 2.4.1; law CD = CDmax sin^2(alpha) (derived: the only form with the right thrust sign)
  CLmax: 1.2       # source: thesis 2.4.1; law CL = CLmax sin(2 alpha)
  EI: 0.05         # source: thesis 2.4.1 (N m^2, measured); tip bends < 0.5 deg
  n_elements: 100  # source: thesis 2.2
  n_rigid: 90      # source: thesis 2.2 (outer 10 strips flexible)
  thrust_fit: {K1: 0.1963, K2: -0.1554}   # source: thesis (2.21), A in rad, fitted for 0.75-2.35 kg/s
  motor_pd: {kd: 5.0, kp: 5.0}            # source: thesis Table 2-3 "new" (old 2, 1)
  inflow_factor: 0.7            # source: calibrated on Table 2-2 (1 = eq. 2.20)
  inflow_period_exponent: 1.5   # source: calibrated on Table 2-2 (1 = eq. 2.20, v_in ~ 1/P)
  wake_fraction: 0.0            # source: thesis (the paddle sees the full motion; propeller-theory option)
hips:              # x, y, z of each hip (axis parallel to body y) relative to the CG (m)
  front_left:   [ 0.25, -0.185, 0.0]   # source: y thesis 1.1.1 (0.105 + 0.08); x estimated (0.22-0.30)
  front_right:  [ 0.25,  0.185, 0.0]   # source: as above
  middle_left:  [ 0.00, -0.240, 0.0]   # source: y thesis 1.1.1 (0.105 + 0.135); x = 0 assumed
  middle_right: [ 0.00,  0.240, 0.0]   # source: as above
  back_left:    [-0.25, -0.185, 0.0]   # source: mirror of the front pair; estimated
  back_right:   [-0.25,  0.185, 0.0]   # source: as above
gait:              # gamma = A/2 sin(2 pi t/P + delta) + lambda, eq. (1.1)
  delta: {corners: 0.0, middle: 3.141592653589793}   # source: thesis 1.1.4, middle-off gait
  A0: 0.4          # source: thesis 2.5.3 (rad)
  P0: 0.5          # source: thesis 2.5.3 (s)
  weights: {amplitude: 1.0, period: 1.0}   # source: not stated in the thesis; equal weights of (2.30)
  k_yaw_from_Fy: 1.0   # source: thesis (2.26) (m)
  min_thrust_share: 0.25   # source: not in the thesis; the allocation keeps each paddle's forward force >= this share of F_x/6 by limiting the yaw moment (0: the thesis's minimum-norm 2.25 alone; docs/aqua-model.md 4.4)
limits:
  amplitude_max: 2.0943951023931953   # source: thesis Fig. 1-6 shows 120 deg (rad)
  period_min: 0.2  # source: thesis 1.1.4 ("usually between 0.2 and 0.6 s")
  period_max: 1.0  # source: thesis Table 2-1 (longest period tested)
