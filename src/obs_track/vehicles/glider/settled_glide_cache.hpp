#pragma once
// settle_glider (vehicles/glider/glider_model.hpp) is a pure function of the glider's parameters, its
// trim inputs and the settling time, and costs 30,000 RK4 steps with an SVD each (about 10 % of
// a glider run). Every run of a table, a Monte Carlo or a sweep with the same glider starts
// from the same glide, so the result is kept for the process: the same arguments give the very
// same state (the cache stores settle_glider's own result; nothing is approximated).

#include "obs_track/vehicles/glider/glider_model.hpp"

namespace obs_track {

// settle_glider(p, u, settle_time), computed once per distinct argument set in a process and
// then copied. Thread-safe (runs of a batch call it concurrently); keeps the last 16 sets.
GliderState settled_glide(const GliderParams& p, const GliderInput& u, double settle_time = 300.0);

}  // namespace obs_track
