#include "obs_track/scenario/scenario.hpp"


// These spellings are the scenario file's enum values and the CSV columns' contents: the
// loader reads an enum by matching them, so each one is spelled here and nowhere else.

namespace obs_track {

const char* to_string(InputWeighting weighting) {
  switch (weighting) {
    case InputWeighting::unit: return "unit";
    case InputWeighting::box: return "box";
  }
  return "?";
}

const char* to_string(FilterKind kind) {
  switch (kind) {
    case FilterKind::none: return "none";
    case FilterKind::cbf: return "cbf";
  }
  return "?";
}

const char* to_string(FeedbackKind kind) {
  switch (kind) {
    case FeedbackKind::state: return "state";
    case FeedbackKind::output: return "output";
  }
  return "?";
}

const char* to_string(IntegratorMethod method) {
  switch (method) {
    case IntegratorMethod::adams: return "adams";
    case IntegratorMethod::bdf: return "bdf";
  }
  return "?";
}

}  // namespace obs_track
