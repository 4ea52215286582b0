// The AUV's EKF (vehicles/auv/auv_ekf.hpp): its range model with the known depth difference,
// its prediction, and its convergence on a noisy run.

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <cmath>

#include "obs_track/math/gaussian.hpp"
#include "obs_track/targets/circle.hpp"
#include "obs_track/vehicles/auv/auv.hpp"
#include "obs_track/vehicles/auv/auv_ekf.hpp"

using namespace obs_track;

TEST_CASE("AUV EKF: the 3D range updates the radial variance as its model says", "[auv][ekf]") {
  // Target 3 m along +x and 4 m above: range 5, d range / d x_r = 3/5. With P_xx = 0.25 and the
  // range's variance 0.04 + (4/5)^2 0.02^2 (the depth sensor's share), the posterior P_xx is
  // 0.25 - (0.25 * 0.6)^2 / (0.6^2 * 0.25 + R).
  AuvEkfParams p;
  p.initial_std = {0.5, 0.5, 0.05, 0.02};
  p.measurement_std = {0.2, 0.02, 0.02, 0.01};
  AuvEkf ekf(p, 0.5, Eigen::Vector4d(3.0, 0.0, 0.0, 0.1), 1.0);
  Eigen::Vector4d y(5.06, 5.0, 0.0, 0.1);  // depth 5 m, target at 1 m: dz = 4
  ekf.update(y);
  const double R = 0.04 + 0.64 * 0.0004;
  const double S = 0.36 * 0.25 + R;
  const Belief& b = ekf.belief();
  CHECK(b.covariance(0, 0) == Approx(0.25 - 0.25 * 0.25 * 0.36 / S));
  CHECK(b.covariance(1, 1) == Approx(0.25));
  CHECK(b.mean[0] == Approx(3.0 + 0.25 * 0.6 / S * 0.06));
  CHECK(b.mean[1] == Approx(0.0).margin(1e-15));
}

TEST_CASE("AUV EKF prediction is the unicycle's exact step minus the target displacement", "[auv][ekf]") {
  AuvEkfParams p;
  AuvEkf ekf(p, 0.5, Eigen::Vector4d(2.0, 1.0, 0.3, 0.2), 0.0);
  TargetState now{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  TargetState next{Eigen::Vector2d(0.05, -0.02), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  const Eigen::Vector3d u(0.1, 0.4, -0.2);  // the heave rate moves none of the EKF's state
  ekf.predict(u, 0.2, now, next);
  Eigen::Vector4d expected = unicycle_step<double>(Eigen::Vector4d(2.0, 1.0, 0.3, 0.2), u[0], u[1], 0.2, 0.5);
  expected.head<2>() -= next.position;
  CHECK((ekf.belief().mean - expected).norm() < 1e-14);
}

TEST_CASE("AUV EKF converges on a noisy run at a depth offset", "[auv][ekf]") {
  // The AUV circles at 0.3 m/s, 1 m below a target that moves on a circle, and measures with the
  // default noise. Started 1 m off in position, the EKF's position error over the last 60 s of
  // 120 s is a small fraction of that, and within a few of its own standard deviations.
  const AuvParams params;
  Auv auv(params);
  const AuvNoiseParams noise;
  const AuvEkfParams ekf_params;
  const Circle target(CircleParams{{0.0, 0.0}, 3.0, 200.0, 0.0, false, 1.0});
  const double dt = 0.2;
  Eigen::Matrix<double, 5, 1> x;
  x << 4.0, 1.0, 2.0, 0.5, 0.3;
  TargetState tg = target.at(0.0);
  const Eigen::Vector2d rel0 = x.head<2>() - tg.position;
  AuvEkf ekf(ekf_params, params.speed_max, Eigen::Vector4d(rel0.x() + 0.6, rel0.y() - 0.8, x[3], x[4]), tg.depth);
  GaussianStream gauss(7);
  const Eigen::Vector4d stds(noise.range_std, noise.depth_std, noise.heading_std, noise.speed_std);
  const Eigen::Vector3d u(0.0, 0.15, 0.0);  // a steady turn: the line of sight keeps turning
  double sum_sq = 0.0, sum_nees = 0.0;
  int counted = 0;
  for (int k = 0; k <= 600; ++k) {
    const double t = k * dt;
    tg = target.at(t);
    Eigen::VectorXd y = auv.measure(x, tg);
    for (int i = 0; i < 4; ++i) y[i] += stds[i] * gauss.next();
    ekf.update(y);
    if (t >= 60.0) {
      const Eigen::Vector2d e = ekf.relative_position() - (x.head<2>() - tg.position);
      const Eigen::Matrix2d P = ekf.belief().covariance.topLeftCorner<2, 2>();
      sum_sq += e.squaredNorm();
      sum_nees += e.dot(P.ldlt().solve(e));
      ++counted;
    }
    const TargetState next = target.at(t + dt);
    x = auv_step<double>(x, u[0], u[1], u[2], dt, params.speed_max);
    ekf.predict(u, dt, tg, next);
  }
  const double rms = std::sqrt(sum_sq / counted);
  INFO("rms position error " << rms << " m, mean NEES " << sum_nees / counted);
  CHECK(rms < 0.15);
  CHECK(sum_nees / counted < 4.0);  // 2 degrees of freedom: about 2 if consistent
}
