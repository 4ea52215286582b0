#include "obs_track/io/overrides.hpp"
#include "obs_track/io/yaml_stream.hpp"
#include "obs_track/io/yaml_syntax.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>
#include <optional>
#include <string_view>

namespace obs_track::io {
namespace {

struct Override {
  std::vector<std::string> keys;  // "filter.gamma" -> {"filter", "gamma"}
  YAML::Node value;
};

std::vector<std::string> split_key_path(std::string_view path) {
  std::vector<std::string> keys;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    keys.emplace_back(path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) return keys;
    start = dot + 1;
  }
}

std::optional<Override> parse_override(const std::string& argument, Diagnostics& diagnostics) {
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos) {
    diagnostics.report_override(argument, "expected KEY.PATH=VALUE, as in filter.gamma=0.2 (no '=' found)");
    return std::nullopt;
  }
  Override parsed{split_key_path(std::string_view(argument).substr(0, equals)), {}};
  for (const std::string& key : parsed.keys) {
    if (key.empty()) {
      diagnostics.report_override(argument, equals == 0 ? "expected KEY.PATH=VALUE, as in filter.gamma=0.2 (the key is empty)"
                                                        : "expected KEY.PATH=VALUE, as in filter.gamma=0.2 (empty name in the key path)");
      return std::nullopt;
    }
  }
  try {
    // Exactly one YAML document: YAML::Load reads the first and drops the rest, so
    // "filter.gamma=0.3\n---\n0.5" would set 0.3 and say nothing of the 0.5.
    const std::string value = argument.substr(equals + 1);
    const StreamOutline outline = outline_stream(value);
    if (outline.stuck || outline.documents > 1) {
      diagnostics.report_override(argument, outline.stuck ? "YAML syntax error in the value (the parser cannot go on)"
                                                          : "expected one YAML value, found " +
                                                                std::to_string(outline.documents) +
                                                                " documents (a '---' or '...' line separates them)");
      return std::nullopt;
    }
    parsed.value = YAML::Load(value);
  } catch (const YAML::Exception& error) {
    diagnostics.report_override(argument, yaml_syntax_problem(error, "YAML syntax error in the value: "));
    return std::nullopt;
  }
  return parsed;
}

std::string join(const std::vector<std::string>& keys, std::size_t count) {
  std::string path;
  for (std::size_t i = 0; i < count; ++i) path += (i == 0 ? "" : ".") + keys[i];
  return path;
}

// The 0-based item a key names in a list of `size` items ("2" is the second), or nullopt.
std::optional<std::size_t> list_item(const std::string& key, std::size_t size) {
  const bool digits = !key.empty() && key.size() < 10 &&
                      std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) return std::nullopt;
  const std::size_t number = static_cast<std::size_t>(std::stoul(key));
  if (number < 1 || number > size) return std::nullopt;
  return number - 1;
}

// A list's item by its number from 1 (a team's `trackers.2`, as the file's messages number them);
// nullopt, after reporting, when `key` is no such number.
std::optional<std::size_t> item_of(const YAML::Node& list, const std::string& key, const Override& change,
                                   std::size_t depth, const std::string& argument, Diagnostics& diagnostics) {
  const std::optional<std::size_t> item = list_item(key, list.size());
  if (!item) {
    diagnostics.report_override(argument, "cannot set '" + join(change.keys, change.keys.size()) + "': '" +
                                              join(change.keys, depth) + "' is a list of " + std::to_string(list.size()) +
                                              " items: expected an item number from 1 to " + std::to_string(list.size()) +
                                              ", got '" + key + "'");
    return std::nullopt;
  }
  return *item;
}

