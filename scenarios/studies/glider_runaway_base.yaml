# Base scenario of the glider runaway study (scenarios/studies/glider_runaway.yaml): Table II's
# glider under output feedback with a tight course law, lookahead 1 m and k_eta 0.5 (the
# setting in which the paper's failure mode shows: with a large initial estimation error
# across the line of sight the glider closes radially, never observes that error, passes the
# target with the estimate on the mirror side and flies away). The sweep varies the initial
# estimation error, the range noise, the barrier and the depth reference; every other setting
# is the glider's default (configs/glider.yaml), gamma 0.5 included.
schema_version: 1
name: glider_runaway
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
feedback: output
