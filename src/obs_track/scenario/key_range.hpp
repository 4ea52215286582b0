#pragma once
// Which finite numbers a scenario key takes (NaN and infinities never). Declared beside the
// parts' parameter structs (no YAML here); io/map_reader.hpp checks a value against it.

namespace obs_track {

enum class KeyRange { any, positive, non_negative, unit_interval /* [0, 1] */ };

}  // namespace obs_track
