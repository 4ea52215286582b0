# obs_track scenario: the gliding robotic fish experiment (paper Sections IV-C, IV-D; Table II),
# with every key written out at its built-in default. Copy it and change what you need; a key
# left out takes the value shown here (the glider's defaults, which differ from the unicycle's
# in the target's amplitudes, the nominal controller and gamma). Meanings and why:
# docs/model/settings.md, "Glider"; the model, its parameters (Set A) and the controller:
# docs/model/glider.md. Frames: inertial
# x, y horizontal and z down (depth); body x1 forward, x2 starboard, x3 down. Notation as in
# the paper: x_r = x - x_ta, y_r = y - y_ta (tracker minus target, horizontal), tau_e = (x_r, y_r).
# Check a file with `obs_track validate FILE`; override a key with --set key.path=value.

schema_version: 1             # format of this file; must be 1
name: glider                  # free text naming the run in the outputs; default: the file's stem

vehicle:
  type: glider                # vehicle model: glider, the gliding robotic fish (3D rigid body, docs/model/glider.md)
                              # inputs u1 = m0 (net buoyancy), u2 = r_p1 (movable mass), u3 = delta (tail angle)
  g: 9.8                      # m/s^2, gravitational acceleration (> 0)
  rho: 1000                   # kg/m^3, water density; fresh water (> 0)
  mass: [3.88, 9.9, 5.32]     # kg, [m1, m2, m3]: rigid plus added mass along the body axes (each > 0)
  movable_mass: 0.8           # kg, m_bar: the internal mass moved along x1 by u2 (> 0)
  offset_mass: 3.7            # kg, m_w: the fixed point mass below the centre of buoyancy, for bottom-heaviness (> 0)
  offset_mass_z: 0.0015       # m, r_w3: how far m_w sits below the centre of buoyancy
  inertia: [0.8, 0.05, 0.08]  # kg m^2, [J1, J2, J3]: rigid plus added inertia about the body axes (each > 0)
  rate_damping: [0, 0, 0]     # N m s, [dJ1, dJ2, dJ3]: extra linear damping of the body rates (each >= 0)
  area: 0.012                 # m^2, S: reference area of the hydrodynamic forces, q_S = rho V^2 S / 2 (> 0)
  # Hydrodynamic coefficients (docs/model/glider.md, "Hydrodynamics"); alpha attack, beta sideslip, delta tail angle, all in rad:
  cd0: 0.45                   # C_D0, drag at zero attack (dimensionless)
  cd_alpha: 17.59             # 1/rad^2, C_D^alpha: drag grows with alpha^2
  cd_delta: 1                 # 1/rad^2, C_D^delta: drag grows with delta^2
  cfs_beta: -2                # 1/rad, C_FS^beta: side force per unit sideslip
  cfs_delta: 1.5              # 1/rad, C_FS^delta: side force per unit tail angle
  cl0: 0.075                  # C_L0, lift at zero attack (dimensionless)
  cl_alpha: 19.58             # 1/rad, C_L^alpha: lift slope
  lift_cos_alpha: false       # true: lift times cos(alpha), the later MSU code's tweak; false: the plain lift (true or false)
  cm0: 0.0076                 # m, C_M0: pitch moment at zero attack
  cmp_alpha: 0.57             # m/rad, C_MP^alpha: pitch moment per unit attack (positive: destabilising by itself)
  cmr_beta: -0.3              # m/rad, C_MR^beta: roll moment per unit sideslip
  cmy_beta: 5                 # m/rad, C_MY^beta: yaw moment per unit sideslip
  cmy_delta: -0.2             # m/rad, C_MY^delta: yaw moment per unit tail angle
  kq: [-0.1, -0.5, -0.1]      # m s/rad, [K_q1, K_q2, K_q3]: rate damping, multiplying omega_i inside q_S (...)
  # Input box:
  m0_max: 0.1                 # kg, bound on |u1| = |m0|, the net buoyancy (positive: heavy, sinking) (> 0)
  rp1_max: 0.02               # m, bound on |u2| = |r_p1|, the movable mass's position along x1 from the centre of buoyancy (> 0)
  delta_max: 0.7853981633974483  # rad, bound on |u3| = |delta|, the tail angle; pi/4 = 45 deg (> 0)
  # Actuator dynamics (docs/model/glider.md, "Inputs and actuators"). Off: the inputs act at once (ideal actuators).
  # On: each actual input a follows its command c as a' = sat_{+-rate}(gain (c - a)), and the plant
  # state gains m0_act, rp1_act, delta_act (not measured; they start at the trim inputs):
  actuators:
    slew_limits: false        # true: add the actuator states; false: ideal actuators (true or false)
    pump_rate: 0.008          # kg/s, bound on |m0'|, the pump's slew rate; a full 0.2 kg swing in 25 s (> 0)
    mass_rate: 0.005          # m/s, bound on |r_p1'|, the movable mass's slew rate; 5 mm/s (> 0)
    tail_rate: 1.0471975511965976  # rad/s, bound on |delta'|, the tail servo's rate; pi/3 = 60 deg/s (> 0)
    gain: 9                   # 1/s, servo gain of all three; 9 is the tail servo's, delta' = sat(9 (delta_c - delta)) (> 0)