// Walks down to the map (or list) that holds the last key, creating missing maps on the way; a
// list is entered by an item's number from 1. Returns the number of leading keys that existed
// before, or nullopt (after reporting) when a key on the way holds something else.
std::optional<std::size_t> descend(YAML::Node& node, const Override& change, const std::string& argument,
                                   Diagnostics& diagnostics) {
  std::size_t existing = change.keys.size() - 1;
  for (std::size_t i = 0; i + 1 < change.keys.size(); ++i) {
    if (node.IsSequence()) {
      const std::optional<std::size_t> item = item_of(node, change.keys[i], change, i, argument, diagnostics);
      if (!item) return std::nullopt;
      YAML::Node next = node[*item];
      if (!next.IsMap()) {
        diagnostics.report_override(argument, "cannot set '" + join(change.keys, change.keys.size()) + "': '" +
                                                  join(change.keys, i + 1) + "' is not a map (it is " +
                                                  describe(next) + ")");
        return std::nullopt;
      }
      node.reset(next);
      continue;
    }
    YAML::Node next = node[change.keys[i]];
    if (!next.IsDefined() || next.IsNull()) {
      existing = std::min(existing, i);
      next = YAML::Node(YAML::NodeType::Map);  // assigns into the document
    } else if (!next.IsMap() && !next.IsSequence()) {
      diagnostics.report_override(argument, "cannot set '" + join(change.keys, change.keys.size()) + "': '" +
                                                join(change.keys, i + 1) + "' is not a map (it is " +
                                                describe(next) + ")");
      return std::nullopt;
    }
    node.reset(next);  // rebinds the handle; `node = next` would overwrite the node itself
  }
  return existing;
}

// The nodes that YAML aliases share with their anchors. yaml-cpp gives an alias the anchor's node
// itself, so a change made through one path would reach every other user of the anchor; such a
// node is met twice on a walk of the document, at the one position (mark) of its anchor.
class SharedNodes {
 public:
  explicit SharedNodes(const YAML::Node& document) { count(document); }
  bool shared(const YAML::Node& node) const {
    const auto it = counts_.find(key(node.Mark()));
    return !node.Mark().is_null() && it != counts_.end() && it->second > 1;
  }

 private:
  static std::tuple<int, int, int> key(const YAML::Mark& m) { return {m.pos, m.line, m.column}; }
  void count(const YAML::Node& node) {
    if (!node.IsDefined() || node.Mark().is_null()) return;
    if (++counts_[key(node.Mark())] > 1) return;  // a shared node's insides are counted once
    if (node.IsMap())
      for (const auto& entry : node) count(entry.second);
    else if (node.IsSequence())
      for (const auto& item : node) count(item);
  }
  std::map<std::tuple<int, int, int>, int> counts_;
};

// A copy of `node` that shares nothing with it, nor within itself (an alias inside it becomes its
// own copy too); `budget` bounds the values it may create, so that a file of nested aliases
// (a few lines that stand for billions of values) cannot exhaust memory here.
YAML::Node unshared_copy(const YAML::Node& node, std::size_t& budget) {
  if (budget == 0) throw std::length_error("the value expands, through its aliases, to too many values");
  --budget;
  if (node.IsMap()) {
    YAML::Node copy(YAML::NodeType::Map);
    for (const auto& entry : node) copy.force_insert(YAML::Clone(entry.first), unshared_copy(entry.second, budget));
    return copy;
  }
  if (node.IsSequence()) {
    YAML::Node copy(YAML::NodeType::Sequence);
    for (const auto& item : node) copy.push_back(unshared_copy(item, budget));
    return copy;
  }
  return YAML::Clone(node);
}

// Puts `fresh` where the container `path[depth]` holds its key: a map's entry is replaced (not
// assigned into, which would change the shared node); a list is rebuilt with the item replaced,
// and the rebuilt list put into its own container the same way.
struct PathStep {
  YAML::Node container;
  std::string key;       // a map's key, or
  std::size_t item = 0;  // a list's item (0-based)
};

