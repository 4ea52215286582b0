// The EKF's Joseph-form update and the unicycle EKF on cases with known answers.

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "obs_track/estimation/kalman.hpp"
#include "obs_track/vehicles/unicycle/unicycle_ekf.hpp"
#include "obs_track/vehicles/unicycle/unicycle.hpp"

using namespace obs_track;

TEST_CASE("Joseph update equals the scalar Kalman posterior", "[ekf]") {
  // Prior N(1, 4), measurement y = 3 with variance 1: posterior mean 1 + 4/5 * 2, variance 4/5.
  Belief b{Eigen::VectorXd::Constant(1, 1.0), Eigen::MatrixXd::Constant(1, 1, 4.0)};
  joseph_update(b, Eigen::VectorXd::Constant(1, 3.0 - 1.0), Eigen::MatrixXd::Identity(1, 1),
                Eigen::MatrixXd::Identity(1, 1));
  CHECK(b.mean[0] == Approx(1.0 + 0.8 * 2.0));
  CHECK(b.covariance(0, 0) == Approx(0.8));
}

TEST_CASE("Joseph update equals the standard form and stays symmetric", "[ekf]") {
  Eigen::MatrixXd P(3, 3);
  P << 2.0, 0.3, 0.1, 0.3, 1.0, 0.2, 0.1, 0.2, 0.5;
  Eigen::MatrixXd H(2, 3);
  H << 1.0, 0.5, 0.0, 0.0, 1.0, -1.0;
  const Eigen::MatrixXd R = Eigen::Vector2d(0.1, 0.3).asDiagonal();
  Belief b{Eigen::Vector3d(0.0, 0.0, 0.0), P};
  joseph_update(b, Eigen::Vector2d(1.0, -0.5), H, R);
  const Eigen::MatrixXd K = P * H.transpose() * (H * P * H.transpose() + R).inverse();
  CHECK((b.mean - K * Eigen::Vector2d(1.0, -0.5)).norm() < 1e-12);
  CHECK((b.covariance - (Eigen::MatrixXd::Identity(3, 3) - K * H) * P).norm() < 1e-12);
  CHECK((b.covariance - b.covariance.transpose()).norm() == 0.0);
}

TEST_CASE("unicycle EKF: a range update shrinks only the radial variance", "[ekf]") {
  // Target along +x at 3 m: the range measures x_r only. Radial variance 0.25 with range
  // variance 0.04 becomes 0.25 * 0.04 / 0.29; the cross-range variance is untouched.
  EkfParams p;
  p.initial_std = {0.5, 0.5, 0.05, 0.02};
  p.measurement_std = {0.2, 0.02, 0.01};
  UnicycleEkf ekf(p, 0.3, Eigen::Vector4d(3.0, 0.0, 0.0, 0.1));
  ekf.update(Eigen::Vector3d(3.1, 0.0, 0.1));
  const Belief& b = ekf.belief();
  CHECK(b.covariance(0, 0) == Approx(0.25 * 0.04 / 0.29));
  CHECK(b.covariance(1, 1) == Approx(0.25));
  CHECK(b.mean[0] == Approx(3.0 + 0.25 / 0.29 * 0.1));
  CHECK(b.mean[1] == Approx(0.0).margin(1e-15));
}

TEST_CASE("unicycle EKF prediction is the exact step minus the target displacement", "[ekf]") {
  EkfParams p;
  UnicycleEkf ekf(p, 0.3, Eigen::Vector4d(2.0, 1.0, 0.3, 0.2));
  TargetState now{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  TargetState next{Eigen::Vector2d(0.05, -0.02), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const Eigen::Vector2d u(0.1, 0.4);
  ekf.predict(u, 0.2, now, next);
  Eigen::Vector4d expected = unicycle_step<double>(Eigen::Vector4d(2.0, 1.0, 0.3, 0.2), u[0], u[1], 0.2, 0.3);
  expected.head<2>() -= next.position;
  CHECK((ekf.belief().mean - expected).norm() < 1e-14);

  // The AutoDiff Jacobian against central differences of the step.
  const Eigen::Vector4d s0(2.0, 1.0, 0.3, 0.2);
  Eigen::Matrix4d F;
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[j] = 1e-6;
    F.col(j) = (unicycle_step<double>(s0 + e, u[0], u[1], 0.2, 0.3) - unicycle_step<double>(s0 - e, u[0], u[1], 0.2, 0.3)) / 2e-6;
  }
  const Eigen::Matrix4d P0 = Eigen::Vector4d(0.25, 0.25, 0.0025, 0.0004).asDiagonal();
  const Eigen::Matrix4d Q = Eigen::Vector4d(9e-6, 9e-6, 1e-4, 2.5e-5).asDiagonal();
  CHECK((ekf.belief().covariance - (F * P0 * F.transpose() + Q)).norm() < 1e-9);
}
