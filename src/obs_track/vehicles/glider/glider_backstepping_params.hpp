#pragma once
// The glider's baseline tracking controller (docs/model/glider.md, "Backstepping": our
// reconstruction), its parameters and keys (controller.backstepping), declared once. That the
// pitch switches lie in order (depth_top < depth_bottom) is a check after reading.

#include <array>
#include <numbers>

#include "obs_track/scenario/key_range.hpp"

namespace obs_track {

// The glider's depth reference z_d. The paper (Section IV-D) gives it as "the current depth"
// of the glider: z_d = z, so the depth error is zero and the depth cycle comes from the pitch
// switch alone. The triangle wave between the switch depths is our earlier reconstruction,
// kept as the default so that the landed results do not move.
enum class DepthReference {
  current,   // z_d = z; the depth law holds only the glide's sink/climb rate, +-depth_rate
  triangle,  // z_d a triangle wave between depth_top and depth_bottom at depth_rate
};
inline constexpr std::array kDepthReferences{DepthReference::current, DepthReference::triangle};
const char* to_string(DepthReference);

struct BacksteppingParams {
  double k_o = 1.0;       // along-track gain in the modified pitch error
  double c = std::numbers::pi / 9.0;  // pitch modification amplitude, rad
  double k_z = 0.08, k_1 = 0.9;       // depth backstepping gains
  double k_xi = 4.0, k_3 = 4.0;       // pitch backstepping gains
  double k_eta = 0.1;                  // course gain
  double lookahead = 3.0;              // Delta, m; also the pursuit threshold
  double turn_gain = 1.9;              // G, 1/m: psi_dot ~ G V_h delta
  double pitch_ref = 25.0 * std::numbers::pi / 180.0;  // |theta_d|, rad
  double depth_top = 1.0, depth_bottom = 5.0;          // m, pitch reference switches
  double depth_rate = 0.08;            // m/s, rate of the depth reference (either mode)
  DepthReference depth_reference = DepthReference::triangle;
};

template <class Keys>
void declare_keys(Keys& keys, BacksteppingParams& p) {
  // A gain of 1e3/s is a time constant of 1 ms, 200 times shorter than the sample period: the
  // sampled loop can only chatter beyond it.
  constexpr KeyRange gain = KeyRange::positive.at_most(1e3, "a time constant far below the sample period");
  constexpr KeyRange depth = KeyRange::positive.at_most(1.1e4, "m: deeper than the deepest ocean");
  keys.real("k_o", p.k_o, gain, "1/m",
            "along-track gain in the modified pitch reference theta_d + sgn(theta_d) c tanh(k_o e_a)");
  keys.real("c", p.c, KeyRange::non_negative.at_most(std::numbers::pi / 2.0, "rad: beyond 90 deg it reverses the pitch"),
            "rad", "amplitude of that modification; pi/9 = 20 deg; 0 turns it off");
  keys.real("k_z", p.k_z, gain, "1/s", "depth backstepping gain, first step");
  keys.real("k_1", p.k_1, gain, "1/s", "depth backstepping gain, second step");
  keys.real("k_xi", p.k_xi, gain, "1/s", "pitch backstepping gain, first step");
  keys.real("k_3", p.k_3, gain, "1/s", "pitch backstepping gain, second step");
  keys.real("k_eta", p.k_eta, gain, "1/s", "course gain: delta = -k_eta eta / (turn_gain V_h), eta the course error");
  keys.real("lookahead", p.lookahead, KeyRange::positive.at_most(1e4, "m: ten kilometres ahead"), "m",
            "Delta: the course aims Delta ahead along the track; a target more than Delta behind is pursued");
  keys.real("turn_gain", p.turn_gain, gain, "1/m", "G: the steady turn rate psi_dot ~ G V_h delta, V_h the horizontal speed");
  keys.real("pitch_ref", p.pitch_ref,
            KeyRange::positive.below(std::numbers::pi / 2.0, "rad: a pitch of 90 deg or more is no glide"), "rad",
            "|theta_d|: pitch -theta_d descending, +theta_d climbing; 25 deg");
  keys.real("depth_top", p.depth_top, depth, "m", "going up past it the glider turns to descend (< depth_bottom)");
  keys.real("depth_bottom", p.depth_bottom, depth, "m", "going down past it the glider turns to climb");
  keys.real("depth_rate", p.depth_rate, KeyRange::positive.at_most(100.0, "m/s: far beyond any glide"), "m/s",
            "rate of the depth reference: the triangle wave's speed, or the sink/climb rate held under 'current'");
  keys.choice("depth_reference", p.depth_reference, kDepthReferences,
              "z_d: triangle (a triangle wave between depth_top and depth_bottom at depth_rate, in step with the pitch "
              "switch) or current (the paper's Section IV-D: z_d = z, the depth cycle from the pitch switch alone)");
}

}  // namespace obs_track
