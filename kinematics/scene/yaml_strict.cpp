#include "kinematics/scene/yaml_strict.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <cstdio>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "kinematics/multibody/utf8_text.hpp"
#include "kinematics/scene/scene_values.hpp"
#include "kinematics/scene/yaml_location.hpp"

namespace kinviz {

namespace {

// yaml-cpp's tag of a node without an explicit tag: "?" for a plain scalar or a collection,
// "!" for a quoted scalar, "" for a null; YAML's own tags (!!str, !!float, ...) are known too.
bool knownTag(const std::string& tag) {
  return tag.empty() || tag == "?" || tag == "!" || tag.rfind("tag:yaml.org,2002:", 0) == 0;
}

// Visits every node once: an alias (*a) shares its anchor's node and mark, so a collection whose
// start was seen before is not walked again (nested aliases would otherwise cost 2^depth).
void checkNode(const YAML::Node& node, const std::string& source,
               std::unordered_set<int>& seen_at) {
  if ((node.IsSequence() || node.IsMap()) && !seen_at.insert(node.Mark().pos).second) return;
  if (!knownTag(node.Tag()))
    failAt(source, node,
           "unknown tag '" + excerpt(node.Tag()) +
               "', expected a value without a tag (or one of YAML's own, such as !!str)");
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) checkNode(item, source, seen_at);
  } else if (node.IsMap()) {
    std::unordered_map<std::string, SourceLocation> seen;
    for (const auto& kv : node) {
      checkNode(kv.first, source, seen_at);
      if (kv.first.IsScalar()) {
        const auto [it, inserted] = seen.emplace(kv.first.Scalar(), yamlLocation(kv.first));
        if (!inserted)
          failAt(source, kv.first,
                 "duplicate key '" + excerpt(kv.first.Scalar()) + "', first at line " +
                     std::to_string(it->second.line) + ", column " +
                     std::to_string(it->second.column) + "; expected each key once in a mapping");
      }
      checkNode(kv.second, source, seen_at);
    }
  }
}

// The text itself, before YAML reads it: UTF-8 without control characters other than tab, line
// feed and carriage return (YAML's printable characters). yaml-cpp would read a NUL byte as an
// "unknown escape character" and pass other bytes into names.
void checkText(const std::string& yaml, const std::string& source) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < yaml.size();) {
    const auto u = static_cast<unsigned char>(yaml[i]);
    const std::size_t n = utf8SequenceLength(yaml, i);
    char code[8];
    std::snprintf(code, sizeof code, "0x%02x", unsigned(u));
    if (n == 0)
      throw SceneError(
          source, line, column,
          std::string("the byte ") + code + " is not UTF-8 text, expected a scene file in UTF-8");
    if ((u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f)
      throw SceneError(source, line, column,
                       std::string("control character ") + code +
                           " in the file, expected text (tab, line feed and carriage return are "
                           "the only control characters YAML allows)");
    if (u == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

// Where a second YAML document starts: the events of the first are skipped, the first event of
// the second one stops the parse (its first node's place, or the document's start when it is
// empty). yaml-cpp's LoadAll builds every document instead, and on some malformed texts
// (", b]: [a, b]: 1") it builds nodes without end until memory runs out.
class SecondDocument : public YAML::EventHandler {
 public:
  struct Found {
    YAML::Mark mark;
  };
  explicit SecondDocument(bool stop) : stop_(stop) {}
  void OnDocumentStart(const YAML::Mark& m) override { start_ = m; }
  void OnDocumentEnd() override { node(start_); }
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) const {
    if (stop_) throw Found{m};
  }
  bool stop_;
  YAML::Mark start_;
};

std::optional<YAML::Mark> secondDocument(const std::string& yaml) {
  std::istringstream in(yaml);
  YAML::Parser parser(in);
  SecondDocument skip(false), stop(true);
  if (!parser.HandleNextDocument(skip)) return std::nullopt;
  try {
    parser.HandleNextDocument(stop);
  } catch (const SecondDocument::Found& found) {
    return found.mark;
  }
  return std::nullopt;
}

}  // namespace

YAML::Node loadStrictYaml(const std::string& yaml, const std::string& source) {
  checkText(yaml, source);
  YAML::Node root;
  std::optional<YAML::Mark> second;
  try {
    root = YAML::Load(yaml);
    second = secondDocument(yaml);
  } catch (const YAML::DeepRecursion& e) {  // parse_scene's own limit normally comes first
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1,
                     "lists and mappings nested too deeply (see docs/limits.md)");
  } catch (const YAML::ParserException& e) {
    throw SceneError(source, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
  if (second)
    throw SceneError(
        source, second->line + 1, second->column + 1,
        "a second YAML document, expected one scene per file (remove the '---' before it)");
  std::unordered_set<int> seen_at;
  checkNode(root, source, seen_at);
  return root;
}

}  // namespace kinviz
