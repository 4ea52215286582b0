# obs_track scenario: the unicycle experiment (paper Sections IV-A, IV-B; Table I), with every
# key written out at its built-in default. Copy it and change what you need; a key left out
# takes the value shown here. Meanings and why: docs/model/settings.md, "Unicycle". Notation as in the paper:
# x_r = x - x_ta, y_r = y - y_ta (tracker minus target), tau_e = (x_r, y_r).
# Check a file with `obs_track validate FILE`; override a key with --set key.path=value.

schema_version: 1             # format of this file; must be 1
name: unicycle                # free text naming the run in the outputs; default: the file's stem

vehicle:
  type: unicycle              # vehicle model: unicycle (kinematic, states x_r, y_r, psi, v)
  speed_max: 0.3              # m/s, bound on |v|; reversing is allowed (> 0)
  turn_rate_max: 0.7853981633974483  # rad/s, bound on |u2| = |dpsi/dt|; pi/4 (> 0)
  accel_max: 0.3              # m/s^2, bound on |u1| = |dv/dt| (> 0)

target:
  type: figure8               # target path: figure8, x_ta = cx + ax sin(w t), y_ta = cy + ay sin(2 w t); or circle, line, waypoints, recorded (their keys: docs/reference/scenario-keys.md, "Target paths")
  amplitude_x: 7              # m, ax (>= 0)
  amplitude_y: 3              # m, ay (>= 0)
  period: 250                 # s, time of one figure-8, w = 2 pi / period (> 0)
  center: [0, 0]              # m, [cx, cy]
  depth: 0                    # m, the target's constant depth, positive down; 0 is the surface (>= 0; the unicycle ignores it)

initial:                      # the true state at t = 0
  relative_position: [3, 1]   # m, [x_r, y_r]: tracker minus target (initial tracking error sqrt(10) m)
  heading: 0                  # rad, psi
  speed: 0                    # m/s, v (|speed| <= vehicle.speed_max)
  estimate_offset: [0.6, -0.8]  # m, the EKF's initial position estimate minus the truth; heading and speed start true

noise:                        # zero-mean Gaussian measurement noise, one measurement of each at every sample
  seed: 1                     # every random number derives from it; integer >= 0 (64-bit)
  range_std: 0.2              # m, std of the range ||tau_e|| (>= 0)
  heading_std: 0.02           # rad, std of the heading psi (>= 0)
  speed_std: 0.01             # m/s, std of the speed v (>= 0)

ekf:                          # EKF on [x_r, y_r, psi, v] with measurements [range, heading, speed]
  process_std: [0.003, 0.003, 0.01, 0.005]  # [m, m, rad, m/s] per step: Q = diag(std^2) (each >= 0)
  initial_std: [0.5, 0.5, 0.05, 0.02]       # [m, m, rad, m/s]: P0 = diag(std^2) (each > 0)
  measurement_std: [0.2, 0.02, 0.01]        # [m, rad, m/s]: R = diag(std^2) (each > 0); if left out,
                                            # [noise.range_std, noise.heading_std, noise.speed_std]

controller:
  nominal: one_step_mpc       # nominal tracking controller: one_step_mpc, min ||tau_e(t + dt)||^2; or
                              # observability_mpc, the observability-optimising MPC the paper compares against
  one_step_mpc:
    turn_rate_grid: 41        # points of the coarse grid over [-turn_rate_max, turn_rate_max] before refining (integer >= 3)
    turn_rate_tolerance: 1e-9 # rad/s, width of the golden-section bracket that ends the turn-rate search (>= 1e-12)
  observability_mpc:          # paper Eq. 23 (docs/model/controllers.md, "Observability MPC"): over N held inputs, minimise
                              # sum_{j=1..N} dt (beta ||tau_e,j||^2 + (1 - beta) O_j);
                              # NLopt SLSQP, warm-started from the shifted previous solution
    horizon: 5                # N, steps of simulation.dt in the horizon (5 steps = 1 s) (integer from 1 to 50)
    beta: 0.3                 # weight of the tracking term; 1 - beta weighs the observability term (in [0, 1])
    metric: barrier           # O: barrier (O = -B, B = D^2 as for the CBF, the paper's) or
                              # inverse_condition (O = -sigma_min/sigma_max of O_p)
    max_evaluations: 200      # most SLSQP evaluations per sample (integer >= 1)
    tolerance: 1e-8           # SLSQP's relative tolerance on the inputs, which ends the search (>= 1e-15)

