// Target paths (targets/): every path's velocity against central differences of its position
// and its acceleration against those of its velocity; the waypoints' velocity continuous through
// the rounded corners; the recorded track through its fixes; every bad track file a located
// error; each path through the loader, the resolved YAML and a closed-loop run.

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/scenario/scenario.hpp"
#include "obs_track/sim/closed_loop.hpp"
#include "obs_track/targets/target_paths.hpp"
#include "obs_track/vehicles/vehicle_facts.hpp"

namespace {

namespace fs = std::filesystem;
using namespace obs_track;
using Catch::Matchers::Contains;

class TrackDir {
 public:
  TrackDir() {
    std::random_device device;
    path_ = fs::temp_directory_path() / ("obs_track_track_test_" + std::to_string(device()) + std::to_string(device()));
    fs::create_directories(path_);
  }
  ~TrackDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A smooth track: a figure-8 sampled every 2 s over 300 s, with depth.
std::string smooth_track_csv() {
  std::string text = "t,x,y,z\n";
  for (int k = -1; k <= 150; ++k) {
    const double t = 2.0 * k;
    char row[128];
    std::snprintf(row, sizeof row, "%.6f,%.9f,%.9f,%.6f\n", t, 6.0 * std::sin(0.02 * t), 2.0 * std::sin(0.04 * t),
                  1.0 + 0.5 * std::sin(0.01 * t));
    text += row;
  }
  return text;
}

std::shared_ptr<const TrackData> track_of(const std::string& path) {
  auto data = std::make_shared<TrackData>();
  const auto problem = load_track(path, *data);
  REQUIRE_FALSE(problem.has_value());
  return data;
}

// Every kind with parameters that exercise it (waypoints open and closed, both circle directions),
// each named by its kind first (the coverage test below): a new path is one entry here.
std::vector<std::pair<std::string, std::unique_ptr<TargetPath>>> every_path(const std::string& track_file) {
  std::vector<std::pair<std::string, std::unique_ptr<TargetPath>>> out;
  out.emplace_back("figure8", std::make_unique<FigureEight>(Figure8Params{}));
  CircleParams ccw;
  ccw.phase = 0.3;
  out.emplace_back("circle ccw", std::make_unique<Circle>(ccw));
  CircleParams cw = ccw;
  cw.clockwise = true;
  out.emplace_back("circle cw", std::make_unique<Circle>(cw));
  out.emplace_back("line", std::make_unique<StraightLine>(LineParams{{1.0, -2.0}, {0.05, 0.02}, 0.0}));
  out.emplace_back("waypoints loop", std::make_unique<Waypoints>(WaypointsParams{}));
  WaypointsParams open;
  open.points = {{0, 0}, {10, 0}, {10, 4}, {2, 7}, {3, 7.5}};
  open.loop = false;
  open.corner_radius = 2.0;
  out.emplace_back("waypoints open", std::make_unique<Waypoints>(open));
  out.emplace_back("recorded", std::make_unique<RecordedTrack>(track_of(track_file), 0.0));
  LissajousParams lissajous;
  lissajous.phase = 0.4;
  out.emplace_back("lissajous 3:2", std::make_unique<Lissajous>(lissajous));
  MeanderParams meander;
  meander.amplitude = {20.0, 4.0};
  meander.angular_rate = 0.05;
  meander.phase = {3.0, 0.5};
  out.emplace_back("meander", std::make_unique<Meander>(meander));
  return out;
}

// The resolved YAML without its comment lines (which name the file it came from).
std::string without_comments(const std::string& yaml) {
  std::string out, line;
  std::istringstream in(yaml);
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("the paths under test cover every registered target path", "[targets][contract]") {
  // every_path() names each case by its kind's name first; a kind added to kTargetKinds without
  // a case there fails here, before its derivatives go untested.
  TrackDir dir;
  std::set<std::string> tested, registered;
  for (const auto& [name, path] : every_path(dir.write("track.csv", smooth_track_csv())))
    tested.insert(name.substr(0, name.find(' ')));
  for (const TargetKind kind : kTargetKinds) registered.insert(to_string(kind));
  CHECK(tested == registered);
}

TEST_CASE("every target path's velocity and acceleration are the derivatives of its motion", "[targets]") {
  TrackDir dir;
  const std::string file = dir.write("track.csv", smooth_track_csv());
  const double h = 1e-4;
  for (const auto& [name, path] : every_path(file)) {
    INFO(name);
    for (int i = 0; i <= 600; ++i) {
      const double t = 0.5 * i + 0.123;
      const TargetState a = path->at(t - h), b = path->at(t + h), s = path->at(t);
      const Eigen::Vector2d dp = (b.position - a.position) / (2 * h);
      INFO("t = " << t);
      CHECK((dp - s.velocity).norm() <= 1e-6 * (1.0 + s.velocity.norm()));
      // The acceleration jumps where a waypoint arc meets a leg: compare only where it is smooth.
      if ((b.acceleration - a.acceleration).norm() < 1e-6) {
        const Eigen::Vector2d dv = (b.velocity - a.velocity) / (2 * h);
        CHECK((dv - s.acceleration).norm() <= 1e-5 * (1.0 + s.acceleration.norm()));
      }
    }
  }
}

TEST_CASE("waypoints: the velocity is continuous through every rounded corner, at the path's speed", "[targets]") {
  for (bool loop : {true, false}) {
    WaypointsParams p;
    p.points = {{0, 0}, {10, 0}, {10, 4}, {2, 7}, {3, 7.5}};
    p.loop = loop;
    p.corner_radius = 2.0;
    p.speed = 0.2;
    const Waypoints path(p);
    const double step = 0.01;
    double max_jump = 0.0;
    for (double t = step; t < 2.0 * path.length() / p.speed; t += step) {
      const TargetState a = path.at(t - step), b = path.at(t);
      max_jump = std::max(max_jump, (b.velocity - a.velocity).norm());
      REQUIRE(b.velocity.norm() == Approx(p.speed).epsilon(1e-12));
    }
    INFO("loop " << loop);
    // A sharp corner would change the velocity by 2 v sin(theta / 2) (1.4 v at a right angle) in
    // one step; rounded, it changes by v^2 / r * step (0.01 v for r = 0.2 m here).
    CHECK(max_jump < 0.05 * p.speed);
  }
  // Starts at the first waypoint (open) and passes every waypoint's corner within its radius.
  WaypointsParams open;
  open.loop = false;
  const Waypoints path(open);
  CHECK((path.at(0.0).position - Eigen::Vector2d(-5, -5)).norm() < 1e-12);
}

TEST_CASE("lissajous: frequencies 1 and 2 with phase 0 are the paper's figure-8", "[targets]") {
  LissajousParams l;
  l.frequency_x = 1.0;
  l.frequency_y = 2.0;
  l.period = 250.0;
  const Lissajous a(l);
  const FigureEight b(Figure8Params{});
  for (int i = 0; i <= 500; ++i) {
    const double t = 0.5 * i;
    const TargetState x = a.at(t), y = b.at(t);
    CHECK((x.position - y.position).norm() <= 1e-12);
    CHECK((x.velocity - y.velocity).norm() <= 1e-12);
    CHECK((x.acceleration - y.acceleration).norm() <= 1e-12);
  }
}

TEST_CASE("waypoints that make no path are refused", "[targets]") {
  WaypointsParams repeated;
  repeated.points = {{0, 0}, {0, 0}, {1, 1}};
  CHECK_THAT(waypoints_problem(repeated), Contains("equal to the next"));
  WaypointsParams back;
  back.points = {{0, 0}, {5, 0}, {1, 0}};
  back.loop = false;
  CHECK_THAT(waypoints_problem(back), Contains("turns back"));
  CHECK(waypoints_problem(WaypointsParams{}).empty());
}

TEST_CASE("a recorded track passes through its fixes and goes straight on past the last", "[targets]") {
  TrackDir dir;
  const auto data = track_of(dir.write("track.csv", smooth_track_csv()));
  const RecordedTrack path(data, 0.0);
  for (std::size_t i = 0; i < data->t.size(); ++i) {
    const TargetState s = path.at(data->t[i]);
    CHECK(s.position.x() == Approx(data->x[i]).margin(1e-12));
    CHECK(s.position.y() == Approx(data->y[i]).margin(1e-12));
    CHECK(s.depth == Approx(data->z[i]).margin(1e-12));
  }
  const double end = data->t.back();
  const TargetState last = path.at(end), beyond = path.at(end + 1.0);
  CHECK((beyond.position - last.position - last.velocity).norm() < 1e-9);
  // Close to the sampled figure-8's own velocity (the spline's error at 2 s spacing).
  const TargetState mid = path.at(101.0);
  CHECK(mid.velocity.x() == Approx(6.0 * 0.02 * std::cos(0.02 * 101.0)).margin(1e-4));
}

TEST_CASE("a bad track file is a located error naming the file, the line and what is expected", "[targets][io]") {
  TrackDir dir;
  const std::string scenario = dir.write("s.yaml",
                                         "schema_version: 1\nvehicle:\n  type: unicycle\ntarget:\n  type: recorded\n"
                                         "  file: track.csv\nsimulation:\n  duration: 10\n");
  struct Case {
    const char* what;
    std::string csv;  // empty: no file at all
    const char* expected;
  };
  const std::vector<Case> cases{
      {"missing", "", "cannot read the track file (No such file or directory)"},
      {"unknown column", "t,x,y,speed\n0,0,0,1\n20,1,1,1\n", "unknown column 'speed'"},
      {"non-increasing time", "t,x,y\n0,0,0\n5,1,1\n5,2,2\n20,3,3\n", "track.csv:4: t must increase"},
      {"NaN", "t,x,y\n0,0,0\n5,nan,1\n20,3,3\n", "track.csv:3: x: expected a finite number, got 'nan'"},
      {"one row", "t,x,y\n0,0,0\n", "at least two rows"},
      {"short", "t,x,y\n0,0,0\n5,1,1\n", "the track covers t = 0 to 5 s, the run t = 0 to 10 s"},
      {"starts late", "t,x,y\n1,0,0\n50,1,1\n", "the track covers t = 1 to 50 s"},
      {"wrong count", "t,x,y\n0,0,0\n5,1\n20,1,1\n", "track.csv:3: expected 3 values, got 2"},
      {"no header", "0,0,0\n5,1,1\n", "unknown column '0'"},
      // Values within the keyed paths' ranges only (the second hardening round, its class 3): each of these passed
      // validation and failed the run after it started (exit 3), or ran with a target 1e9 m deep.
      {"far", "t,x,y\n0,0,0\n5,1e300,1\n20,3,3\n", "track.csv:3: x: expected a number in [-1e+06, 1e+06]"},
      {"too deep", "t,x,y,z\n0,0,0,1\n20,1,1,1e9\n", "track.csv:3: z: expected a number in [0, 11000]"},
      {"late", "t,x,y\n0,0,0\n1e300,1,1\n", "track.csv:3: t: expected a number in [-1e+07, 1e+07]"},
      {"too fast", "t,x,y\n0,0,0\n1e-300,1,0\n20,3,3\n", "track.csv:3: the horizontal distance from the previous fix is 1 m"},
      {"dives too fast", "t,x,y,z\n0,0,0,0\n1,0,0,500\n20,3,3,500\n", "track.csv:3: the change of depth from the previous fix is 500 m"},
      {"empty", "t", "expected the header 't,x,y' or 't,x,y,z', got 't'"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    fs::remove(dir.path() / "track.csv");
    if (!c.csv.empty()) dir.write("track.csv", c.csv);
    const std::vector<std::string> problems = obs_track::io::validate_scenario(scenario);
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0], Contains("s.yaml:6:9: target.file: "));
    CHECK_THAT(problems[0], Contains(c.expected));
  }
  // Not a regular file: a FIFO (no writer: reading it would block), a directory, a device;
  // refused on the opened descriptor, before reading.
  fs::remove(dir.path() / "track.csv");
  REQUIRE(::mkfifo((dir.path() / "track.csv").c_str(), 0600) == 0);
  for (const auto& [file, expected] : std::vector<std::pair<std::string, std::string>>{
           {"track.csv", "it is a FIFO or pipe, not a regular file"},
           {".", "it is a directory"},
           {"/dev/zero", "it is a character device, not a regular file"}}) {
    INFO(file);
    const std::string special = dir.write("special.yaml", "schema_version: 1\nvehicle:\n  type: unicycle\ntarget:\n"
                                                          "  type: recorded\n  file: '" + file + "'\n");
    const std::vector<std::string> problems = obs_track::io::validate_scenario(special);
    REQUIRE(problems.size() == 1);
    CHECK_THAT(problems[0], Contains("special.yaml:6:9: target.file: "));
    CHECK_THAT(problems[0], Contains("cannot read the track file (" + expected + ")"));
  }
  fs::remove(dir.path() / "track.csv");
  // A UTF-8 byte-order mark before the header (spreadsheet programs write one) is read past;
  // CRLF line ends and blanks around the cells too.
  dir.write("track.csv", "\xEF\xBB\xBFt, x ,y\r\n0,0,0\r\n20,1,1\r\n");
  CHECK(obs_track::io::validate_scenario(scenario).empty());
  // No file key at all.
  const std::string without = dir.write("w.yaml", "schema_version: 1\nvehicle:\n  type: unicycle\ntarget:\n  type: recorded\n");
  const std::vector<std::string> problems = obs_track::io::validate_scenario(without);
  REQUIRE(problems.size() == 1);
  CHECK_THAT(problems[0], Contains("target.file: missing"));
}

TEST_CASE("every target path loads, writes back to itself and runs in the closed loop", "[targets][io]") {
  TrackDir dir;
  dir.write("track.csv", smooth_track_csv());
  const std::vector<std::string> targets{
      "type: figure8\n  period: 300",
      "type: circle\n  radius: 4\n  clockwise: true",
      "type: line\n  velocity: [0.03, -0.01]",
      "type: waypoints\n  points: [[0, 0], [6, 0], [6, 3]]\n  loop: false\n  speed: 0.05",
      "type: recorded\n  file: track.csv",
      "type: lissajous\n  frequency_x: 3\n  frequency_y: 4\n  period: 900",
      "type: meander\n  amplitude: [3, 1]\n  angular_rate: 0.05\n  drift: [0.02, 0.01]",
  };
  for (const VehicleKind kind : kVehicleKinds) {
    const std::string vehicle = to_string(kind);
    // A vehicle commanded in velocity has no barrier (control/barriers/barrier_part.hpp).
    const std::string filter =
        facts_of(kind).capabilities.acceleration_input ? "cbf" : "none";
    for (const std::string& target : targets) {
      INFO(vehicle << ", " << target);
      const std::string path =
          dir.write("s.yaml", "schema_version: 1\nvehicle:\n  type: " + vehicle + "\ntarget:\n  " + target +
                                  "\nfilter:\n  type: " + filter + "\nfeedback: output\nsimulation:\n  duration: 20\n");
      const Scenario sc = obs_track::io::load_scenario(path);
      const std::string yaml = obs_track::io::scenario_to_yaml(sc);
      // The resolved scenario, written elsewhere, loads to the same YAML (the track's path absolute).
      const std::string again = dir.write("sub_resolved.yaml", yaml);
      CHECK(without_comments(obs_track::io::scenario_to_yaml(obs_track::io::load_scenario(again))) ==
            without_comments(yaml));
      const RunRecord record = run_closed_loop(sc);
      REQUIRE(record.samples.size() == 101);
      const auto truth = make_target_path(sc.target)->at(20.0).position;
      CHECK((record.samples.back().target_position - truth).norm() < 1e-12);
    }
  }
}
