# Paper, Table III (optimisation vs constraint), column 3 of 4: "Optimize", gliding robotic
# fish: the observability MPC of paper Eq. 23 on the tail angle, with the backstepping's depth
# and pitch channels (vehicles/glider/glider_observability_mpc.hpp; docs/model/controllers.md, "Glider": N = 5,
# beta = 0.3), no CBF, output feedback. Every setting not written here takes the glider's
# default: docs/model/settings.md, "Glider"; configs/glider.yaml lists them all.
schema_version: 1
name: table3/glider_optimize
vehicle:
  type: glider
controller:
  nominal: observability_mpc
filter:
  type: none
feedback: output
