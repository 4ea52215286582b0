#pragma once
// The calibration search's settings (a calibration file's `search:` section), plain values: the
// file's reader (io/calibration_file.cpp) names them without the search itself (search.hpp).

#include <array>

namespace obs_track::calibration {

enum class Algorithm { sbplx, bobyqa, neldermead };
inline constexpr std::array kAlgorithms{Algorithm::sbplx, Algorithm::bobyqa, Algorithm::neldermead};
const char* to_string(Algorithm algorithm);

struct SearchSettings {
  Algorithm algorithm = Algorithm::sbplx;
  int max_evaluations = 100;
  double initial_step = 0.25;   // the first steps, in u (a quarter of each parameter's range)
  double x_tolerance = 1e-4;    // stop when a step moves every u by less than this
};

}  // namespace obs_track::calibration
