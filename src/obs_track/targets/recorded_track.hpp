#pragma once
// A target track recorded in a CSV file: a header `t,x,y` or `t,x,y,z` (seconds, metres; z is
// the depth, positive down), then one row per fix, t strictly increasing from at most 0 to at
// least the run's duration. Position is interpolated by a natural cubic spline through the fixes
// (per coordinate): C2, so the velocity and acceleration are the spline's exact first and
// second derivatives and continuous, and the path passes through every fix. Past the last fix
// the target goes straight on at the end velocity (the run never needs it: the file must cover
// the run, but the EKF's prediction may look one sample ahead). Without a z column the depth is
// the `depth` key's. The barriers treat the target's depth as constant at each sample (its rate
// is not part of TargetState): with a z column that varies, a 3D `min_range` is approximate.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "obs_track/scenario/key_range.hpp"
#include "obs_track/targets/target_bounds.hpp"
#include "obs_track/targets/target_path.hpp"

namespace obs_track {

struct TrackData {
  std::vector<double> t, x, y, z;  // z empty without a z column
  std::string sha256;              // of the file's bytes as read (math/sha256.hpp)
};

struct RecordedTrackParams {
  std::string file;      // as written in the scenario: relative to the scenario file's directory
  // The SHA-256 the file must have; empty: any. The resolved scenario writes the one read, so
  // that rerunning a record with an edited track file is refused, not run on other data.
  std::string file_sha256;
  double depth = 0.0;    // used when the file has no z column
  std::string resolved;  // the path read (not a key); empty until loaded
  std::shared_ptr<const TrackData> track;  // loaded with the scenario (not a key)
};

template <class Keys>
void declare_keys(Keys& keys, RecordedTrackParams& p) {
  keys.text("file", p.file, "CSV file of the track, `t,x,y[,z]` in s and m, relative to the scenario file");
  keys.text("file_sha256", p.file_sha256,
            "SHA-256 the track file must have (64 hex digits, as `sha256sum` prints); empty: any. The resolved "
            "scenario writes the one read");
  keys.real("depth", p.depth, target_bounds::kDepth, "m", "the target's depth when the file has no z column");
}

// A problem with a track file: the 1-based line (0: the file as a whole) and what is wrong.
struct TrackProblem {
  std::size_t line = 0;
  std::string message;
};

// Reads and checks a track file: a header of known columns, at least two rows, finite numbers
// within the keyed paths' ranges (x, y within 1e6 m, z a depth of at most 1.1e4 m, t within
// 1e7 s), t strictly increasing, and at most 100 m/s between fixes (the keyed paths' speed
// bound). The file must be a regular file of at most `max_bytes` (checked on the descriptor).
std::optional<TrackProblem> load_track(const std::string& path, TrackData& out, std::size_t max_bytes = 64u << 20);

class RecordedTrack : public TargetPath {
 public:
  RecordedTrack(std::shared_ptr<const TrackData> track, double depth);
  // The loaded track of validated parameters (the scenario loader reads the file).
  explicit RecordedTrack(const RecordedTrackParams& params);
  TargetState at(double t) const override;

 private:
  struct Spline {  // natural cubic spline: values and second derivatives at the knots
    std::vector<double> y, m;
  };
  static Spline fit(const std::vector<double>& t, const std::vector<double>& y);
  void eval(const Spline& s, double t, double& value, double& slope, double& curve) const;

  std::shared_ptr<const TrackData> track_;
  Spline sx_, sy_, sz_;
  double depth_;
};

}  // namespace obs_track
