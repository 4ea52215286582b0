#include "obs_track/targets/recorded_track.hpp"
#include "obs_track/math/text_excerpt.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "obs_track/io/input_file.hpp"
#include "obs_track/math/sha256.hpp"
#include "obs_track/math/finite_number.hpp"

namespace obs_track {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r");
    const auto b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// The ranges of a fix: those of the keyed paths' keys (target_bounds.hpp), so that a file can
// no more break the numerics than a key can (a fix at 1e300 m, or two fixes 1 m apart in 1e-300
// s, made the spline's slopes overflow and failed the run only after it started); and t within
// simulation.duration's bound.
constexpr KeyRange kTime = KeyRange::within(1e7, "s: as simulation.duration");

std::string range_problem(const std::string& column, double value, const KeyRange& range) {
  std::ostringstream m;
  m << column << ": expected a number" << range.text() << " (" << range.why << "), got " << value;
  return m.str();
}

// The speed between two fixes (the chord's), against the keyed paths' speed bound.
std::optional<std::string> chord_problem(const char* what, double distance, double dt) {
  const double limit = target_bounds::kSpeed.max;
  if (!(distance > limit * dt)) return std::nullopt;
  std::ostringstream m;
  m << "the " << what << " from the previous fix is " << distance << " m in " << dt
    << " s, faster than the limit of " << limit << " m/s (" << target_bounds::kSpeed.why << ")";
  return m.str();
}

}  // namespace

std::optional<TrackProblem> load_track(const std::string& path, TrackData& out, std::size_t max_bytes) {
  // The descriptor's type and size, checked before reading (io/input_file.hpp): a FIFO, a device
  // or a file swapped in after a check of the path is refused, never read forever.
  std::variant<std::string, io::InputFileProblem> file = io::read_input_file(path, max_bytes);
  if (const auto* problem = std::get_if<io::InputFileProblem>(&file)) {
    return TrackProblem{0, "cannot read the track file (" + problem->reason + ")"};
  }
  const std::string& bytes = std::get<std::string>(file);
  std::istringstream in(bytes);
  std::string line;
  std::size_t number = 0;
  // Header: t, x, y and optionally z, in that order.
  while (std::getline(in, line)) {
    ++number;
    // A UTF-8 byte-order mark, which spreadsheet programs write before the first header.
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find_first_not_of(" \t\r") != std::string::npos) break;
  }
  const std::vector<std::string> header = split(line);
  const bool with_z = header.size() == 4;
  const std::vector<std::string> expected{"t", "x", "y", "z"};
  if (header.size() < 3 || header.size() > 4) {
    return TrackProblem{number, "expected the header 't,x,y' or 't,x,y,z', got " + quoted_excerpt(line)};
  }
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] != expected[i]) {
      return TrackProblem{number, "unknown column " + quoted_excerpt(header[i]) + " (expected the header 't,x,y' or 't,x,y,z')"};
    }
  }
  const KeyRange* ranges[4] = {&kTime, &target_bounds::kPlace, &target_bounds::kPlace, &target_bounds::kDepth};
  TrackData data;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) {
      return TrackProblem{number, "expected " + std::to_string(header.size()) + " values, got " +
                                      std::to_string(cells.size())};
    }
    double v[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::optional<double> value = parse_finite(cells[i]);
      if (!value) return TrackProblem{number, header[i] + ": expected a finite number, got " + quoted_excerpt(cells[i])};
      if (!ranges[i]->contains(*value)) return TrackProblem{number, range_problem(header[i], *value, *ranges[i])};
      v[i] = *value;
    }
    if (!data.t.empty()) {
      if (!(v[0] > data.t.back())) {
        std::ostringstream m;
        m << "t must increase from row to row, got " << v[0] << " after " << data.t.back();
        return TrackProblem{number, m.str()};
      }
      const double dt = v[0] - data.t.back();
      if (auto p = chord_problem("horizontal distance", std::hypot(v[1] - data.x.back(), v[2] - data.y.back()), dt))
        return TrackProblem{number, *p};
      if (with_z)
        if (auto p = chord_problem("change of depth", std::abs(v[3] - data.z.back()), dt)) return TrackProblem{number, *p};
    }
    data.t.push_back(v[0]);
    data.x.push_back(v[1]);
    data.y.push_back(v[2]);
    if (with_z) data.z.push_back(v[3]);
  }
  if (data.t.size() < 2) return TrackProblem{0, "expected at least two rows of t,x,y, got " + std::to_string(data.t.size())};
  data.sha256 = sha256_hex(bytes);
  out = std::move(data);
  return std::nullopt;
}

