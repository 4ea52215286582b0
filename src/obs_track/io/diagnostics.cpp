#include "obs_track/io/diagnostics.hpp"

#include <algorithm>
#include <variant>

#include "obs_track/io/input_file.hpp"
#include "obs_track/math/text_excerpt.hpp"

namespace obs_track::io {
namespace {

// "a.b" is within "a", and "a[2]" within "a", but "ab" is not within "a".
bool is_within(std::string_view path, std::string_view root) {
  if (!path.starts_with(root)) return false;
  if (path.size() == root.size()) return true;
  const char next = path[root.size()];
  return next == '.' || next == '[';
}

std::string quote_scalar(const std::string& text) {
  constexpr std::size_t kMaxShown = 60;
  std::string shown;
  for (char c : text) {
    if (c == '\n') shown += "\\n";
    else if (c == '\t') shown += "\\t";
    else shown += c;
  }
  if (shown.size() > kMaxShown) shown = shown.substr(0, kMaxShown) + "...";
  return "'" + shown + "'";
}

// Each problem is one line whatever text it quotes (a key or a --set argument may hold a
// newline or a carriage return): control characters are shown escaped.
std::string single_line(const std::string& text) { return escape_control(text); }

// A problem quotes the input it is about, never more than an excerpt of it: a --set argument of
// megabytes, or a key path built from one, would otherwise be echoed whole (a file's keys and
// values are already quoted short where they are named: quote_scalar).
constexpr std::size_t kArgumentShown = 80;
constexpr std::size_t kProblemShown = 600;

std::string argument_excerpt(std::string_view argument) {
  if (argument.size() <= kArgumentShown) return std::string(argument);
  return std::string(argument.substr(0, kArgumentShown)) + "... (" + std::to_string(argument.size()) + " characters)";
}

// The backstop: a problem longer than kProblemShown keeps its start and its end (where the
// expectation is said) and says how much it left out.
std::string bounded(std::string text) {
  if (text.size() <= kProblemShown) return text;
  const std::size_t head = kProblemShown / 2, tail = kProblemShown / 4;
  const std::size_t cut = text.size() - head - tail;
  return text.substr(0, head) + " ... (" + std::to_string(cut) + " characters not shown) ... " +
         text.substr(text.size() - tail);
}

}  // namespace

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar:
      return is_quoted(node) ? "the quoted text " + quote_scalar(node.Scalar()) : quote_scalar(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map: return "a map";
  }
  return "nothing";
}

void Diagnostics::add_override(std::string key_path, std::string argument) {
  overrides_.push_back({std::move(key_path), std::move(argument)});
}

bool Diagnostics::has_problem_at(std::string_view key_path) const { return problem_paths_.count(key_path) != 0; }

void Diagnostics::report(std::string_view key_path, const YAML::Mark& mark, std::string_view message) {
  problem_paths_.emplace(key_path);
  if (const OverrideOrigin* origin = override_at(key_path)) {
    report_override(origin->argument, message);
  } else {
    report_in_file(mark, message);
  }
}

void Diagnostics::report_in_file(const YAML::Mark& mark, std::string_view message) {
  const bool located = !mark.is_null() && mark.line >= 0 && mark.column >= 0;
  problems_.push_back(
      {located ? 1 : 0, mark.line, mark.column, bounded(single_line(file_position(mark) + ": " + context_ + std::string(message)))});
}

void Diagnostics::report_override(std::string_view argument, std::string_view message) {
  problems_.push_back(
      {2, 0, 0, bounded(single_line("--set " + argument_excerpt(argument) + ": " + context_ + std::string(message)))});
}

std::vector<std::string> Diagnostics::messages() const {
  std::vector<Problem> sorted = problems_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
    if (a.group != b.group) return a.group < b.group;
    if (a.group != 1) return false;  // keep the order they were reported in
    return std::pair(a.line, a.column) < std::pair(b.line, b.column);
  });
  std::vector<std::string> texts;
  for (Problem& problem : sorted) texts.push_back(std::move(problem.text));
  return texts;
}

const Diagnostics::OverrideOrigin* Diagnostics::override_at(std::string_view key_path) const {
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (is_within(key_path, it->key_path)) return &*it;
    if (!context_path_.empty() && is_within(context_path_ + "." + std::string(key_path), it->key_path)) return &*it;
  }
  return nullptr;
}

// yaml-cpp counts lines and columns from 0; editors and compilers count from 1.
std::string Diagnostics::file_position(const YAML::Mark& mark) const {
  if (mark.is_null() || mark.line < 0 || mark.column < 0) return file_;
  return file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::optional<std::string> read_input_text(const std::string& path, Diagnostics& diagnostics, std::string_view what) {
  auto read = read_input_file(path);
  if (auto* problem = std::get_if<InputFileProblem>(&read)) {
    diagnostics.report_in_file(YAML::Mark::null_mark(), "cannot read " + std::string(what) + " (" + problem->reason + ")");
    return std::nullopt;
  }
  return std::move(std::get<std::string>(read));
}

}  // namespace obs_track::io
