// The update with a range to a teammate (estimation/teammate_range_update.hpp): with the teammate
// known exactly both rules are the plain range update; the independent rule is overconfident when
// the two estimates' errors are correlated, split covariance intersection is not, whatever their
// correlation; a teammate no better placed than the tracker leaves split CI's belief alone.

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "obs_track/estimation/teammate_range_update.hpp"

using namespace obs_track;

namespace {

// A 3-state belief (relative position, heading) whose position the teammate range reads.
Belief prior(const Eigen::Matrix2d& position_covariance) {
  Belief b;
  b.mean = Eigen::Vector3d(12.0, -5.0, 0.3);
  b.covariance = Eigen::Matrix3d::Zero();
  b.covariance.topLeftCorner<2, 2>() = position_covariance;
  b.covariance(2, 2) = 0.01;
  b.covariance(0, 2) = b.covariance(2, 0) = 0.02;
  return b;
}

TeammateRange range_to(const Eigen::Vector2d& teammate, const Eigen::Matrix2d& covariance, TeammateRangeRule rule) {
  TeammateRange r;
  r.teammate_relative = teammate;
  r.teammate_covariance = covariance;
  r.variance = 0.25;
  r.depth_offset = 3.0;
  r.rule = rule;
  // 1 m longer than the estimates say: the innovation is not 0, so the gain can be read back.
  r.range = std::hypot((prior(Eigen::Matrix2d::Identity()).mean.head<2>() - teammate).norm(), 3.0) + 1.0;
  return r;
}

// The least eigenvalue of a symmetric matrix.
double least_eigenvalue(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff();
}

// The true error covariance after the update whose gain K is read from the mean's step, when the
// tracker's position error e (covariance P) and the teammate's e_j (covariance P_j) have the
// cross-covariance C: e+ = (I - K H) e + K g^T e_j + K v (the linearised range, v the range noise).
Eigen::MatrixXd true_posterior(const Belief& before, const Belief& after, const TeammateRange& r,
                               const Eigen::Matrix2d& cross) {
  const Eigen::Vector2d d = before.mean.head<2>() - r.teammate_relative;
  const double rho = std::sqrt(d.squaredNorm() + r.depth_offset * r.depth_offset);
  const Eigen::Vector2d g = d / rho;
  const double innovation = r.range - rho;
  const Eigen::VectorXd K = (after.mean - before.mean) / innovation;
  const Eigen::Index n = before.mean.size();
  Eigen::RowVectorXd H = Eigen::RowVectorXd::Zero(n);
  H.head<2>() = g.transpose();
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - K * H;
  // Cov(e, g^T e_j): only the position rows of e correlate with e_j.
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  c.head<2>() = cross * g;
  const double teammate = g.dot(r.teammate_covariance * g);
  return A * before.covariance * A.transpose() + K * (teammate + r.variance) * K.transpose() +
         A * c * K.transpose() + K * c.transpose() * A.transpose();
}

}  // namespace

TEST_CASE("teammate range: a teammate known exactly gives the plain range update under both rules", "[estimation][team]") {
  const Eigen::Matrix2d P = Eigen::Vector2d(4.0, 1.0).asDiagonal();
  const Eigen::Vector2d teammate(-3.0, 2.0);
  Belief a = prior(P), b = prior(P), plain = prior(P);
  teammate_range_update(a, range_to(teammate, Eigen::Matrix2d::Zero(), TeammateRangeRule::independent));
  teammate_range_update(b, range_to(teammate, Eigen::Matrix2d::Zero(), TeammateRangeRule::split_covariance_intersection));
  // The plain update with a beacon at the teammate's place.
  const TeammateRange r = range_to(teammate, Eigen::Matrix2d::Zero(), TeammateRangeRule::independent);
  const Eigen::Vector2d d = plain.mean.head<2>() - teammate;
  const double rho = std::sqrt(d.squaredNorm() + 9.0);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(1, 3);
  H.block<1, 2>(0, 0) = (d / rho).transpose();
  measurement_update(plain, Eigen::VectorXd::Constant(1, r.range - rho), H, Eigen::MatrixXd::Constant(1, 1, 0.25),
                     RangeUpdate{});
  CHECK(a.mean == plain.mean);
  CHECK(a.covariance == plain.covariance);
  CHECK(b.mean == plain.mean);
  CHECK(b.covariance == plain.covariance);
}

TEST_CASE("teammate range: split covariance intersection stays consistent whatever the correlation, "
          "the independent rule does not",
          "[estimation][team]") {
  // A tracker that has drifted along its line of sight to the teammate (its variance there 25 m^2)
  // and a teammate that knows its position to 0.5 m^2.
  const Eigen::Matrix2d P = Eigen::Vector2d(25.0, 2.0).asDiagonal();
  const Eigen::Matrix2d Pj = Eigen::Vector2d(0.5, 0.5).asDiagonal();
  const Eigen::Vector2d teammate(-3.0, -5.0);  // along x from the tracker's estimate
  const Eigen::Matrix2d root_p = P.cwiseSqrt(), root_pj = Pj.cwiseSqrt();
  double independent_least = 1.0, split_least = 1.0;
  for (double rho : {-0.9, -0.5, 0.0, 0.5, 0.9}) {
    INFO("correlation " << rho);
    const Eigen::Matrix2d cross = rho * root_p * root_pj;  // with the heading row, a valid joint covariance
    for (TeammateRangeRule rule : kTeammateRangeRules) {
      const Belief before = prior(P);
      Belief after = before;
      const TeammateRange r = range_to(teammate, Pj, rule);
      teammate_range_update(after, r);
      const double least = least_eigenvalue(after.covariance - true_posterior(before, after, r, cross));
      if (rule == TeammateRangeRule::independent) independent_least = std::min(independent_least, least);
      else split_least = std::min(split_least, least);
      // Either way the position along the line of sight is better known than before.
      CHECK(after.covariance(0, 0) < 0.5 * before.covariance(0, 0));
    }
  }
  CHECK(split_least >= -1e-12);        // reported covariance >= true one: consistent
  CHECK(independent_least < -1e-3);    // the test can fail: the plain update is overconfident
}

TEST_CASE("teammate range: split CI leaves the belief alone when the teammate is no better placed", "[estimation][team]") {
  const Eigen::Matrix2d P = Eigen::Vector2d(0.5, 0.5).asDiagonal();
  Belief b = prior(P);
  const Belief before = b;
  const UpdateReport report =
      teammate_range_update(b, range_to(Eigen::Vector2d(-3.0, -5.0), P, TeammateRangeRule::split_covariance_intersection));
  CHECK(report.dof == 0);
  CHECK(b.mean == before.mean);
  CHECK(b.covariance == before.covariance);
  // The independent rule updates, as if the teammate's error were its own.
  Belief c = prior(P);
  CHECK(teammate_range_update(c, range_to(Eigen::Vector2d(-3.0, -5.0), P, TeammateRangeRule::independent)).dof == 1);
  CHECK(c.covariance(0, 0) < before.covariance(0, 0));
}
