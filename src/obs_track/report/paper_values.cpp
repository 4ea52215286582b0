#include "obs_track/report/paper_values.hpp"

#include <sstream>
#include <stdexcept>
#include <variant>
#include <vector>

#include "obs_track/io/input_file.hpp"

namespace obs_track {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  return out;
}

}  // namespace

std::map<std::string, std::map<std::string, double>> read_paper_values(const std::string& path) {
  auto read = io::read_input_file(path);
  if (auto* problem = std::get_if<io::InputFileProblem>(&read))
    throw std::runtime_error(path + ": cannot read file (" + problem->reason + ")");
  std::istringstream in(std::get<std::string>(read));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  if (header.empty() || header[0] != "scenario") throw std::runtime_error(path + ":1: expected a header starting with 'scenario'");
  std::map<std::string, std::map<std::string, double>> values;
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split(line);
    if (f.size() != header.size())
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected " + std::to_string(header.size()) + " fields");
    for (std::size_t i = 1; i < f.size(); ++i) {
      if (f[i].empty()) continue;
      try {
        values[f[0]][header[i]] = std::stod(f[i]);
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": '" + f[i] + "' is not a number");
      }
    }
  }
  return values;
}

}  // namespace obs_track
