#pragma once
// Command-line overrides ("--set filter.gamma=0.2"): each value is parsed as YAML and put
// into the document before validation, so an overridden value is checked exactly like one
// written in the file, and its errors name the --set argument.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "obs_track/io/diagnostics.hpp"

namespace obs_track::io {

// Applies each "key.path=value" of `arguments` to `document` in order (later ones win),
// creating intermediate maps as needed. `document` is the top-level map, or null when the file
// could not be read (then the arguments are only checked). Malformed arguments are reported;
// `diagnostics` learns which key paths each argument set.
void apply_overrides(YAML::Node& document, const std::vector<std::string>& arguments,
                     Diagnostics& diagnostics);

// A YAML value as `--set key=TEXT` takes it back: a plain scalar as written, a quoted one quoted
// again (so "0.2" stays text), lists and maps in flow style. The sweep and calibration files'
// values become overrides this way.
std::string override_text(const YAML::Node& node);

}  // namespace obs_track::io
