#include "obs_track/report/paper_claims.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {

namespace {

const double kInitialTrackingError = std::sqrt(10.0);  // |(3, 1)| m, docs/model/settings.md, "Unicycle"

bool within_factor(double value, double reference, double factor) {
  return value <= factor * reference && value * factor >= reference;
}

}  // namespace

namespace table1_checks {

bool on_fails(const TableCases& c) {
  for (const RunMetrics* other : {&c.sn, &c.sc, &c.oc}) {
    if (c.on.track_err_mean_m < 3.0 * other->track_err_mean_m) return false;
    if (c.on.est_err_mean_m < 3.0 * other->est_err_mean_m) return false;
  }
  return c.on.est_err_max_m >= kInitialTrackingError;
}

bool oc_like_sc(const TableCases& c) {
  return within_factor(c.oc.track_err_mean_m, c.sc.track_err_mean_m, 1.5) &&
         within_factor(c.oc.est_err_mean_m, c.sc.est_err_mean_m, 1.5) &&
         c.oc.track_err_max_m <= 1.05 * kInitialTrackingError;
}

bool score_order(const TableCases& c) {
  return std::min(c.sc.obs_score_s, c.oc.obs_score_s) > c.sn.obs_score_s && c.sn.obs_score_s > c.on.obs_score_s;
}

bool sn_tracks_best(const TableCases& c) {
  return c.sn.track_err_mean_m < std::min({c.on.track_err_mean_m, c.sc.track_err_mean_m, c.oc.track_err_mean_m});
}

bool oc_estimates_as_sn(const TableCases& c) { return c.oc.est_err_mean_m <= c.sn.est_err_mean_m; }

}  // namespace table1_checks

namespace {

bool g1(const TableCases& c) {
  for (const RunMetrics* other : {&c.sn, &c.sc, &c.oc}) {
    if (c.on.obs_score_s >= other->obs_score_s) return false;
    if (c.on.track_err_max_m <= other->track_err_max_m) return false;
    if (c.on.est_err_max_m <= other->est_err_max_m) return false;
  }
  return true;
}

bool g2(const TableCases& c) {
  return within_factor(c.oc.track_err_mean_m, c.sc.track_err_mean_m, 1.5) &&
         within_factor(c.oc.est_err_mean_m, c.sc.est_err_mean_m, 1.5) &&
         within_factor(c.oc.obs_score_s, c.sc.obs_score_s, 1.5);
}

// G3 is the tracking half only: the paper's Table II itself has SC's mean estimation error
// (0.13 m) below SN's (0.14 m), so "SN lowest" on estimation is not a claim it makes. The
// estimation ranking is reported beside it (g3_estimation), under its own name.
bool g3(const TableCases& c) {
  for (const RunMetrics* other : {&c.on, &c.sc, &c.oc})
    if (c.sn.track_err_mean_m >= other->track_err_mean_m) return false;
  return true;
}

bool g3_estimation(const TableCases& c) {
  for (const RunMetrics* other : {&c.on, &c.sc, &c.oc})
    if (c.sn.est_err_mean_m >= other->est_err_mean_m) return false;
  return true;
}

bool t_est_max(const ComparisonCases& c) { return c.cbf.est_err_max_m < c.optimize.est_err_max_m; }
bool t_est_mean(const ComparisonCases& c) { return c.cbf.est_err_mean_m < c.optimize.est_err_mean_m; }
bool t_track_max(const ComparisonCases& c) { return c.cbf.track_err_max_m < c.optimize.track_err_max_m; }
bool t_track_mean(const ComparisonCases& c) { return c.cbf.track_err_mean_m < c.optimize.track_err_mean_m; }
bool t_score(const ComparisonCases& c) { return c.cbf.obs_score_s > c.optimize.obs_score_s; }
bool t_all(const ComparisonCases& c) {
  return t_est_max(c) && t_est_mean(c) && t_track_max(c) && t_track_mean(c) && t_score(c);
}

}  // namespace

const std::vector<Claim>& table1_claims() {
  static const std::vector<Claim> claims{{
      {"C1", table1_checks::kOnFails, table1_checks::on_fails},
      {"C2", table1_checks::kOcLikeSc, table1_checks::oc_like_sc},
      {"C3", table1_checks::kScoreOrder, table1_checks::score_order},
      {"C4", table1_checks::kSnTracksBest, table1_checks::sn_tracks_best},
      {"C5", table1_checks::kOcEstimatesAsSn, table1_checks::oc_estimates_as_sn},
  }};
  return claims;
}

const std::vector<ComparisonClaim>& comparison_claims() {
  static const std::vector<ComparisonClaim> claims{{
      {"T-est-max", "CBF's max estimation error < MPC's", t_est_max},
      {"T-est-mean", "CBF's mean estimation error < MPC's", t_est_mean},
      {"T-track-max", "CBF's max tracking error < MPC's", t_track_max},
      {"T-track-mean", "CBF's mean tracking error < MPC's", t_track_mean},
      {"T-score", "CBF's observability score > MPC's", t_score},
      {"T1/T2", "all five at once (the paper's claim)", t_all},
  }};
  return claims;
}

const std::vector<Claim>& table2_claims() {
  static const std::vector<Claim> claims{{
      {"G1", "ON: lowest score, highest max tracking error and highest max estimation error", g1},
      {"G2", "OC within 1.5x of SC on mean tracking error, mean estimation error and score", g2},
      {"G3", "SN: lowest mean tracking error", g3},
      {"G3-est", "beside G3, not a claim: SN also lowest mean estimation error (paper's Table II: no, SC 0.13 < SN 0.14 m)",
       g3_estimation},
  }};
  return claims;
}

}  // namespace obs_track
