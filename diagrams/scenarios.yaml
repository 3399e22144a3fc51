# Named scenarios. Each is a Scenario (diagrams/scenario.py; the fields, units
# and ranges in docs/scenarios.md); fields left out keep the schema's
# defaults, and an entry with `base: NAME` starts from that scenario instead.
# The station, the environment, the task and the estimator are variants named
# by a YAML tag (`!PointMass`, `!Surfaces`, `!Press`, `!BfgsCumulative`, ...);
# an override without the tag keeps the variant it overrides. Override any
# field from the command line with --scenario_text, e.g.
# --scenario_text '{environment: {stiffness: [5e3, 5e3, 5e3]}}'.

# Simulation 1 of Wang et al. (2021): a stiff environment. The force at the
# instant of contact is only damping, |b_e v| = 1.095 N < beta = 5 N, so the
# sensor detects contact only after some penetration.
paper_sim1:
  simulation_duration: 3.0
  log_period: 2.0e-4
  station: !PointMass
    mass: 1.0
    viscous_friction: [0.0, 0.0, 0.0]
    initial_position: [0.0, 0.0, 0.0]
    initial_velocity: [0.0, 0.0, 0.02]
    time_step: 2.0e-4
  environment: !Surfaces
    stiffness: [10000.0, 20000.0, 50000.0]
    damping: [10.0, 10.0, 20.0]
    surface_position: [0.05, 0.01, 0.02]
  task: !Press
    approach: !Trajectory
      # p_d = [0.05 t^2, 0.01 t^2, 0.02 t]: every axis reaches its surface at t = 1 s.
      polynomial: [[0.0, 0.0, 0.05], [0.0, 0.0, 0.01], [0.0, 0.02]]
  sensor:
    threshold: 5.0
    noise_std: [0.0, 0.0, 0.0]
    period: 2.0e-4
    seed: 0
  # The paper's BFGS on the whole contact's cost (docs/design.md), sampling
  # every reading; docs/estimator_comparison.md sets it beside the 20-sample
  # window (!BfgsWindowed) on noisy data.
  estimator: !BfgsCumulative
    period: 2.0e-4
    z0: [1000.0, 0.0]
    delta1: 0.1
    delta2: 0.5
    epsilon: 1.0e-3
  controller:
    period: 0.0
    mass: 1.0
    kp1: [5000.0, 3000.0, 2000.0]
    kd: [100.0, 50.0, 50.0]
    kp2: [100.0, 50.0, 200.0]
    bf: [1.0, 1.0, 1.0]
    virtual_damping_gain: [20000.0, 10000.0, 50000.0]
    max_virtual_damping: [2000.0, 2000.0, 2000.0]
    desired_force: [10.0, 20.0, 50.0]

# Simulation 2: a soft environment. The damping force at contact, 1.095 N,
# exceeds beta = 1 N, so detection happens at the surface.
# Its gains make the force loop's velocity path fast: on z, (1 + k_p2) b_e =
# 40020 N s/m against M = 1 kg. Sampled at 0.2 ms the loop bounces, so this
# scenario samples the loop at 20 us (docs/design.md, sampling limits).
paper_sim2:
  base: paper_sim1
  log_period: 2.0e-5
  station:
    time_step: 2.0e-5
  environment:
    stiffness: [500.0, 200.0, 100.0]
  sensor:
    threshold: 1.0
    period: 2.0e-5
  # Every reading, and BFGS stopped close to the minimum: the first fits'
  # samples span a small part of the motion (docs/design.md, "Simulation 2's
  # sampling").
  estimator:
    period: 2.0e-5
    epsilon: 1.0e-6
    z0: [100.0, 0.0]
  controller:
    kp2: [1000.0, 500.0, 2000.0]
    desired_force: [5.0, 1.0, 2.0]

