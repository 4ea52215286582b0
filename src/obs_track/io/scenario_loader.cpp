#include "obs_track/io/scenario_loader.hpp"
#include "obs_track/math/sha256.hpp"
#include "obs_track/io/yaml_syntax.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "obs_track/io/diagnostics.hpp"
#include "obs_track/io/map_reader.hpp"
#include "obs_track/io/overrides.hpp"
#include "obs_track/io/scenario_schema.hpp"
#include "obs_track/io/team_reader.hpp"
#include "obs_track/io/yaml_stream.hpp"

namespace obs_track::io {
namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

// The file's one document, which must be a map; nullopt after reporting otherwise.
std::optional<YAML::Node> parse_document(const std::string& text, Diagnostics& diagnostics) {
  StreamOutline outline;
  YAML::Node document;
  try {
    // The outline first: YAML::LoadAll can loop forever (yaml_stream.hpp); YAML::Load reads
    // only the first document and cannot.
    outline = outline_stream(text);
    if (!outline.stuck && outline.documents == 1 && !outline.first_is_null) document = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    diagnostics.report_in_file(error.mark, yaml_syntax_problem(error));
    return std::nullopt;
  }
  if (outline.stuck) {
    const std::size_t at = static_cast<std::size_t>(std::max(0, outline.stuck_at.pos));
    const std::string token = at < text.size() ? std::string(1, text[at]) : std::string("end of file");
    diagnostics.report_in_file(outline.stuck_at, "YAML syntax error: unexpected '" + token + "'");
    return std::nullopt;
  }
  if (outline.documents == 0 || (outline.documents == 1 && outline.first_is_null)) {
    diagnostics.report_in_file(YAML::Mark::null_mark(), "the file is empty (a scenario needs at least 'schema_version: 1')");
    return std::nullopt;
  }
  if (outline.documents > 1) {
    diagnostics.report_in_file(outline.second_root, "expected one YAML document, found " +
                                                        std::to_string(outline.documents) + " (a second starts here)");
    return std::nullopt;
  }
  if (!document.IsMap()) {
    diagnostics.report_in_file(document.Mark(), "expected a map of settings at the top level, got " + describe(document));
    return std::nullopt;
  }
  return document;
}

// The file's text, or nullopt when it cannot be read (reported).
using Source = std::optional<std::string>;

Scenario read(const std::string& path, const Source& text, const std::vector<std::string>& overrides,
              LimitPolicy limits, Diagnostics& diagnostics) {
  Scenario scenario;
  scenario.source_path = path;
  if (text) scenario.source_sha256 = sha256_hex(*text);
  scenario.name = std::filesystem::path(path).stem().string();
  std::optional<YAML::Node> document;
  if (text) document = parse_document(*text, diagnostics);
  YAML::Node root = document.value_or(YAML::Node());
  apply_overrides(root, overrides, diagnostics);
  if (!document) return scenario;
  if (is_team_document(root)) {
    read_team_scenario(root, scenario, diagnostics, limits);
    return scenario;
  }
  MapReader reader(diagnostics, root, "", root.Mark());
  reader.set_limit_policy(limits);
  read_scenario(reader, scenario);
  reader.finish();
  refuse_team_barriers(root, scenario, diagnostics);
  return scenario;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> errors)
    : std::runtime_error(join_lines(errors)), errors_(std::move(errors)) {}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides, LimitPolicy limits) {
  Diagnostics diagnostics(path);
  const Source text = read_input_text(path, diagnostics);
  Scenario scenario = read(path, text, overrides, limits, diagnostics);
  if (!diagnostics.empty()) throw ScenarioError(diagnostics.messages());
  return scenario;
}

std::vector<std::string> validate_scenario(const std::string& path, const std::vector<std::string>& overrides,
                                           LimitPolicy limits) {
  Diagnostics diagnostics(path);
  const Source text = read_input_text(path, diagnostics);
  read(path, text, overrides, limits, diagnostics);
  return diagnostics.messages();
}

std::vector<std::string> validate_scenario_text(const std::string& text, const std::string& name,
                                                const std::vector<std::string>& overrides, LimitPolicy limits) {
  Diagnostics diagnostics(name);
  read(name, text, overrides, limits, diagnostics);
  return diagnostics.messages();
}

Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides, LimitPolicy limits) {
  Diagnostics diagnostics(name);
  Scenario scenario = read(name, text, overrides, limits, diagnostics);
  if (!diagnostics.empty()) throw ScenarioError(diagnostics.messages());
  return scenario;
}

}  // namespace obs_track::io
