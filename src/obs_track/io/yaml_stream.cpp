#include "obs_track/io/yaml_stream.hpp"

#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace obs_track::io {
namespace {

// Remembers where the current document starts and what its root is; ignores everything else.
class OutlineHandler final : public YAML::EventHandler {
 public:
  YAML::Mark document_start;
  YAML::Mark root;
  bool root_seen = false;
  bool root_is_null = false;

  void OnDocumentStart(const YAML::Mark& mark) override {
    document_start = mark;
    root_seen = false;
    root_is_null = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark, bool is_null) {
    if (root_seen) return;
    root_seen = true;
    root = mark;
    root_is_null = is_null;
  }
};

}  // namespace

StreamOutline outline_stream(const std::string& text) {
  std::istringstream input(text);
  YAML::Parser parser(input);
  OutlineHandler handler;
  StreamOutline outline;
  int previous_start = -1;
  while (parser.HandleNextDocument(handler)) {
    // Every document consumes at least one token; one that starts where the last one did means
    // the parser is stuck on a token it cannot place.
    if (handler.document_start.pos == previous_start) {
      outline.stuck = true;
      outline.stuck_at = handler.document_start;
      return outline;
    }
    previous_start = handler.document_start.pos;
    ++outline.documents;
    if (outline.documents == 1) outline.first_is_null = handler.root_is_null;
    if (outline.documents == 2) outline.second_root = handler.root;
  }
  return outline;
}

}  // namespace obs_track::io
