// The covariance barrier's rates (estimation/heading_speed_covariance_model.hpp) by the
// hand-written forward mode against Eigen's AutoDiff through the whole Riccati rate, which they
// replaced: the same g', drift and gains to the bit, for the unicycle's 2-D range
// with 2 inputs and the AUV's 3-D range with 3, on random states, covariances and motions
// (zeros, a zero range and negative entries included), or the barrier's rows would move.

#include <catch2/catch.hpp>

#include "obs_track/estimation/heading_speed_covariance_model.hpp"
#include "test_support.hpp"

using namespace obs_track;

TEST_CASE("covariance rates: the hand-written forward mode matches AutoDiff to the bit", "[covariance][estimation]") {
  test::RandomPoints rng(15);
  int compared = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const bool auv = trial % 2 == 1;
    const int m = auv ? 3 : 2;
    HeadingSpeedEkfModel model;
    Eigen::Matrix4d L = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j <= i; ++j) L(i, j) = rng.uniform(-0.1, 0.1);
    model.Q = L * L.transpose();
    if (trial % 5 == 0) model.Q = Eigen::Matrix4d(model.Q.diagonal().asDiagonal());
    model.R = Eigen::Vector3d(rng.uniform(1e-4, 1), rng.uniform(1e-4, 1), rng.uniform(1e-4, 1));
    model.input_map = Eigen::MatrixXd::Zero(2, m);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < m; ++j)
        if (rng.uniform(0, 1) < 0.6) model.input_map(i, j) = rng.uniform(-2, 2);
    model.range_3d = auv;
    const HeadingSpeedCovarianceModel cov(model, rng.uniform(0.05, 0.5));

    Feedback fb;
    fb.state = Eigen::VectorXd(4);
    for (int i = 0; i < 4; ++i) fb.state[i] = rng.uniform(-5, 5);
    if (trial % 7 == 0) fb.state.head<2>().setZero();  // on the target: H's range row is zero
    if (trial % 11 == 0) fb.state[3] = 0.0;
    Eigen::Matrix4d B;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) B(i, j) = rng.uniform(-1, 1) * std::pow(10.0, rng.uniform(-3, 0));
    fb.covariance = B * B.transpose();
    if (trial % 3 == 0) fb.covariance = Eigen::MatrixXd(fb.covariance.diagonal().asDiagonal());
    RelativeMotion motion;
    motion.position = Eigen::Vector3d(fb.state[0], fb.state[1], auv ? rng.uniform(-3, 3) : 0.0);
    motion.velocity = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), auv ? rng.uniform(-0.5, 0.5) : 0.0);
    if (auv && trial % 4 != 1) {
      motion.velocity_gain = MotionGain::Zero(3, m);
      for (int j = 0; j < m; ++j) motion.velocity_gain(2, j) = rng.uniform(-1, 1);
    }
    const TraceRates want = cov.rates_autodiff(fb, motion);
    const TraceRates got = cov.rates(fb, motion);
    INFO("trial " << trial);
    REQUIRE(got.order == want.order);
    for (int i = 0; i < 3; ++i) REQUIRE(got.g[static_cast<std::size_t>(i)] == want.g[static_cast<std::size_t>(i)]);
    REQUIRE(got.drift == want.drift);
    REQUIRE(got.gain.size() == want.gain.size());
    for (Eigen::Index j = 0; j < want.gain.size(); ++j) REQUIRE(got.gain[j] == want.gain[j]);
    // Bit for bit, the sign of a zero included.
    REQUIRE(std::signbit(got.drift) == std::signbit(want.drift));
    for (Eigen::Index j = 0; j < want.gain.size(); ++j) REQUIRE(std::signbit(got.gain[j]) == std::signbit(want.gain[j]));
    ++compared;
  }
  CHECK(compared == 20000);
}
