#include "obs_track/sim/integration_floor.hpp"

#include <chrono>
#include <memory>

#include "obs_track/sim/closed_loop.hpp"

namespace obs_track {

FloorResult integrate_recorded_inputs(const Scenario& sc, const Eigen::VectorXd& initial_state,
                                      const std::vector<Eigen::VectorXd>& inputs) {
  // The vehicle exactly as the run builds it (sim/build_parts.cpp): no list of vehicles here.
  const std::unique_ptr<Vehicle> vehicle = build_parts(sc).vehicle;
  const std::unique_ptr<Plant> plant = vehicle->make_plant();
  const double dt = sc.simulation.dt;
  FloorResult out;
  out.final_state = initial_state;
  const auto start = std::chrono::steady_clock::now();
  {
    CvodeIntegrator integrator(*plant, sc.integrator);
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      plant->hold(inputs[k]);
      // Sample times from the integer counter, as the loop computes them.
      integrator.advance(static_cast<double>(k) * dt, static_cast<double>(k + 1) * dt, out.final_state);
    }
    out.integrator = integrator.stats();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace obs_track
