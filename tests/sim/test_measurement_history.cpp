// The re-processing of late ranges with a team's steps (sim/measurement_history.hpp): a re-run
// from an earlier sample applies again, after each sample's update, the steps that followed it
// (fusing what was heard then, a range to a teammate), before its prediction.

#include <catch2/catch.hpp>

#include "obs_track/sim/measurement_history.hpp"

using namespace obs_track;

namespace {

// A 1-state estimator whose every step leaves a trace: an update adds 10 times the range channel
// (when fresh) and the other channel, a prediction doubles and adds the input.
class TraceEstimator final : public CopyableEstimator<TraceEstimator> {
 public:
  TraceEstimator() { belief_ = {Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1)}; }
  using Estimator::update;
  void update(const Eigen::VectorXd& y, const MeasurementContext& c) override {
    belief_.mean[0] += (c.range.fresh ? 10.0 * y[0] : 0.0) + y[1];
  }
  void predict(const Eigen::VectorXd& u, double, const TargetState&, const TargetState&) override {
    belief_.mean[0] = 2.0 * belief_.mean[0] + u[0];
  }
  const Belief& belief() const override { return belief_; }
  void replace_belief(const Belief& b) override { belief_ = b; }
  Eigen::Vector2d relative_position() const override { return Eigen::Vector2d::Zero(); }
  RelativeKinematics relative_kinematics(const TargetState&) const override { return {}; }
  std::vector<std::string> state_names() const override { return {"trace"}; }

 private:
  Belief belief_;
};

}  // namespace

TEST_CASE("a late range's re-run applies each sample's team steps again, after its update", "[sim][ranging][team]") {
  const TargetState still{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
  // A step at sample 1: the fused value is the mean of the estimate and a message heard then (5).
  const MeasurementHistory::Step fuse = [](Estimator& e) {
    Belief b = e.belief();
    b.mean[0] = 0.5 * (b.mean[0] + 5.0);
    e.replace_belief(b);
  };
  auto y = [](double range, double other) { return Eigen::Vector2d(range, other).eval(); };
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 1.0);

  // On time: sample 0's range (3) at sample 0.
  TraceEstimator on_time;
  MeasurementContext fresh;
  on_time.update(y(3.0, 1.0), fresh);
  on_time.predict(u, 0.1, still, still);
  on_time.update(y(0.0, 2.0), MeasurementContext{{false}});
  fuse(on_time);
  on_time.predict(u, 0.1, still, still);
  on_time.update(y(0.0, 4.0), MeasurementContext{{false}});

  // Late: sample 0's range arrives at sample 2; the step of sample 1 is applied again.
  TraceEstimator late;
  MeasurementHistory history(5);
  MeasurementContext none{{false}};
  history.record(0, late, y(0.0, 1.0), none);
  CHECK(history.update(0, 0, late) == 0);
  history.record_prediction(0, u, 0.1, still, still);
  late.predict(u, 0.1, still, still);
  history.record(1, late, y(0.0, 2.0), none);
  history.update(1, 1, late);
  fuse(late);
  history.record_step(1, fuse);
  history.record_prediction(1, u, 0.1, still, still);
  late.predict(u, 0.1, still, still);
  history.record(2, late, y(0.0, 4.0), none);
  history.deliver(0, 0, 3.0);
  history.update(0, 2, late);
  CHECK(late.belief().mean[0] == on_time.belief().mean[0]);
  // Without the step kept, the re-run would have lost the fusion.
  CHECK(late.belief().mean[0] == ((2.0 * (10.0 * 3.0 + 1.0) + 1.0 + 2.0 + 5.0) * 0.5 * 2.0 + 1.0 + 4.0));
}