# Experiment 1 of the paper, simulated: a UR10 presses an aluminium plate
# (models/aluminium_plate.sdf; an effective plate, see models/README.md) with
# F_d = 50 N. 1-D along the task z axis (world down) at a 0.01 s control
# period in speed-control mode; the realistic sensor model (docs/design.md)
# is on. The truth follows from the hydroelastic model (k = E A / H,
# b = tau k).
ur10_aluminium_plate:
  simulation_duration: 4.0
  log_period: 0.01
  station: !Ur10
    start_gap: 0.01
    time_step: 2.5e-3
    contact_approximation: sap
    joint_stiffness: [1.0e6, 1.0e6, 5.0e5, 2.0e4, 2.0e4, 2.0e4]
    joint_damping: [3000.0, 3000.0, 1500.0, 60.0, 60.0, 60.0]
    hold_gain: 10.0
  environment: !SurfaceModel
    model: aluminium_plate
    surface_position: [-0.688, -0.164, 0.42]
  task: !Press
    approach: !Straight
      speed: 0.03
  sensor:
    threshold: 5.0
    period: 0.01
    seed: 1
    noise_std: [0.035, 0.035, 0.15]
    lowpass_cutoff_hz: 50.0
    bias: [0.0, 0.0, 0.0]
    bias_walk_std: [0.1, 0.1, 0.1]
    quantum: 0.01
    range: 200.0
  # The whole contact's cost: over sensor seeds its k and b end nearer the
  # truth than any window's, within their standard errors. epsilon bounds
  # the published estimate's distance from the data's minimiser (relative;
  # docs/design.md).
  estimator: !BfgsCumulative
    period: 0.01
    z0: [1000.0, 0.0]
    delta1: 0.1
    delta2: 0.5
    epsilon: 1.0e-3
    force_noise_std: 0.15
    max_stiffness_error: 0.02
    # A real sensor's stale sample repeats the last reading exactly (the
    # noisy, quantised readings never do otherwise): reject it.
    reject_repeated_readings: true
    # The reading went through the sensor's 50 Hz low-pass: the regressors
    # pass through the same filter (a delayed force paired with undelayed
    # kinematics biases b low: docs/design.md).
    lowpass_cutoff_hz: 50.0
  controller:
    period: 0.01
    mass: 10.0
    kp1: [1000.0, 1000.0, 1000.0]
    kd: [10.0, 10.0, 10.0]
    kp2: [10.0, 10.0, 10.0]
    bf: [400.0, 400.0, 400.0]
    virtual_damping_gain: [500000.0, 500000.0, 500000.0]
    max_virtual_damping: [1000.0, 1000.0, 1000.0]
    desired_force: [0.0, 0.0, 50.0]
    implicit_damping: true
  # The protective stop: below the sensor's 200 N range, a tool speed far
  # above the approach's, penetration past the estimated surface well beyond
  # the presses' (docs/experiments.md gives the peaks the runs reach).
  safety:
    max_force: 180.0
    max_tip_speed: 0.5
    max_penetration: 0.1

# Experiment 2: a balloon, F_d = 10 N, beta = 0.5 N, b_f = 50, lambda = 20000,
# epsilon = 0.01, z0 = [50, 0]. The balloon is a compliant sphere pressed with
# a 0.25 m flat face (2 R, wider than its contact patch): F = pi E x^2 (1 -
# 2 x / (3 R)) with no damping at first touch (models/balloon.sdf,
# docs/balloon.md).
ur10_balloon:
  base: ur10_aluminium_plate
  simulation_duration: 6.0
  station:
    probe_face_side: 0.25
  environment:
    model: balloon
  sensor:
    threshold: 0.5
  # The whole contact's cost: a 20-sample window of this slow, soft press
  # rarely passes the fit gate and holds the prior (docs/estimator_comparison.md).
  estimator:
    z0: [50.0, 0.0]
    epsilon: 0.01
    max_stiffness_error: 0.03
  controller:
    bf: [50.0, 50.0, 50.0]
    virtual_damping_gain: [20000.0, 20000.0, 20000.0]
    desired_force: [0.0, 0.0, 10.0]

# Experiment 2 on a linear balloon: a compliant box (k = 314 N/m, b = 20.7 N
# s/m, Kelvin-Voigt), whose damping force at first touch (0.62 N) is above
# beta, so it is detected at its surface.
ur10_balloon_linear:
  base: ur10_balloon
  station:
    probe_face_side: 0.0
  environment:
    model: balloon_box

# The plate with the estimate-scheduled force branch (docs/controller.md):
# k_p2 and the semi-active damping set from the estimated (k, b), so the
# press settles without the paper's fixed gains' overshoot (make demo).
ur10_aluminium_plate_scheduled:
  base: ur10_aluminium_plate
  controller:
    gain_schedule: estimate

# The plate under Drake's lagged approximation: Hunt-Crossley contact,
# F = k x (1 + d x'), which the Kelvin-Voigt estimators do not model (a
# model-mismatch case; its truth b is the effective d F_d at the press).
ur10_aluminium_plate_lagged:
  base: ur10_aluminium_plate
  station:
    contact_approximation: lagged

