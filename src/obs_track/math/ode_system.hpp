#pragma once
// What the integrator needs from a plant: the right-hand side with the input held, and
// optional event functions that end a segment early (e.g. the unicycle's speed reaching its
// bound), after which the plant switches mode and integration restarts.

namespace obs_track {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual void rhs(double t, const double* x, double* xdot) const = 0;

  virtual int event_count() const { return 0; }
  virtual void events(double /*t*/, const double* /*x*/, double* /*g*/) const {}
  // Called when an event fires; may change the plant's mode and edit the state in place.
  virtual void on_event(double /*t*/, double* /*x*/, const int* /*which*/) {}
  // Called at the start of every held-input segment, before integration.
  virtual void begin_segment(double /*t*/, double* /*x*/) {}
  // Called when a held-input segment ends (e.g. to re-orthonormalise a rotation matrix).
  virtual void end_segment(double /*t*/, double* /*x*/) {}
};

}  // namespace obs_track
