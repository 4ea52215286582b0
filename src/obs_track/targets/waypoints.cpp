#include "obs_track/targets/waypoints.hpp"

#include <algorithm>
#include <cmath>

namespace obs_track {
namespace {

Eigen::Vector2d point(const std::array<double, 2>& p) { return {p[0], p[1]}; }
Eigen::Vector2d perp(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Legs of the path: from each waypoint to the next (and the last back to the first with loop).
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> legs(const WaypointsParams& p) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  const std::size_t n = p.points.size();
  for (std::size_t i = 0; i + 1 < n; ++i) out.emplace_back(point(p.points[i]), point(p.points[i + 1]));
  if (p.loop) out.emplace_back(point(p.points[n - 1]), point(p.points[0]));
  return out;
}

// A corner turning by more than this is treated as turning back on itself: its arc would have no
// room, and the velocity would reverse.
constexpr double kMaxTurn = 3.14159265358979 - 1e-6;

double turn_angle(const Eigen::Vector2d& d_in, const Eigen::Vector2d& d_out) {
  return std::atan2(std::abs(cross(d_in, d_out)), d_in.dot(d_out));
}

}  // namespace

std::string waypoints_problem(const WaypointsParams& p) {
  if (p.points.size() < 2) return "at least 2 waypoints";
  const auto all = legs(p);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if ((all[i].second - all[i].first).norm() <= 1e-9) {
      return "waypoint " + std::to_string(i) + " equal to the next one (each leg must have a length)";
    }
  }
  for (std::size_t i = 0; i + 1 < all.size() + (p.loop ? 1 : 0); ++i) {
    const auto& a = all[i];
    const auto& b = all[(i + 1) % all.size()];
    const double turn = turn_angle((a.second - a.first).normalized(), (b.second - b.first).normalized());
    if (turn > kMaxTurn) return "the path turns back on itself at waypoint " + std::to_string((i + 1) % p.points.size());
  }
  return "";
}

Waypoints::Waypoints(const WaypointsParams& p) : speed_(p.speed), depth_(p.depth), loop_(p.loop) {
  const auto all = legs(p);
  const std::size_t m = all.size();
  // The tangent length cut from each end of each leg by the arcs at its corners.
  std::vector<double> cut_start(m, 0.0), cut_end(m, 0.0), radius(m, 0.0), turn(m, 0.0);
  std::vector<double> side(m, 0.0);
  const std::size_t corners = p.loop ? m : m - 1;  // corner j joins leg j and leg j + 1
  for (std::size_t j = 0; j < corners; ++j) {
    const auto& a = all[j];
    const auto& b = all[(j + 1) % m];
    const Eigen::Vector2d d_in = (a.second - a.first).normalized(), d_out = (b.second - b.first).normalized();
    const double theta = turn_angle(d_in, d_out);
    if (theta < 1e-12) continue;  // straight on: no arc
    const double half_short = 0.5 * std::min((a.second - a.first).norm(), (b.second - b.first).norm());
    const double r = std::min(p.corner_radius, half_short / std::tan(0.5 * theta));
    radius[j] = r;
    turn[j] = theta;
    side[j] = cross(d_in, d_out) > 0 ? 1.0 : -1.0;
    cut_end[j] = r * std::tan(0.5 * theta);
    cut_start[(j + 1) % m] = cut_end[j];
  }
  double s = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    const Eigen::Vector2d from = all[j].first, to = all[j].second;
    const Eigen::Vector2d d = (to - from).normalized();
    const double len = (to - from).norm() - cut_start[j] - cut_end[j];
    pieces_.push_back({s, len, from + d * cut_start[j], d, 0.0});
    s += len;
    if (j < corners && radius[j] > 0.0) {
      const double arc = radius[j] * turn[j];
      pieces_.push_back({s, arc, to - d * cut_end[j], d, side[j] / radius[j]});
      s += arc;
    }
  }
  total_ = s;
}

TargetState Waypoints::on(const Piece& piece, double s) const {
  TargetState st;
  st.depth = depth_;
  const double u = s - piece.start;
  if (piece.curvature == 0.0) {
    st.position = piece.from + piece.dir * u;
    st.velocity = piece.dir * speed_;
    st.acceleration = Eigen::Vector2d::Zero();
    return st;
  }
  // An arc of radius 1/|k| turning by k u: heading d(u) = rot(k u) d0.
  const double k = piece.curvature, r = 1.0 / std::abs(k);
  const Eigen::Vector2d normal = perp(piece.dir) * (k > 0 ? 1.0 : -1.0);  // towards the centre
  const Eigen::Vector2d centre = piece.from + normal * r;
  const double a = k * u;
  const Eigen::Vector2d dir(std::cos(a) * piece.dir.x() - std::sin(a) * piece.dir.y(),
                            std::sin(a) * piece.dir.x() + std::cos(a) * piece.dir.y());
  const Eigen::Vector2d to_centre = perp(dir) * (k > 0 ? 1.0 : -1.0);
  st.position = centre - to_centre * r;
  st.velocity = dir * speed_;
  st.acceleration = to_centre * (speed_ * speed_ / r);
  return st;
}

TargetState Waypoints::at(double t) const {
  double s = speed_ * t;
  if (loop_) s = std::fmod(s, total_);
  if (!loop_ && s >= total_) {
    // Past the last waypoint: straight on along the last leg.
    const Piece& last = pieces_.back();
    return on(last, last.start + (s - last.start));
  }
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double value, const Piece& p) { return value < p.start; });
  const Piece& piece = *(it == pieces_.begin() ? it : it - 1);
  return on(piece, s);
}

}  // namespace obs_track
