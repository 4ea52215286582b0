#pragma once
// Limits on what one scenario or one command may ask for. A typo such as `duration: 2500000`
// or `dt: 2e-6` would otherwise start a run that takes days or exhausts memory; instead it is
// refused up front, with the limit and the way to lift it. Every limit is far above what the
// paper's experiments need (1251 samples per run, 400 runs per table), and `--force` on run,
// validate, table and bench lifts them all (LimitPolicy::lift) for the user who means it.
// Sweeps count their work against the same per-command limit.

namespace obs_track {

enum class LimitPolicy {
  enforce,  // refuse work beyond the limits below (the default)
  lift,     // --force: the user accepts the time and memory
};

namespace limits {

// A run streams its rows to the timeseries as it goes (its memory is flat in its length), but each
// row is about 0.4 kB of file: 1e6 samples are about 0.4 GB of timeseries and a minute or two of
// compute (25 us per unicycle sample, 80 us per glider sample). At 5 Hz that is 55 hours of
// simulated time.
inline constexpr double kMaxSamplesPerRun = 1e6;

// table and bench: runs x samples per run. 2e8 samples are 1.5 to 4.5 hours on 2 cores; the
// paper's Monte Carlo tables are 5e5.
inline constexpr double kMaxSamplesPerCommand = 2e8;

// integrator.max_steps caps CVODE's steps per sample so that a stiff or stalled run fails
// instead of hanging; the default is 20000 and a sample takes 13 to 26. A cap above 1e6 steps
// (seconds per sample) no longer protects anything.
inline constexpr long kMaxIntegratorStepsPerSample = 1000000;

// The observability MPC solves an SLSQP problem in 2 N (unicycle) or N (glider) inputs at every sample; its cost grows
// with N^3 and its per-step prediction error with N. 50 steps (10 s at 5 Hz) is 10x the paper's.
inline constexpr int kMaxObservabilityHorizon = 50;

// The glider's observability MPC integrates its model by RK4 over the horizon about 20 times
// per objective evaluation (central differences); the default step is 0.05 s (20 steps per
// second, 2 ms per sample). 1e4 steps per second would be 1 s per sample.
inline constexpr double kMaxPredictionStepsPerSecond = 1e4;

// SLSQP objective evaluations per sample (observability_mpc.max_evaluations); default 200.
inline constexpr int kMaxOptimizerEvaluations = 100000;

// The one-step MPC evaluates the cost at every grid point at every sample; default 41.
inline constexpr int kMaxTurnRateGrid = 100001;
// filter.solver.grid: an exact QP per grid point (and per curved input, a product) at every
// active sample.
inline constexpr int kMaxFilterGrid = 10000;

// The empirical Gramian score sums, at every sample, the terms of its window
// (scores.gramian_window), samples x min(window, samples) terms in all. Each term is computed
// once as its sample is made and summed about 1 ns each (measured 2026-12-25: a window of 1000
// adds 1.3 ms to a 1251-sample run of Table I's output_cbf), so 2e8 terms are a fraction of a
// second; the limit stays as the bound on what one run may ask, and the command's work counts
// the terms beyond the default window (run_work.hpp). A window longer than the run costs what
// the whole run costs, so at the paper's run length every window is inside the limit.
inline constexpr double kMaxGramianTermsPerRun = 2e8;

}  // namespace limits
}  // namespace obs_track
