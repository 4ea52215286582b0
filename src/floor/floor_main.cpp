// obs_track_floor SCENARIO INPUTS [KEY=VALUE ...]
// The bare-integration program of `obs_track bench --process`: a whole process that reads the
// scenario (for its plant and its CVODE settings) and a file of recorded inputs, integrates the
// plant under them exactly as the run did (sim/integration_floor.hpp: the same CvodeIntegrator,
// root function and re-initialisation per sample), prints the final state and exits. No
// measurement, estimator, controller, recorder or output file: what no run of the scenario can
// do without, as a process. A benchmark's tool, built beside obs_track and not installed.
//
// INPUTS (written by `obs_track bench --process`): the initial state on the first line, then one
// line per sample with the input held over it, every number as a hexadecimal float (exact).
// Prints the final state (hexadecimal floats), then the process's CPU seconds at the start of
// main and after reading, before the integration.

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/sim/integration_floor.hpp"

namespace {

std::vector<Eigen::VectorXd> read_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the recorded inputs");
  std::vector<Eigen::VectorXd> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      char* end = nullptr;
      v.push_back(std::strtod(w.c_str(), &end));
      if (end == w.c_str() || *end != '\0')
        throw std::runtime_error(path + ":" + std::to_string(rows.size() + 1) + ": '" + w + "' is not a number");
    }
    rows.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  if (rows.empty()) throw std::runtime_error(path + ": no initial state");
  return rows;
}

double cpu_seconds() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  // The CPU time of the process's start (exec, the dynamic loader, static initialisers) and,
  // below, of reading the scenario and the inputs: printed so that the benchmark can say how
  // much of this process is not the integration.
  const double started = cpu_seconds();
  if (argc < 3) {
    std::cerr << "usage: obs_track_floor SCENARIO INPUTS [KEY=VALUE ...]\n";
    return 2;
  }
  try {
    std::vector<std::string> overrides(argv + 3, argv + argc);
    const obs_track::Scenario sc = obs_track::io::load_scenario(argv[1], overrides);
    std::vector<Eigen::VectorXd> rows = read_rows(argv[2]);
    const Eigen::VectorXd initial = rows.front();
    rows.erase(rows.begin());
    const double read = cpu_seconds();
    const obs_track::FloorResult f = obs_track::integrate_recorded_inputs(sc, initial, rows);
    for (Eigen::Index i = 0; i < f.final_state.size(); ++i) std::printf("%s%a", i ? " " : "", f.final_state[i]);
    std::printf("\n%.9f %.9f\n", started, read);
  } catch (const std::exception& e) {
    std::cerr << "obs_track_floor: " << e.what() << '\n';
    return 3;
  }
  return 0;
}