target:
  type: figure8               # target path: figure8, x_ta = cx + ax sin(w t), y_ta = cy + ay sin(2 w t); or circle, line, waypoints, recorded (their keys: docs/reference/scenario-keys.md, "Target paths")
  amplitude_x: 4              # m, ax (>= 0)
  amplitude_y: 2              # m, ay (>= 0)
  period: 250                 # s, time of one figure-8, w = 2 pi / period (> 0)
  center: [0, 0]              # m, [cx, cy]
  depth: 0                    # m, the target's constant depth, positive down; 0 is the surface (>= 0)

initial:                      # the true state at t = 0
  relative_position: [3, 1]   # m, [x_r, y_r]: tracker minus target, horizontal
  heading: 0                  # rad, yaw psi
  depth: 1                    # m, the glider's depth z (>= 0)
  trim_m0: 0.03               # kg, net buoyancy of the steady glide the glider starts in (docs/model/glider.md, "Steady glides"); nonzero, |trim_m0| <= vehicle.m0_max
  trim_rp1: 0.005             # m, movable mass position of that glide (with 0.03 kg: V 0.22 m/s, pitch -25.4 deg); |trim_rp1| <= vehicle.rp1_max
  estimate_offset: [0.6, -0.8]  # m, the EKF's initial horizontal position estimate minus the truth

noise:                        # zero-mean Gaussian measurement noise, one measurement of each at every sample
  seed: 1                     # every random number derives from it; integer >= 0 (64-bit)
  range_std: 0.2              # m, std of the range, the 3D distance to the target (>= 0)
  depth_std: 0.01             # m, std of the depth z (>= 0)
  attitude_std: 0.01          # rad, std of each of roll, pitch and yaw (>= 0)
  velocity_std: 0.005         # m/s, std of each body velocity v1, v2, v3 (>= 0)
  rate_std: 0.005             # rad/s, std of each body rate omega1, omega2, omega3 (>= 0)

ekf:                          # EKF on the horizontal relative position [x_r, y_r] with the range as measurement;
                              # prediction from the measured horizontal velocity minus the known target displacement
  process_std: 0.003          # m per step, each axis: Q = std^2 I (>= 0)
  initial_std: 0.5            # m, each axis: P0 = std^2 I (> 0)
  range_std: 0.2              # m: R = std^2 (> 0); if left out, noise.range_std

controller:
  nominal: backstepping       # nominal tracking controller: backstepping (docs/model/glider.md, "Backstepping", our reconstruction), or
                              # observability_mpc, the paper's Eq. 23 MPC on the tail angle (depth and pitch by the backstepping)
  backstepping:
    k_o: 1                    # 1/m, along-track gain in the modified pitch reference theta_d + sgn(theta_d) c tanh(k_o e_a) (> 0)
    c: 0.3490658503988659     # rad, amplitude of that modification; pi/9 = 20 deg; 0 turns it off (>= 0)
    k_z: 0.08                 # 1/s, depth backstepping gain, first step (> 0)
    k_1: 0.9                  # 1/s, depth backstepping gain, second step (> 0)
    k_xi: 4                   # 1/s, pitch backstepping gain, first step (> 0)
    k_3: 4                    # 1/s, pitch backstepping gain, second step (> 0)
    k_eta: 0.1                # 1/s, course gain: delta = -k_eta eta / (turn_gain V_h), eta the course error (> 0)
    lookahead: 3              # m, Delta: the course aims Delta ahead along the track; a target more than Delta behind is pursued (> 0)
    turn_gain: 1.9            # 1/m, G: the steady turn rate psi_dot ~ G V_h delta, V_h the horizontal speed (> 0)
    pitch_ref: 0.4363323129985824  # rad, |theta_d|: pitch -theta_d descending, +theta_d climbing; 25 deg (> 0)
    depth_top: 1              # m, going up past it the glider turns to descend (> 0, < depth_bottom)
    depth_bottom: 5           # m, going down past it the glider turns to climb (> 0)
    depth_rate: 0.08          # m/s, rate of the depth reference: the triangle wave's speed, or the sink/climb rate held under 'current' (> 0)
    depth_reference: triangle # z_d: triangle (a triangle wave between depth_top and depth_bottom at depth_rate, in step with the
                              # pitch switch) or current (the paper's Section IV-D: z_d = z, the depth cycle from the pitch switch alone)
  observability_mpc:          # paper Eq. 23 (docs/model/controllers.md, "Glider"): over N held tail angles, minimise
                              # sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j) on the model integrated by RK4;
                              # m0 and r_p1 from the backstepping's depth and pitch laws; NLopt SLSQP, warm-started
    horizon: 5                # N, steps of simulation.dt in the horizon (5 steps = 1 s) (integer from 1 to 50)
    beta: 0.3                 # weight of the tracking term; 1 - beta weighs the observability term (in [0, 1])
    metric: barrier           # O: barrier (O = -B, B = D^2 of Eq. 22, the paper's) or
                              # inverse_condition (O = -sigma_min/sigma_max of O_p)
    max_evaluations: 200      # most SLSQP evaluations per sample (integer >= 1)
    tolerance: 1e-8           # SLSQP's relative tolerance on the inputs, which ends the search (>= 1e-15)
    prediction_step: 0.05     # s, longest RK4 step of the model over the horizon: dt / ceil(dt / prediction_step) is used (> 0)