# A plane tilted 15 deg with Coulomb friction (mu 0.3), its orientation
# unknown to the loop: the point mass approaches along world down, presses
# with 10 N along the estimated normal, then slides 30 mm in the estimated
# plane (docs/design.md, "A tilted plane").
point_mass_tilted_plane:
  simulation_duration: 3.0
  log_period: 1.0e-3
  station: !PointMass
    initial_position: [0.0, 0.0, 0.005]
    initial_velocity: [0.0, 0.0, -0.02]
  environment: !TiltedPlane
    roll: 0.0
    pitch: 15.0
    yaw: 0.0
    point: [0.0, 0.0, 0.0]
    stiffness: 1.0e4
    damping: 10.0
    friction: 0.3
  task: !PressAndSlide
    approach_speed: 0.02
    settle_time: 0.5
    slide_direction: [1.0, 0.0, 0.0]
    slide_distance: 0.03
    slide_speed: 0.02
  sensor:
    threshold: 1.0
  estimator: !BfgsPlane
    period: 1.0e-3
    z0: [1000.0, 0.0]
  controller:
    kp1: [1000.0, 1000.0, 1000.0]
    kd: [100.0, 100.0, 100.0]
    kp2: [10.0, 10.0, 10.0]
    desired_force: [0.0, 0.0, 10.0]

# The aluminium plate tilted 15 deg (pitch) with Coulomb friction mu = 0.3
# (both the plate's and the probe's geometry), the probe's flat face mounted
# parallel to it, the tilt unknown to the loop: the UR10 approaches along
# world down, presses with 50 N along the estimated normal for 1 s, then
# slides 0.10 m at 0.02 m/s in the estimated plane (heading world x), its
# speedl 3-D translational, orientation held (docs/design.md, "A tilted
# plane"). The tangential loop is damped (k_d 200: damping ratio 1 at
# k_p1 1000 and M 10).
ur10_tilted_plate:
  base: ur10_aluminium_plate
  simulation_duration: 7.0
  environment:
    rpy_deg: [0.0, 15.0, 0.0]
    friction: 0.3
  task: !PressAndSlide
    approach_speed: 0.03
    settle_time: 1.0
    slide_direction: [1.0, 0.0, 0.0]
    slide_distance: 0.10
    slide_speed: 0.02
  # The plane estimator at the UR10's 100 Hz: the geometric normal replaces
  # the force's direction from a 0.5 deg standard error.
  estimator: !BfgsPlane
    period: 0.01
    z0: [1000.0, 0.0]
    delta1: 0.1
    delta2: 0.5
    epsilon: 1.0e-3
    force_noise_std: 0.15
    max_stiffness_error: 0.02
    lowpass_cutoff_hz: 50.0
    max_normal_std: 0.5
    # The sensor's bias walk (0.1 N/sqrt(s)) from the start to the slide's
    # middle: it turns the coplanarity rows alike, which no residual shows.
    force_bias_std: 0.2
  controller:
    kd: [200.0, 200.0, 200.0]

# A compliant horizontal cylinder (models/compliant_cylinder.sdf: R = 0.3 m,
# point contact, k = 5000 N/m) pressed with the ball probe (tool_ball.sdf,
# r = 0.1 m), mu = 0.3, the loop of ur10_tilted_plate: the cylinder turned
# about the surface point so that the probe first touches it 7.5 deg before
# its top; the slide (0.10 m at 0.02 m/s, across the axis) crosses the top,
# the normal under the probe turning by 14 deg. The plane estimator forgets
# its moments with a 0.2 s time constant (4 mm of slide) to track the
# turning normal, accepts the geometric normal at a 3 deg standard error (the
# plate's 0.5 deg accepts it after the slide's start) and fits k only while
# the depth varies by 0.3 mm RMS (during the slide it varies with the normal's
# lag, not with the law) (docs/design.md, "A curved surface").
ur10_curved_surface:
  base: ur10_tilted_plate
  station:
    probe_tip: ball
  environment:
    model: compliant_cylinder
    rpy_deg: [0.0, -10.0, 0.0]
    friction: 0.3
  estimator:
    forgetting_time: 0.2
    max_normal_std: 3.0
    min_position_excitation: 3.0e-4
    # Not counted: the 3 deg gate is set by the ball's law's residuals; a
    # stated bias delays the acceptance.
    force_bias_std: 0.0