// The natural cubic spline through (t_i, y_i): second derivatives m with m_0 = m_n = 0, from the
// tridiagonal system h_{i-1} m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_i m_{i+1} = 6 (d_i - d_{i-1}).
RecordedTrack::Spline RecordedTrack::fit(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  Spline s{y, std::vector<double>(n, 0.0)};
  if (n < 3) return s;
  std::vector<double> diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    diag[i] = 2.0 * (h0 + h1);
    upper[i] = h1;
    rhs[i] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
  }
  // Thomas algorithm over the interior knots (the system is diagonally dominant).
  for (std::size_t i = 2; i + 1 < n; ++i) {
    const double lower = t[i] - t[i - 1];
    const double f = lower / diag[i - 1];
    diag[i] -= f * upper[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    s.m[i] = (rhs[i] - upper[i] * s.m[i + 1]) / diag[i];
    if (i == 1) break;
  }
  return s;
}

void RecordedTrack::eval(const Spline& s, double t, double& value, double& slope, double& curve) const {
  const std::vector<double>& k = track_->t;
  const std::size_t n = k.size();
  if (t >= k[n - 1] || t <= k[0]) {
    // Beyond either end: straight on at the end's velocity (the spline's slope there).
    const bool end = t >= k[n - 1];
    const std::size_t i = end ? n - 2 : 0;
    const double h = k[i + 1] - k[i];
    const double d = (s.y[i + 1] - s.y[i]) / h;
    const double end_slope = end ? d + h * (2.0 * s.m[i + 1] + s.m[i]) / 6.0 : d - h * (2.0 * s.m[i] + s.m[i + 1]) / 6.0;
    const double knot = end ? k[n - 1] : k[0];
    value = (end ? s.y[n - 1] : s.y[0]) + end_slope * (t - knot);
    slope = end_slope;
    curve = 0.0;
    return;
  }
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(k.begin(), k.end(), t) - k.begin()) - 1;
  const double h = k[i + 1] - k[i];
  const double a = (k[i + 1] - t) / h, b = (t - k[i]) / h;
  value = a * s.y[i] + b * s.y[i + 1] + ((a * a * a - a) * s.m[i] + (b * b * b - b) * s.m[i + 1]) * h * h / 6.0;
  slope = (s.y[i + 1] - s.y[i]) / h + ((1.0 - 3.0 * a * a) * s.m[i] + (3.0 * b * b - 1.0) * s.m[i + 1]) * h / 6.0;
  curve = a * s.m[i] + b * s.m[i + 1];
}

RecordedTrack::RecordedTrack(const RecordedTrackParams& params)
    : RecordedTrack(params.track ? params.track
                                 : throw std::logic_error("RecordedTrack: the track file is not loaded"),
                    params.depth) {}

RecordedTrack::RecordedTrack(std::shared_ptr<const TrackData> track, double depth)
    : track_(std::move(track)), depth_(depth) {
  sx_ = fit(track_->t, track_->x);
  sy_ = fit(track_->t, track_->y);
  if (!track_->z.empty()) sz_ = fit(track_->t, track_->z);
}

TargetState RecordedTrack::at(double t) const {
  TargetState s;
  eval(sx_, t, s.position.x(), s.velocity.x(), s.acceleration.x());
  eval(sy_, t, s.position.y(), s.velocity.y(), s.acceleration.y());
  s.depth = depth_;
  if (!track_->z.empty()) {
    double rate = 0.0, curve = 0.0;
    eval(sz_, t, s.depth, rate, curve);
    s.depth = std::max(s.depth, 0.0);
  }
  return s;
}

}  // namespace obs_track
