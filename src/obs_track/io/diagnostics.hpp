#pragma once
// The problems found in one scenario, each a line the user can act on, located where the
// offending text came from: "FILE:LINE:COL: ..." for the file, "--set ARG: ..." for a value
// given on the command line (its position inside the argument would mean nothing).

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace obs_track::io {

// yaml-cpp tags a quoted scalar "!": it is text, even when it reads like a number.
inline bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

// How a node reads in a message: "'abc'", "the quoted text '0.2'", "nothing",
// "a list of 3 items", "a map". Scalars are shown on one line and cut short.
std::string describe(const YAML::Node& node);

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  // From now on, anything at `key_path` or below it came from `--set argument`. Later calls
  // win over earlier ones, as later overrides replace what earlier ones set.
  void add_override(std::string key_path, std::string argument);

  // "LOCATION: message" for text at `key_path` whose node is at `mark` in the file.
  void report(std::string_view key_path, const YAML::Mark& mark, std::string_view message);
  // "FILE:LINE:COL: message" (or "FILE: message" when `mark` is unknown), for the file itself.
  void report_in_file(const YAML::Mark& mark, std::string_view message);
  // "--set ARG: message", for an override argument that could not be applied.
  void report_override(std::string_view argument, std::string_view message);
  // From now on every message says, after its position, which part of the file it was judged
  // in ("tracker 2: "): a team's trackers are read from the same lines of the file. A key path
  // judged there is also looked for under `path` ("trackers.2") among the overrides.
  void set_context(std::string context, std::string path = {}) {
    context_ = std::move(context);
    context_path_ = std::move(path);
  }

  bool empty() const { return problems_.empty(); }
  // Whether a problem was reported at `key_path` itself (by the reader, say, refusing its value).
  bool has_problem_at(std::string_view key_path) const;
  // The messages in reading order for the user: problems with the whole file first, then those
  // at a position in it by line and column, then those of --set arguments as reported.
  std::vector<std::string> messages() const;

 private:
  struct Problem {
    int group;  // 0: the whole file, 1: a position in it, 2: an override
    int line;
    int column;
    std::string text;
  };
  struct OverrideOrigin {
    std::string key_path;
    std::string argument;
  };
  const OverrideOrigin* override_at(std::string_view key_path) const;
  std::string file_position(const YAML::Mark& mark) const;

  std::string file_;
  std::string context_, context_path_;
  std::vector<OverrideOrigin> overrides_;
  std::vector<Problem> problems_;
  std::set<std::string, std::less<>> problem_paths_;
};

// The text of an input file (io/input_file.hpp: a regular file, size-limited); nullopt after
// reporting "cannot read <what> (reason)" to `diagnostics` when it cannot be read. `what` names the
// file in the message: "file" for a scenario, "the sweep file", "the calibration file".
std::optional<std::string> read_input_text(const std::string& path, Diagnostics& diagnostics,
                                           std::string_view what = "file");

}  // namespace obs_track::io