void replace_at(std::vector<PathStep>& path, std::size_t depth, const YAML::Node& fresh) {
  PathStep& step = path[depth];
  if (step.container.IsMap()) {
    step.container.remove(step.key);
    step.container[step.key] = fresh;
    return;
  }
  YAML::Node rebuilt(YAML::NodeType::Sequence);
  for (std::size_t j = 0; j < step.container.size(); ++j)
    rebuilt.push_back(j == step.item ? fresh : step.container[j]);
  if (depth > 0) replace_at(path, depth - 1, rebuilt);
  step.container.reset(rebuilt);
}

// Makes every node on the override's path its own before the change: one that an alias shares is
// replaced, in its container, by a copy that shares nothing, so that the change reaches this path
// alone and the anchor's other users keep their values. Stops where the path leaves the document
// (descend() reports what is wrong there).
void unshare_path(YAML::Node& document, const Override& change, const SharedNodes& shared) {
  std::vector<PathStep> path;
  YAML::Node node;
  node.reset(document);
  for (const std::string& key : change.keys) {
    PathStep step;
    step.container.reset(node);
    YAML::Node next;
    if (node.IsMap()) {
      step.key = key;
      next.reset(node[key]);
    } else if (node.IsSequence()) {
      const std::optional<std::size_t> item = list_item(key, node.size());
      if (!item) return;
      step.item = *item;
      next.reset(node[step.item]);
    } else {
      return;
    }
    if (!next.IsDefined()) return;
    path.push_back(step);
    if (shared.shared(next)) {
      std::size_t budget = 1000000;
      const YAML::Node copy = unshared_copy(next, budget);
      replace_at(path, path.size() - 1, copy);
      next.reset(copy);
    }
    node.reset(next);
  }
}

void apply_override(YAML::Node& document, const Override& change, const std::string& argument,
                    Diagnostics& diagnostics, const SharedNodes& shared) {
  try {
    unshare_path(document, change, shared);
  } catch (const std::length_error& e) {
    diagnostics.report_override(argument, std::string("cannot set it: ") + e.what());
    return;
  }
  YAML::Node node;
  node.reset(document);
  const std::optional<std::size_t> existing = descend(node, change, argument, diagnostics);
  if (!existing) return;
  if (node.IsSequence()) {
    const std::optional<std::size_t> item =
        item_of(node, change.keys.back(), change, change.keys.size() - 1, argument, diagnostics);
    if (!item) return;
    node[*item] = change.value;
  } else {
    node[change.keys.back()] = change.value;
  }
  // Everything from the first key the override created (or the key it replaced) downward
  // came from this argument.
  diagnostics.add_override(join(change.keys, *existing + 1), argument);
}

}  // namespace

void apply_overrides(YAML::Node& document, const std::vector<std::string>& arguments,
                     Diagnostics& diagnostics) {
  if (arguments.empty()) return;
  const SharedNodes shared(document);
  for (const std::string& argument : arguments) {
    const std::optional<Override> change = parse_override(argument, diagnostics);
    if (change && document.IsMap()) apply_override(document, *change, argument, diagnostics, shared);
  }
}

std::string override_text(const YAML::Node& node) {
  if (node.IsScalar() && !is_quoted(node)) return node.Scalar();
  if (node.IsScalar()) {
    std::string out = "\"";
    for (char c : node.Scalar()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  // Flow style all the way down: a node written in block style keeps that style when emitted
  // (yaml-cpp), so a list of maps in a sweep file's block style would come out on many lines.
  YAML::Node flow = YAML::Clone(node);
  std::vector<YAML::Node> pending{flow};
  while (!pending.empty()) {
    YAML::Node n = pending.back();
    pending.pop_back();
    if (n.IsSequence() || n.IsMap()) n.SetStyle(YAML::EmitterStyle::Flow);
    if (n.IsSequence())
      for (YAML::Node child : n) pending.push_back(child);
    if (n.IsMap())
      for (auto it = n.begin(); it != n.end(); ++it) pending.push_back(it->second);
  }
  YAML::Emitter emitter;
  emitter << YAML::Flow << flow;
  return emitter.c_str();
}

}  // namespace obs_track::io
