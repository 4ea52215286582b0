# Glider, the "brisk tracker" variant (docs/model/settings.md, "The brisk-tracker variant";
# not the paper's defaults): a tight course law (lookahead 1 m, k_eta 0.8), range noise 0.5 m,
# an initial estimate error of (1.2, -1.6) m and gamma 1.0. In the independent implementation
# (docs/model/settings.md, "Reference values") it produced output-feedback runaways without
# the barrier on 4 of 10 seeds. Case: feedback output, filter cbf.
schema_version: 1
name: table2_brisk/output_cbf
vehicle:
  type: glider
initial:
  estimate_offset: [1.2, -1.6]
noise:
  range_std: 0.5
controller:
  nominal: backstepping
  backstepping:
    lookahead: 1.0
    k_eta: 0.8
filter:
  type: cbf
  gamma: 1.0
feedback: output