filter:                       # safety filter on the nominal input
  type: none                  # none, or cbf: the observability CBF (paper Eq. 22), each input weighted by its bound
  gamma: 0.5                  # 1/s, class-K gain, alpha(B) = gamma B (> 0; 0.1-1 tried, 0.1 was often infeasible)
  barriers:                   # the barriers of the CBF filter, each alone or beside the others, enforced together
                              # (SLSQP on m0 and delta, each input weighted by its bound). At least one enabled
                              # with type cbf. Soft ones get a slack s >= 0 on their condition, at cost penalty s^2
                              # beside the weighted input change. Infeasible steps give up observability before min_range.
    det_op:                   # the paper's h = B - margin, B = det(O_p)^2 (Eq. 22), first order: dh/dt + gamma h >= 0
      enabled: true           # true or false
      margin: 0               # B_min, (m^2/s)^2 (>= 0): 0 is the paper's barrier; > 0 excludes a band around D = 0
      soft: false             # true or false
      penalty: 1e4            # weight of the slack squared (> 0)
      input: acceleration     # how D' sees the tail: acceleration (the paper's, from the model's body acceleration at
                              # this sample: the tail's instantaneous side force) or turn_rate (the glider's horizontal
                              # acceleration as the steady turn V_h (G V_h delta), G = controller.backstepping.turn_gain)
    inverse_condition:        # h = sigma_min/sigma_max of the horizontal O_p - threshold (paper Sec. IV-E), first order with gamma
      enabled: false          # true or false
      threshold: 0.1          # lowest inverse condition number kept (in [0, 1))
      soft: false             # true or false
      penalty: 1e4            # weight of the slack squared (> 0)
    covariance:               # h = trace_max - trace(P_pos) of the EKF, exponential CBF on the continuous Riccati
      enabled: false          # equation (relative degree 3 for the glider): (d/dt + rate)^3 h >= 0; true or false
      trace_max: 0.02         # m^2, bound on trace of the EKF's position covariance (> 0)
      rate: 0.5               # 1/s, triple pole of the exponential CBF (> 0)
      soft: false             # true or false
      penalty: 1e4            # weight of the slack squared (> 0)
    min_range:                # safety: h = r^2 - distance^2 >= 0 on the 3D range r, exponential CBF (relative degree 2)
      enabled: false          # true or false
      distance: 0.3           # m, least 3D distance to the target on the filter's position and measured depth (> 0)
      buffer: 0.03            # m, added to distance in the condition only: the sampled-data margin (>= 0)
      estimate_sigmas: 0      # k: the buffer grows by k EKF position standard deviations, k sqrt(lambda_max(P_pos)) (>= 0)
      rate: 1.0               # 1/s, double pole of the exponential CBF (> 0)
      soft: false             # true or false
      penalty: 1e4            # weight of the slack squared (> 0)
  solver:                     # the CBF filter's solver: affine conditions are solved exactly (a QP); where a condition
                              # is curved in an input (the glider's tail angle), a grid over that input then SLSQP
    weighting: box            # the objective: unit, ||u - u_nom||^2, or box, each input's change divided by max|bound|
    grid: 48                  # intervals of the grid over each curved input, exact QP at each point (integer >= 1)
    max_evaluations: 200      # SLSQP's cap per polish (integer >= 1)
    tolerance: 1e-10          # SLSQP's relative step tolerance and its constraint tolerance per unit of the row (> 0)
    fallback_penalty: 1e6     # penalty on a given-up hard barrier's slack, in units of the row's size (> 0); on an
                              # infeasible sample observability barriers are given up first, min_range last

feedback: state               # horizontal position the controllers use: state (true) or output (the EKF's estimate);
                              # depth, attitude, velocities and rates are always the measured ones

simulation:
  duration: 250               # s, length of the run; samples at t = 0, dt, ..., duration (> 0)
  dt: 0.2                     # s, control and estimation period (5 Hz); duration must be a whole multiple (> 0)

integrator:                   # CVODE, integrating the plant over each sample interval
  method: adams               # adams (non-stiff) or bdf (stiff)
  rtol: 1e-9                  # relative tolerance (>= 1e-14)
  atol: 1e-11                 # absolute tolerance (> 0)
  max_steps: 20000            # most internal steps per sample interval, so no scenario hangs a sweep (integer > 0)

scores:                       # scores of the recorded run, computed after it; they change nothing in the run
  gramian_window: 10          # samples in the empirical Gramian's sliding window (10 = 2 s at 5 Hz) (integer >= 2;
                              # samples x min(window, samples) at most 2e8 unless --force: the score sums the window at every sample)
  gramian_perturbation: 0.01  # m, the +- perturbation of the window's initial horizontal position, epsilon (>= 1e-9)
