#pragma once
// How hard the glider can shed speed along its path (the stopping_distance barrier's a_b,
// Vehicle::braking_deceleration; docs/model/barriers.md, "Stopping distance").
//
// The glider has no brake: it slows by reversing its buoyancy (m0) and moving mass (r_p1),
// and turns off its line by the tail (delta). Its deceleration is therefore not a parameter
// but a property of the model, measured here by simulating it: from a steady glide, hold a
// braking input at its limits and integrate until the velocity along the glide's initial
// direction e has fallen to zero; the distance covered along e is the stopping distance D and
// the equivalent constant deceleration is a = V0^2 / (2 D) (the a for which V0^2 / (2 a) = D).
// Of the braking inputs tried the best (the shortest D) counts; of the glides the worst.

#include <vector>

#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_params.hpp"

namespace obs_track {

struct GliderBrakingRun {
  GliderInput glide;   // the steady glide's inputs
  GliderInput brake;   // the braking input held from t = 0
  double speed = 0.0;     // V0, m/s
  double distance = 0.0;  // D, m along e until e . (R v) <= 0 (or the horizon)
  double time = 0.0;      // s until then
  bool stopped = false;   // false: the horizon came first (D is then a lower bound)
  double deceleration() const { return speed * speed / (2.0 * distance); }
};

// One braking run from the settled glide of `glide`, the plant (with its actuator slew limits
// where on) holding `brake`, RK4 at 0.01 s up to `horizon` s.
GliderBrakingRun simulate_glider_braking(const GliderParams& p, const GliderInput& glide, const GliderInput& brake,
                                         double horizon = 60.0);

// Every run of the measurement: the glides m0 in {+-0.03, +-0.06, +-m0_max} kg (r_p1 with
// m0's sign, a sixth of m0 in metres), each braked by m0 and r_p1 reversed to their limits with
// the tail at 0 or its limit.
std::vector<GliderBrakingRun> glider_braking_runs(const GliderParams& p);

// a_b: the worst glide's best braking deceleration, m/s^2 (cached per GliderParams).
double glider_braking_deceleration(const GliderParams& p);

}  // namespace obs_track
