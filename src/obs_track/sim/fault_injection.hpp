#pragma once
// The scenario's `fault` testing aid (FaultInjection) applied to the ODE the integrator sees:
// a wrapper that passes everything through to the plant and, from the given time on, returns
// NaN derivatives, as a model with a division by zero would. It exists so that tests can check
// end to end that such a failure is reported with its time, state and CVODE's message and that
// nothing that looks like a result is written.

#include <memory>

#include "obs_track/sim/fault_injection_params.hpp"
#include "obs_track/math/ode_system.hpp"

namespace obs_track {

// `plant` itself when no fault is set; otherwise a wrapper around it, owned by `holder`.
OdeSystem& with_injected_faults(OdeSystem& plant, const FaultInjection& fault, std::unique_ptr<OdeSystem>& holder);

}  // namespace obs_track
