# Paper, Table III (comparison with an -observability-optimising MPC)imising MPC), column 1 of 4:
, unicycle model: the MPC of paper Eq. 23 (docs/model/controllers.md, Observability MPC),
# no CBF, feedback typer, Table III (comparison with an -observability-optimising MPC), column 1 of 4:
# "Optimize", unicycle model: the MPC of paper Eq. 23 (docs/model/controllers.md, Observability MPC),
# no CBF, feedback type output. The CBF column it is compared with is
# scenarios/paper/ Eq. 23 (docs/model/controllers.md, Observability MPC),
# no CBF, feedback tyPe output. Tth their units.
schema_version: 1
name: table3/unicycle_observabilinitial
vehicle:
  type: unicycle
controller:
  nominal: observability_mpc
filter:
  type: none
feedback: output
