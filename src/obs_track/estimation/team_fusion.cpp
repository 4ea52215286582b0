#include "obs_track/estimation/team_fusion.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

namespace obs_track {

namespace {

Eigen::MatrixXd information(const Belief& b) {
  const Eigen::Index n = b.covariance.rows();
  return b.covariance.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
}

// The moment form of (z, Omega), symmetrised.
Belief from_information(const Eigen::MatrixXd& omega, const Eigen::VectorXd& z) {
  Belief out;
  const Eigen::Index n = omega.rows();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(omega);
  out.covariance = ldlt.solve(Eigen::MatrixXd::Identity(n, n));
  out.covariance = (0.5 * (out.covariance + out.covariance.transpose())).eval();
  out.mean = ldlt.solve(z);
  return out;
}

// log det of w Omega_a + (1 - w) Omega_b: covariance intersection maximises it (det of the
// fused covariance least).
double log_det_information(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double w) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(w * a + (1.0 - w) * b);
  return ldlt.vectorD().array().log().sum();
}

void check(const std::vector<const Belief*>& estimates) {
  if (estimates.empty()) throw std::invalid_argument("team fusion: no estimate to fuse");
}

}  // namespace

Belief average_information(const std::vector<const Belief*>& estimates) {
  check(estimates);
  const Eigen::Index n = estimates.front()->mean.size();
  Eigen::MatrixXd omega = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (const Belief* b : estimates) {
    const Eigen::MatrixXd o = information(*b);
    omega += o;
    z += o * b->mean;
  }
  const double scale = 1.0 / static_cast<double>(estimates.size());
  return from_information(scale * omega, scale * z);
}

double covariance_intersection_weight(const Belief& a, const Belief& b) {
  const Eigen::MatrixXd oa = information(a), ob = information(b);
  // log det is concave in w: a golden-section search on [0, 1] finds its maximum.
  constexpr double kGolden = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = log_det_information(oa, ob, x1), f2 = log_det_information(oa, ob, x2);
  for (int i = 0; i < 60 && hi - lo > 1e-10; ++i) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = log_det_information(oa, ob, x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = log_det_information(oa, ob, x1);
    }
  }
  const double w = 0.5 * (lo + hi);
  // The ends are candidates too: one estimate may hold all the other has.
  const double fw = log_det_information(oa, ob, w);
  if (log_det_information(oa, ob, 1.0) >= fw) return 1.0;
  if (log_det_information(oa, ob, 0.0) >= fw) return 0.0;
  return w;
}

Belief covariance_intersection(const std::vector<const Belief*>& estimates) {
  check(estimates);
  Belief fused = *estimates.front();
  for (std::size_t i = 1; i < estimates.size(); ++i) {
    const Belief& other = *estimates[i];
    const double w = covariance_intersection_weight(fused, other);
    const Eigen::MatrixXd oa = information(fused), ob = information(other);
    fused = from_information(w * oa + (1.0 - w) * ob, w * (oa * fused.mean) + (1.0 - w) * (ob * other.mean));
  }
  return fused;
}

}  // namespace obs_track
