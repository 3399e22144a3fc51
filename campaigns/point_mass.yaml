# The point-mass campaign's base: paper_sim1 with gains and estimator
# settings that keep the loop stable and the estimates honest on k in
# [1e2, 1e5] N/m, b in [0, 50] N s/m, noise_std in [0, 0.2] N, at the 0.2 ms
# loop period (M = 1). Each trial overrides environment, sensor
# threshold/noise/seed, the start velocity and the desired trajectory
# (campaigns/point_mass.py trial_overrides).
# 2 s, contact at 0.4 s: the slowest surface (k = 100, b = 50) settles
# with tau = (b + bf / (1 + kp2)) / k = 0.67 s; at 2 s its force is 3.5 %
# short of F_d.
simulation_duration: 2.0
log_period: 2.0e-4
environment:
  surface_position: [0.04, 0.04, 0.04]  # trials add up to +-2 cm per axis
station:
  mass: 1.0
  viscous_friction: [0.0, 0.0, 0.0]
  time_step: 2.0e-4
  initial_position: [0.0, 0.0, 0.0]
sensor:
  period: 2.0e-4
estimator: !BfgsWindowed
  period: 1.0e-3
  z0: [1000.0, 0.0]
  epsilon: 1.0e-3
  # 300 samples (0.3 s): long enough to span much of a soft surface's
  # approach, short enough that a stiff surface's ringing is not drowned
  # by samples at rest (longer windows leave stiff axes' k off, shorter
  # ones soft axes').
  window: 300
  # Differences and eq. (9) to the window's means (a fit with an
  # intercept): anchored on the newest sample, that one sample's noise
  # enters every residual and p_e.
  anchor: mean
  max_iterations: 50
  # Hold fits on windows that cannot identify (k, b): position changes
  # below 0.1 mm or velocity changes below 2 cm/s RMS (the noise-driven
  # jitter at rest is about 1 um and 1 mm/s; a window holding only the tail
  # of a stiff surface's ringing lets bad fits through), or position and
  # velocity changes correlated beyond |rho| = 0.95 (a soft surface's
  # overdamped creep, where k and b trade off, even nearly noise-free).
  min_position_excitation: 1.0e-4
  min_velocity_excitation: 2.0e-2
  min_decorrelation: 0.1
  max_stiffness_error: 0.02
controller:
  period: 0.0
  mass: 1.0
  kp1: [2000.0, 2000.0, 2000.0]
  kd: [100.0, 100.0, 100.0]
  # (1 + kp2) k T^2 / M = 0.12 at k = 1e5 (< 4);
  # ((1 + kp2) b + bf + bv_max) T / M = 0.6 at b = 50 (< 2).
  kp2: [29.0, 29.0, 29.0]
  # The zero-order hold costs about kp2 k T / 2 = 290 N s/m of damping at
  # k = 1e5; bf = 500 keeps a stiff, undamped surface from ringing up
  # (bf = 50 lets it lose contact).
  bf: [500.0, 500.0, 500.0]
  # A larger lambda (1e4) slows soft surfaces: their force would not
  # settle within the run.
  virtual_damping_gain: [2000.0, 2000.0, 2000.0]
  max_virtual_damping: [1000.0, 1000.0, 1000.0]
  # 40 N: the force range a fit sees is what identifies k against the
  # noise (at 20 N too little of it). beta <= 5 N stays far below it.
  desired_force: [40.0, 40.0, 40.0]
