#pragma once
// The last samples of an estimator's inputs, kept so that a range that arrives late is processed
// at the time it describes (docs/model/estimation.md, "Ranges as an acoustic link"): its sample's
// measurement gains the range, and the estimator is re-run from its state before that sample
// through the present, with the inputs and target motion each prediction had. With nothing else
// arrived in between, the result is the estimate the range would have given on time. A team's
// steps after a sample's update (fusing the estimates heard, a range to a teammate) are kept with
// the sample and applied again in a re-run, with what was heard then.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "obs_track/estimation/estimator.hpp"

namespace obs_track {

class MeasurementHistory {
 public:
  // window: the most samples a range can be late.
  explicit MeasurementHistory(long window);

  // Sample k, before its update: the estimator's state and this sample's measurement (its range
  // channel not yet delivered).
  void record(long k, const Estimator& before, const Eigen::VectorXd& y, const MeasurementContext& context);
  // A step after sample k's update (a team's: sim/team_loop.cpp), applied again in every re-run
  // through sample k, after its update and the steps recorded before it.
  using Step = std::function<void(Estimator&)>;
  void record_step(long k, Step step);
  // The prediction that followed sample k's update.
  void record_prediction(long k, const Eigen::VectorXd& u, double dt, const TargetState& now, const TargetState& next);
  // A range measured at sample j (within the window) reaches the estimator.
  void deliver(long j, Eigen::Index range_index, double range);
  // The update of sample k, after re-running the estimator from sample `from` (<= k) when a range
  // of an earlier sample arrived. Returns how many of the ranges delivered since the last call
  // the gate rejected when they were first processed.
  int update(long from, long k, Estimator& estimator);

 private:
  struct Sample {
    long k = -1;
    std::unique_ptr<Estimator> before;
    Eigen::VectorXd y, u;
    MeasurementContext context;
    std::vector<Step> steps;
    bool just_delivered = false;
    double dt = 0.0;
    TargetState now, next;
  };
  Sample& at(long k) { return samples_[static_cast<std::size_t>(k % static_cast<long>(samples_.size()))]; }
  std::vector<Sample> samples_;
};

}  // namespace obs_track
