// The glider's baseline backstepping controller (docs/model/glider.md, "Backstepping") and its EKF, in closed loop
// and against known answers.

#include <catch2/catch.hpp>
#include <cmath>

#include "obs_track/targets/figure_eight.hpp"
#include "obs_track/vehicles/glider/glider_part.hpp"
#include "obs_track/vehicles/glider/glider_backstepping.hpp"
#include "obs_track/vehicles/glider/glider_ekf.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/vehicles/glider/glider.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "glider_test_support.hpp"

using namespace obs_track;

namespace {

// A straight reference at 0.17 m/s along +x: a figure-8 of 1000 m amplitude, so slow that it
// is straight to 1 mm over the run, with the glider starting 2 m to the side (the reference
// simulation of docs/model/glider.md, "Backstepping").
Scenario straight_line(double c) {
  Scenario sc = default_scenario(VehicleKind::glider);
  sc.target.as<obs_track::Figure8Params>().amplitude_x = 1000.0;
  sc.target.as<obs_track::Figure8Params>().amplitude_y = 0.0;
  sc.target.as<obs_track::Figure8Params>().period = 2.0 * std::numbers::pi * 1000.0 / 0.17;
  sc.initial.relative_position = {0.0, 2.0};
  sc.simulation.duration = 300.0;
  spec_of<GliderPart>(sc).backstepping.c = c;
  return sc;
}

struct TrackErrors {
  double along_rms = 0, cross_rms = 0, depth_min = 1e9, depth_max = -1e9;
};

TrackErrors errors_after(const RunRecord& r, double t0) {
  TrackErrors e;
  int n = 0;
  for (const SampleRecord& s : r.samples) {
    e.depth_min = std::min(e.depth_min, s.true_state[2]);
    e.depth_max = std::max(e.depth_max, s.true_state[2]);
    if (s.t < t0) continue;
    e.along_rms += s.true_relative.x() * s.true_relative.x();
    e.cross_rms += s.true_relative.y() * s.true_relative.y();
    ++n;
  }
  e.along_rms = std::sqrt(e.along_rms / n);
  e.cross_rms = std::sqrt(e.cross_rms / n);
  return e;
}

}  // namespace

TEST_CASE("backstepping tracks a straight reference as well as the reference run", "[glider][control]") {
  // The reference simulation: cross-track 0.63 m RMS, along-track 0.29 m RMS after 150 s.
  const TrackErrors e = errors_after(run_closed_loop(straight_line(std::numbers::pi / 9.0)), 150.0);
  CHECK(e.cross_rms < 0.63);
  CHECK(e.along_rms < 0.29);
  // The glide stays in its depth band (pitch reference switches at 1 m and 5 m).
  CHECK(e.depth_min > 0.5);
  CHECK(e.depth_max < 5.5);
}

TEST_CASE("without the along-track term the along-track error drifts", "[glider][control]") {
  // docs/model/glider.md, "Backstepping": with c = 0 the modified pitch error no longer uses e_a, and nothing else
  // corrects the along-track position.
  const TrackErrors with = errors_after(run_closed_loop(straight_line(std::numbers::pi / 9.0)), 150.0);
  const TrackErrors without = errors_after(run_closed_loop(straight_line(0.0)), 150.0);
  CHECK(without.along_rms > 5.0 * with.along_rms);
  CHECK(without.along_rms > 1.0);
}

TEST_CASE("depth_reference current: z_d = z, so the depth error term is zero", "[glider][control][depth_reference]") {
  // At the same attitude, velocity and rates, two depths inside the band (no pitch switch)
  // give the same buoyancy under 'current' (the depth enters only through e_z = z - z_d = 0),
  // and different buoyancy under 'triangle'; and 'current' is 'triangle' at z = z_d.
  const GliderParams model;
  const double dt = 0.2;
  const InputBox box = Glider(model).input_box(Feedback{}, dt);
  BacksteppingParams current, triangle;
  current.depth_reference = DepthReference::current;
  CHECK(BacksteppingParams{}.depth_reference == DepthReference::triangle);  // the default
  test::RandomPoints rng(77);
  int triangle_differs = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Feedback fb = test::glider_feedback(test::random_glider_case(rng));
    auto m0_at = [&](const BacksteppingParams& k, double depth) {
      fb.state[GliderFeedbackIndex::depth] = depth;
      GliderBackstepping law(model, k, dt, 2.0);  // reference starts at 2 m, descending
      return law.command(fb, box)[0];
    };
    CHECK(m0_at(current, 2.0) == m0_at(current, 4.0));
    triangle_differs += m0_at(triangle, 2.0) != m0_at(triangle, 4.0);
    // The triangle's reference after one sample is 2 + depth_rate dt.
    CHECK(m0_at(current, 3.0) == Approx(m0_at(triangle, 2.0 + triangle.depth_rate * dt)).margin(1e-12));
  }
  CHECK(triangle_differs >= 10);  // unless both saturate, the triangle's depth error moves m0
}

