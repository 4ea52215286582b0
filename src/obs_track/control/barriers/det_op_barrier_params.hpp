#pragma once
// The det_op barrier's parameters (filter.barriers.det_op), plain values: its class
// (det_op_barrier.hpp) and the tests name them without its part (det_op_barrier_part.hpp:
// keys, flags, builder).

#include <array>

namespace obs_track {

// How the glider's det_op barrier sees the tail (glider only). The paper's Eq. 22 derivative
// takes the relative acceleration from the body acceleration v', where the tail enters only
// through its instantaneous side force (and drag). The tail steers mainly through the steady
// turn it sets up (psi' ~ G V_h delta, the steady spirals of the model), which v' at the current sample does not
// contain; turn_rate models the glider's horizontal acceleration as that steady turn instead.
enum class DetOpInput {
  acceleration,  // the paper's: D' from v'(u) of the model at the current state (exact, relative degree 1)
  turn_rate,     // D' from a_h = V_h (G V_h delta) n, the steady turn at the commanded tail angle
};
inline constexpr std::array kDetOpInputs{DetOpInput::acceleration, DetOpInput::turn_rate};
const char* to_string(DetOpInput);

struct DetOpBarrierParams {        // the paper's B = det(O_p)^2 (Eq. 16), h = B - margin
  bool enabled = true;
  double margin = 0.0;             // B_min >= 0, (m^2/s)^2
  bool soft = false;
  double penalty = 1e4;
  DetOpInput input = DetOpInput::acceleration;  // glider only
};

}  // namespace obs_track
