#include "obs_track/sim/fault_injection.hpp"

#include <limits>

namespace obs_track {

namespace {

class NonFiniteDerivativeFrom final : public OdeSystem {
 public:
  NonFiniteDerivativeFrom(OdeSystem& plant, double from) : plant_(plant), from_(from) {}

  int size() const override { return plant_.size(); }
  void rhs(double t, const double* x, double* xdot) const override {
    plant_.rhs(t, x, xdot);
    if (t >= from_) xdot[0] = std::numeric_limits<double>::quiet_NaN();
  }
  int event_count() const override { return plant_.event_count(); }
  void events(double t, const double* x, double* g) const override { plant_.events(t, x, g); }
  void on_event(double t, double* x, const int* which) override { plant_.on_event(t, x, which); }
  void begin_segment(double t, double* x) override { plant_.begin_segment(t, x); }
  void end_segment(double t, double* x) override { plant_.end_segment(t, x); }

 private:
  OdeSystem& plant_;
  double from_;
};

}  // namespace

OdeSystem& with_injected_faults(OdeSystem& plant, const FaultInjection& fault, std::unique_ptr<OdeSystem>& holder) {
  if (!fault.nonfinite_derivative_at) return plant;
  holder = std::make_unique<NonFiniteDerivativeFrom>(plant, *fault.nonfinite_derivative_at);
  return *holder;
}

}  // namespace obs_track
