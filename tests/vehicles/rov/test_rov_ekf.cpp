// The ROV's EKF (vehicles/rov/rov_ekf.hpp): its range model with the known depth difference and
// the DVL's velocity rows, its prediction against the plant's exact step, and its convergence
// and consistency on a noisy run.

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <cmath>

#include "obs_track/math/gaussian.hpp"
#include "obs_track/targets/circle.hpp"
#include "obs_track/vehicles/rov/rov.hpp"
#include "obs_track/vehicles/rov/rov_ekf.hpp"

using namespace obs_track;

TEST_CASE("ROV EKF: the 3D range and the DVL update the belief as the model says", "[rov][ekf]") {
  // Target 3 m along +x and 4 m above: range 5, d range / d x_r = 3/5. With P_xx = 0.25 and the
  // range's variance 0.04 + (4/5)^2 0.02^2 (the depth sensor's share), the posterior P_xx is
  // 0.25 - (0.25 * 0.6)^2 / (0.6^2 * 0.25 + R); the DVL's rows update u and v on their own
  // (P0 diagonal): u's posterior variance 1 / (1 / 0.02^2 + 1 / 0.01^2).
  RovEkfParams p;
  p.initial_std = {0.5, 0.5, 0.02, 0.02};
  p.measurement_std = {0.2, 0.02, 0.01};
  RovEkf ekf(p, RovParams{}, Eigen::Vector4d(3.0, 0.0, 0.1, 0.0), 0.0, 1.0);
  Eigen::VectorXd y(7);
  y << 5.06, 5.0, 0.0, 0.0, 0.11, -0.01, 0.0;  // depth 5 m, target at 1 m: dz = 4
  ekf.update(y);
  const double R = 0.04 + 0.64 * 0.0004;
  const double S = 0.36 * 0.25 + R;
  const Belief& b = ekf.belief();
  CHECK(b.covariance(0, 0) == Approx(0.25 - 0.25 * 0.25 * 0.36 / S));
  CHECK(b.covariance(1, 1) == Approx(0.25));
  CHECK(b.mean[0] == Approx(3.0 + 0.25 * 0.6 / S * 0.06));
  CHECK(b.mean[1] == Approx(0.0).margin(1e-15));
  const double pv = 1.0 / (1.0 / 0.0004 + 1.0 / 0.0001);
  CHECK(b.covariance(2, 2) == Approx(pv));
  CHECK(b.mean[2] == Approx(0.1 + pv / 0.0001 * 0.01));
  CHECK(b.mean[3] == Approx(-pv / 0.0001 * 0.01));
}

