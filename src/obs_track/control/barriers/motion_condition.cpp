#include "obs_track/control/barriers/motion_condition.hpp"

#include <stdexcept>
#include <string>

namespace obs_track {

BarrierCondition motion_condition(const RelativeMotion& m, double value, double drift, const Eigen::Vector3d& w,
                                  const VelocityTerms& velocity) {
  const Eigen::Index nu = m.acceleration_gain.cols();
  BarrierCondition c;
  c.value = value;
  c.drift = drift + w.dot(m.acceleration);
  c.gain.resize(nu);
  // Column by column (each a 3-vector dot product), in the same order as the curvature below.
  for (Eigen::Index j = 0; j < nu; ++j) c.gain[j] = w.dot(Eigen::Vector3d(m.acceleration_gain.col(j)));
  bool curved = false;
  for (const Eigen::MatrixXd& C : m.acceleration_curvature) curved = curved || C.size() != 0;
  const bool moves_velocity = m.velocity_depends_on_input();
  if (moves_velocity) {
    const Eigen::Vector3d wv = velocity.linear + 2.0 * velocity.squared * m.velocity;
    c.gain += m.velocity_gain.transpose() * wv;
  }
  if (curved || (moves_velocity && velocity.squared != 0.0)) {
    c.curvature = Eigen::MatrixXd::Zero(nu, nu);
    for (Eigen::Index a = 0; a < nu; ++a)
      for (Eigen::Index b = 0; b < nu; ++b) {
        Eigen::Vector3d entries = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < 3; ++i)
          if (m.acceleration_curvature[i].size() != 0) entries[static_cast<Eigen::Index>(i)] = m.acceleration_curvature[i](a, b);
        c.curvature(a, b) = w.dot(entries);
      }
    if (moves_velocity && velocity.squared != 0.0)
      c.curvature += 2.0 * velocity.squared * (m.velocity_gain.transpose() * m.velocity_gain);
  }
  return c;
}

void require_input_free_horizontal_velocity(const RelativeMotion& m, const char* barrier) {
  if (m.velocity_gain.size() != 0 && !m.velocity_gain.topRows<2>().isZero(0.0))
    throw std::runtime_error(std::string("barrier ") + barrier +
                             ": the vehicle's horizontal relative velocity depends on the input; this barrier is "
                             "written for inputs that reach the horizontal motion through its acceleration only");
}

}  // namespace obs_track