filter:                       # safety filter on the nominal input
  type: none                  # none, or cbf: the observability CBF-QP (paper Eq. 17)
  gamma: 0.1                  # 1/s, class-K gain, alpha(B) = gamma B (> 0; keep it small, about 0.2 or less)
  barriers:                   # the barriers the CBF-QP enforces together (control/barriers/); at least one enabled
                              # with type cbf. Soft ones get a slack s >= 0 on their condition, at cost penalty s^2
                              # beside ||u - u_nom||^2. Infeasible steps give up observability before min_range.
    det_op:                   # the paper's h = B - margin, B = det(O_p)^2 (Eq. 16), first order: dh/dt + gamma h >= 0
      enabled: true           # true or false
      margin: 0               # B_min, (m^2/s)^2 (>= 0): 0 is the paper's barrier; > 0 excludes a band around D = 0
      soft: false             # true: a slack with the penalty below; false: a hard constraint
      penalty: 1e4            # weight of the slack squared (> 0)
    inverse_condition:        # h = sigma_min/sigma_max of O_p - threshold (paper Sec. IV-E), first order with gamma
      enabled: false          # true or false
      threshold: 0.1          # lowest inverse condition number kept (in [0, 1))
      soft: false             # true or false
      penalty: 1e4            # weight of the slack squared (> 0)
    covariance:               # h = trace_max - trace(P_pos) of the EKF, exponential CBF on the continuous Riccati
      enabled: false          # equation (relative degree 2): h'' + 2 rate h' + rate^2 h >= 0; true or false
      trace_max: 0.02         # m^2, bound on trace of the EKF's position covariance (> 0)
      rate: 0.5               # 1/s, double pole of the exponential CBF (> 0)
      soft: false             # true or false
      penalty: 1e4            # weight of the slack squared (> 0)
    min_range:                # safety: h = ||p_r||^2 - distance^2 >= 0, exponential CBF (relative degree 2)
      enabled: false          # true or false
      distance: 0.3           # m, least distance to the target on the filter's position (> 0)
      buffer: 0.03            # m, added to distance in the condition only: the sampled-data margin (>= 0)
      estimate_sigmas: 0      # k: the buffer grows by k EKF position standard deviations, k sqrt(lambda_max(P_pos)) (>= 0)
      rate: 1.0               # 1/s, double pole of the exponential CBF (> 0)
      soft: false             # true or false
      penalty: 1e4            # weight of the slack squared (> 0)
  solver:                     # the CBF filter's solver: affine conditions are solved exactly (a QP); where a condition
                              # is curved in an input (the glider's tail angle), a grid over that input then SLSQP
    weighting: unit           # the objective: unit, ||u - u_nom||^2, or box, each input's change divided by max|bound|
    grid: 48                  # intervals of the grid over each curved input, exact QP at each point (integer >= 1)
    max_evaluations: 200      # SLSQP's cap per polish (integer >= 1)
    tolerance: 1e-10          # SLSQP's relative step tolerance and its constraint tolerance per unit of the row (> 0)
    fallback_penalty: 1e6     # penalty on a given-up hard barrier's slack, in units of the row's size (> 0); on an
                              # infeasible sample observability barriers are given up first, min_range last

feedback: state               # position the controllers use: state (true) or output (the EKF's estimate)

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