# A stiffness map (docs/design.md, "A stiffness map"): a plane pitched 10 deg
# (k = 1e4 N/m, b = 10 N s/m, mu 0.3) with a patch three times stiffer (30 x
# 24 mm, k and b both 3x), neither the plane nor the patch known to the loop.
# The point mass approaches along world down, presses 10 N along the
# estimated normal for 0.5 s, then scans a raster from the first contact:
# five lines of 60 mm along the plane's direction of world x, 10 mm apart,
# at 10 mm/s, and holds the press 1.5 s at its end. The surface is stated to
# be flat: the estimator holds its plane once the geometric normal's
# standard error is 0.01 deg, early in the first line, and fits k and b
# along it, restarting the fit where its change test finds k changed,
# forgetting with a 50 ms time constant (half a millimetre of scan) in
# between. b_f 600 N s/m damps the contact loop (a damping ratio of at least
# 0.8 from the base to a 10x patch), so that the first contact barely
# overshoots and the step in force at a patch's edge does not ring the probe
# off the surface (the paper's b_f = 1 does both).
point_mass_stiffness_map:
  simulation_duration: 37.0
  log_period: 1.0e-3
  station: !PointMass
    initial_position: [-0.03, -0.02, 0.0073]
    initial_velocity: [0.0, 0.0, -0.005]
  environment: !PatchedPlane
    roll: 0.0
    pitch: 10.0
    yaw: 0.0
    point: [0.0, 0.0, 0.0]
    stiffness: 1.0e4
    damping: 10.0
    friction: 0.3
    patch_centre: [0.004, 0.003]
    patch_size: [0.03, 0.024]
    patch_ratio: 3.0
  task: !RasterScan
    approach_speed: 0.005
    settle_time: 0.5
    slide_direction: [1.0, 0.0, 0.0]
    slide_distance: 0.06
    slide_speed: 0.01
    lines: 5
    line_spacing: 0.01
    hold_time: 1.5
    force_amplitude: 0.0
    flat_surface: true
  sensor:
    threshold: 1.0
    noise_std: [0.05, 0.05, 0.05]
  estimator: !BfgsPlane
    period: 1.0e-3
    z0: [1000.0, 0.0]
    force_noise_std: 0.087
    hold_normal_std: 0.01
    forgetting_time: 0.05
    change_test: true
  controller:
    kp1: [1000.0, 1000.0, 1000.0]
    kd: [100.0, 100.0, 100.0]
    kp2: [10.0, 10.0, 10.0]
    bf: [600.0, 600.0, 600.0]
    desired_force: [0.0, 0.0, 10.0]

# The UR10's stiffness map (docs/design.md, "A stiffness map"): the plate's
# top a 20 mm layer of compliant tiles (k = 1e4 N/m against the tool's face)
# with a patch of tiles three times stiffer (40 x 44 mm), neither known to
# the loop. The arm approaches along world down, presses 20 N along the
# estimated normal for 0.5 s, then scans a raster from the first contact:
# three lines of 100 mm along world x, 10 mm apart, at 20 mm/s, and holds the
# press 1.2 s at its end. The surface is stated to be flat: the estimator
# holds its plane once the geometric normal's standard error is 0.2 deg (its
# error then about 0.02 deg), 15 mm into the first line, 15 mm before the
# patch's reach, and
# fits k and b along it, restarting the fit where its change test finds k
# changed, forgetting with a 0.1 s time constant (2 mm of scan) in between.
# The force branch's gains are scheduled on the estimate (the paper's
# fixed gains trip the protective stop near three times the plate's k).
ur10_stiffness_map:
  base: ur10_tilted_plate
  simulation_duration: 19.5
  environment: !PatchedPlate
    model: aluminium_plate
    surface_position: [-0.688, -0.164, 0.42]
    rpy_deg: [0.0, 0.0, 0.0]
    friction: 0.0
    stiffness: 1.0e4
    patch_centre: [0.05, 0.01]
    patch_size: [0.04, 0.044]
    patch_ratio: 3.0
    layer_thickness: 0.02
  task: !RasterScan
    approach_speed: 0.03
    settle_time: 1.0
    slide_direction: [1.0, 0.0, 0.0]
    slide_distance: 0.1
    slide_speed: 0.02
    lines: 3
    line_spacing: 0.01
    hold_time: 1.2
    flat_surface: true
  # No bias walk (a lateral bias tilts the coplanarity rows: 0.1 N of 20 N
  # is 0.3 deg, 0.4 mm of height over a line, more than the patch's press).
  sensor:
    bias_walk_std: [0.0, 0.0, 0.0]
  estimator:
    force_bias_std: 0.0
    hold_normal_std: 0.2
    forgetting_time: 0.1
    change_test: true
  controller:
    gain_schedule: estimate
    max_expected_stiffness: 5.0e4
    desired_force: [0.0, 0.0, 20.0]