TEST_CASE("depth_reference current: the depth cycle comes from the pitch switch", "[glider][control][depth_reference]") {
  // Closed loop on the default figure-8 under state feedback: the depth swings between the
  // switch depths (1 m and 5 m) and the pitch reference flips, as with the triangle wave.
  Scenario sc = default_scenario(VehicleKind::glider);
  spec_of<GliderPart>(sc).backstepping.depth_reference = DepthReference::current;
  const RunRecord r = run_closed_loop(sc);
  double depth_min = 1e9, depth_max = -1e9;
  int reversals = 0;
  double last_dir = 0.0;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const double z = r.samples[i].true_state[2], dz = z - r.samples[i - 1].true_state[2];
    if (r.samples[i].t > 50.0) {
      depth_min = std::min(depth_min, z);
      depth_max = std::max(depth_max, z);
    }
    if (std::abs(dz) > 1e-3) {
      const double dir = dz > 0 ? 1.0 : -1.0;
      reversals += last_dir != 0.0 && dir != last_dir;
      last_dir = dir;
    }
  }
  INFO("depth " << depth_min << " to " << depth_max << " m, " << reversals << " reversals");
  CHECK(depth_min > 0.3);
  CHECK(depth_min < 1.5);
  CHECK(depth_max > 4.5);
  CHECK(depth_max < 6.0);
  CHECK(reversals >= 4);  // 250 s at about 0.1 m/s over 4 m: several dives and climbs
}

TEST_CASE("glider EKF: trapezoid prediction and 3D range update", "[glider][ekf]") {
  GliderEkfParams p;
  p.initial_std = 0.5;
  p.process_std = 0.0;
  p.range_std = 0.2;
  GliderEkf ekf(p, Eigen::Vector2d(3.0, 0.0), 0.0);
  // Level, heading 0, forward speed 0.2: horizontal velocity (0.2, 0).
  Eigen::VectorXd y = Eigen::VectorXd::Zero(GliderMeasurementIndex::size);
  y[GliderMeasurementIndex::depth] = 4.0;
  y[GliderMeasurementIndex::v1] = 0.2;
  y[GliderMeasurementIndex::range] = 5.0;  // = sqrt(3^2 + 4^2): no innovation
  ekf.update(y);
  CHECK(ekf.belief().mean[0] == Approx(3.0));
  // Radial direction x: the range's sensitivity to x_r is x_r / range = 0.6.
  const double h = 0.6, P = 0.25, R = 0.04;
  CHECK(ekf.belief().covariance(0, 0) == Approx(P - P * h * h * P / (h * P * h + R)));
  CHECK(ekf.belief().covariance(1, 1) == Approx(0.25));

  // Predict 0.2 s with the speed rising to 0.4: trapezoid (0.2 + 0.4) / 2 * 0.2 = 0.06 m; the
  // target moves 0.01 m along x.
  TargetState now{Eigen::Vector2d(0, 0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  TargetState next{Eigen::Vector2d(0.01, 0), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  ekf.predict(Eigen::Vector3d::Zero(), 0.2, now, next);
  y[GliderMeasurementIndex::v1] = 0.4;
  y[GliderMeasurementIndex::range] = std::sqrt(3.05 * 3.05 + 16.0);
  ekf.update(y);
  CHECK(ekf.belief().mean[0] == Approx(3.05).epsilon(1e-12));
  CHECK(ekf.belief().mean[1] == Approx(0.0).margin(1e-12));
}