TEST_CASE("ROV EKF prediction is the plant's exact step minus the target's displacement", "[rov][ekf]") {
  const RovParams params;
  RovEkf ekf(RovEkfParams{}, params, Eigen::Vector4d(2.0, 1.0, 0.3, -0.1), 0.0, 0.0);
  // An update fixes the heading and yaw rate the prediction uses (and moves the mean a little:
  // the prediction below starts from the updated mean).
  Eigen::Matrix<double, 8, 1> x;
  x << 2.0, 1.0, 1.5, 0.4, 0.3, -0.1, 0.05, 0.3;
  TargetState now{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  TargetState next{Eigen::Vector2d(0.05, -0.02), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  Rov rov(params);
  ekf.update(rov.measure(x, now));
  const Eigen::Vector4d before = ekf.belief().mean;
  x.head<2>() = before.head<2>();
  x.segment<2>(4) = before.tail<2>();
  const Eigen::Vector4d u(0.8, -0.3, 0.2, -0.6);
  ekf.predict(u, 0.2, now, next);
  const Eigen::Matrix<double, 8, 1> stepped = rov_step(params, x, u, 0.2);
  Eigen::Vector4d expected(stepped[0] - next.position.x(), stepped[1] - next.position.y(), stepped[4], stepped[5]);
  CHECK((ekf.belief().mean - expected).norm() < 1e-14);
  // The predicted relative velocity uses the predicted heading.
  const RelativeKinematics k = ekf.relative_kinematics(next);
  const Eigen::Vector2d world(stepped[4] * std::cos(stepped[3]) - stepped[5] * std::sin(stepped[3]),
                              stepped[4] * std::sin(stepped[3]) + stepped[5] * std::cos(stepped[3]));
  CHECK((k.velocity - world).norm() < 1e-14);
}

TEST_CASE("ROV EKF converges on a noisy run at a depth offset, consistently", "[rov][ekf]") {
  // The ROV sways around a target moving on a circle, 1 m below it, under a turning heading,
  // measuring with the default noise. Started 1 m off in position, the EKF's position error over
  // the last 60 s of 120 s is a small fraction of that, and within its own standard deviations.
  const RovParams params;
  Rov rov(params);
  const RovNoiseParams noise;
  const RovEkfParams ekf_params;
  const Circle target(CircleParams{{0.0, 0.0}, 3.0, 200.0, 0.0, false, 1.0});
  const double dt = 0.2;
  Eigen::Matrix<double, 8, 1> x;
  x << 4.0, 1.0, 2.0, 0.5, 0.2, 0.0, 0.0, 0.0;
  TargetState tg = target.at(0.0);
  const Eigen::Vector2d rel0 = x.head<2>() - tg.position;
  RovEkf ekf(ekf_params, params, Eigen::Vector4d(rel0.x() + 0.6, rel0.y() - 0.8, x[4], x[5]), x[3], tg.depth);
  GaussianStream gauss(7);
  Eigen::VectorXd stds(7);
  stds << noise.range_std, noise.depth_std, noise.heading_std, noise.yaw_rate_std, noise.velocity_std,
      noise.velocity_std, noise.velocity_std;
  const Eigen::Vector4d u(0.2, 0.25, 0.0, 0.1);  // surge and sway on a slowly turning heading
  double sum_sq = 0.0, sum_nees = 0.0;
  int counted = 0;
  for (int k = 0; k <= 600; ++k) {
    const double t = k * dt;
    tg = target.at(t);
    Eigen::VectorXd y = rov.measure(x, tg);
    for (int i = 0; i < 7; ++i) y[i] += stds[i] * gauss.next();
    ekf.update(y);
    if (t >= 60.0) {
      const Eigen::Vector2d e = ekf.relative_position() - (x.head<2>() - tg.position);
      const Eigen::Matrix2d P = ekf.belief().covariance.topLeftCorner<2, 2>();
      sum_sq += e.squaredNorm();
      sum_nees += e.dot(P.ldlt().solve(e));
      ++counted;
    }
    const TargetState next = target.at(t + dt);
    x = rov_step(params, x, u, dt);
    ekf.predict(u, dt, tg, next);
  }
  const double rms = std::sqrt(sum_sq / counted);
  INFO("rms position error " << rms << " m, mean NEES " << sum_nees / counted);
  CHECK(rms < 0.15);
  CHECK(sum_nees / counted < 4.0);  // 2 degrees of freedom: about 2 if consistent
}

TEST_CASE("ROV EKF: under velocity_feedback estimated its surge and sway reach the controllers", "[rov][ekf]") {
  // The estimator fills the controllers' state (Estimator::controller_state): by default the
  // vehicle's layout from the estimated position and the DVL's measured u, v; with `estimated`,
  // the EKF's u, v instead, the rest unchanged.
  RovEkfParams p;
  const Rov rov{RovParams{}};
  Eigen::VectorXd y(7);
  y << 5.06, 5.0, 0.3, 0.01, 0.11, -0.01, 0.02;
  RovEkf measured(p, RovParams{}, Eigen::Vector4d(3.0, 0.5, 0.1, 0.0), 0.3, 1.0);
  measured.update(y);
  const Eigen::VectorXd m = measured.controller_state(rov, y);
  CHECK(m == rov.feedback_state(measured.relative_position(), y));
  CHECK(m[RovFeedbackIndex::u] == y[RovMeasurementIndex::u]);

  p.velocity_feedback = VelocityFeedback::estimated;
  RovEkf estimated(p, RovParams{}, Eigen::Vector4d(3.0, 0.5, 0.1, 0.0), 0.3, 1.0);
  estimated.update(y);
  const Eigen::VectorXd e = estimated.controller_state(rov, y);
  CHECK(e[RovFeedbackIndex::u] == estimated.belief().mean[2]);
  CHECK(e[RovFeedbackIndex::v] == estimated.belief().mean[3]);
  CHECK(e[RovFeedbackIndex::u] != y[RovMeasurementIndex::u]);  // the update moved it off the DVL's
  for (int i : {int(RovFeedbackIndex::x_r), int(RovFeedbackIndex::y_r), int(RovFeedbackIndex::psi),
                int(RovFeedbackIndex::w), int(RovFeedbackIndex::r), int(RovFeedbackIndex::z)})
    CHECK(e[i] == m[i]);
}
