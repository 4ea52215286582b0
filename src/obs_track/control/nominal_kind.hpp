#pragma once
// The nominal tracking controllers a scenario can name (controller.nominal). A vehicle's part
// says which of them drive it (vehicles/*_part.hpp, `drives`).

#include <array>

namespace obs_track {

enum class NominalKind { one_step_mpc, backstepping, observability_mpc };
inline constexpr std::array kNominalKinds{NominalKind::one_step_mpc, NominalKind::backstepping,
                                          NominalKind::observability_mpc};

const char* to_string(NominalKind);

}  // namespace obs_track
