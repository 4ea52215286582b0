#include "obs_track/io/overrides.hpp"

#include <algorithm>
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
    parsed.value = YAML::Load(argument.substr(equals + 1));
  } catch (const YAML::Exception& error) {
    diagnostics.report_override(argument, "YAML syntax error in the value: " + error.msg);
    return std::nullopt;
  }
  return parsed;
}

std::string join(const std::vector<std::string>& keys, std::size_t count) {
  std::string path;
  for (std::size_t i = 0; i < count; ++i) path += (i == 0 ? "" : ".") + keys[i];
  return path;
}

// A list's item by its number from 1 (a team's `trackers.2`, as the file's messages number them);
// nullopt, after reporting, when `key` is no such number.
std::optional<std::size_t> item_of(const YAML::Node& list, const std::string& key, const Override& change,
                                   std::size_t depth, const std::string& argument, Diagnostics& diagnostics) {
  std::size_t number = 0;
  const bool digits = !key.empty() && key.size() < 10 && std::all_of(key.begin(), key.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  if (digits) number = static_cast<std::size_t>(std::stoul(key));
  if (!digits || number < 1 || number > list.size()) {
    diagnostics.report_override(argument, "cannot set '" + join(change.keys, change.keys.size()) + "': '" +
                                              join(change.keys, depth) + "' is a list of " + std::to_string(list.size()) +
                                              " items: expected an item number from 1 to " + std::to_string(list.size()) +
                                              ", got '" + key + "'");
    return std::nullopt;
  }
  return number - 1;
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

void apply_override(YAML::Node& document, const Override& change, const std::string& argument,
                    Diagnostics& diagnostics) {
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
  for (const std::string& argument : arguments) {
    const std::optional<Override> change = parse_override(argument, diagnostics);
    if (change && document.IsMap()) apply_override(document, *change, argument, diagnostics);
  }
}

}  // namespace obs_track::io
