# Table II's four glider cases in the setting where output feedback without the barrier runs
# away as in the paper's failed column: an initial estimation error of 3 m across the
# line of sight, (1.8, -2.4) m, range noise 0.5 m and a tight course law (lookahead 1 m,
# k_eta 0.5); every other setting is table2/'s (gamma 0.5, the triangle depth reference).
# scenarios/studies/glider_runaway.yaml sweeps the error and the noise. Case: feedback state, filter none.
schema_version: 1
name: table2_runaway/state_nocbf
vehicle:
  type: glider
initial:
  estimate_offset: [1.8, -2.4]
noise:
  range_std: 0.5
controller:
  nominal: backstepping
  backstepping:
    lookahead: 1.0
    k_eta: 0.5
filter:
  type: none
feedback: state
