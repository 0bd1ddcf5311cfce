#pragma once
// The reading toolkit shared by the readers of the scene file's key families (scene_*.hpp,
// joints/): checked keys, texts, names, numbers kept as text, vectors, axes, rotations, yes/no,
// name lists and colour names, each with its file:line:col (scene_values.hpp). Every structural
// problem is a SceneError at the offending node.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/scene/scene_values.hpp"

namespace kinviz {

/// How checkKeys words a key that is not a name (a list, a mapping or null).
enum class KeyNameMessage {
  Kind,        ///< "a key in W is a list, expected a name"
  MustBeName,  ///< "a key in W must be a name"
};

/// Reads the values of one scene file; `source` (the file name or "builtin:NAME") starts every
/// message.
class YamlReader {
 public:
  explicit YamlReader(std::string source);

  /// The name of the file being read, for messages.
  const std::string& source() const { return source_; }

  /// Throws the SceneError `message` at the place of `node`.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;
  /// Throws the SceneError `message` at `at`.
  [[noreturn]] void fail(const SourceLocation& at, const std::string& message) const;

  /// Checks that `map` is a mapping whose keys are names in `allowed`; an unknown key fails with
  /// a "did you mean" and the list of `allowed`. `what` names the mapping in messages.
  void checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
                 const std::string& what, KeyNameMessage not_a_name = KeyNameMessage::Kind) const;
  /// The name of a mapping key; a list, mapping or null key fails (yaml-cpp would only call it
  /// a "bad conversion").
  std::string keyName(const YAML::Node& key, const std::string& what) const;
  /// map[key]; fails at `map` when the key is missing.
  YAML::Node require(const YAML::Node& map, const char* key, const std::string& what) const;

  /// The scalar at `node` with its place, at most `max_length` bytes (docs/limits.md); a list
  /// or mapping fails with `what` + `not_scalar`.
  SourceText boundedScalar(const YAML::Node& node, const std::string& what,
                           const std::string& not_scalar,
                           std::size_t max_length = kMaxNameLength) const;
  /// A text value of at most `max_length` bytes.
  std::string text(const YAML::Node& node, const std::string& what,
                   std::size_t max_length = kMaxNameLength) const;
  /// A name or keyword with its place.
  SourceText name(const YAML::Node& node, const std::string& what) const;
  /// A number or expression with its place (compiled by the builder).
  SourceText scalar(const YAML::Node& node, const std::string& what) const;
  /// scalar(node) when the node exists.
  std::optional<SourceText> optionalScalar(const YAML::Node& node, const std::string& what) const;
  /// name(node) when the node exists.
  std::optional<SourceText> optionalName(const YAML::Node& node, const std::string& what) const;
  /// A label in the markup of render/text/label_markup.hpp (its groups and quotes closed), when
  /// the node exists.
  std::optional<SourceText> optionalLabel(const YAML::Node& node, const std::string& what) const;

  /// A list of 3 numbers [x, y, z] (or 2 for [x, y]).
  SourceVector vec3(const YAML::Node& node, const std::string& what) const;
  /// vec3(node) when the node exists.
  std::optional<SourceVector> optionalVec3(const YAML::Node& node, const std::string& what) const;
  /// An axis letter x, y or z (either case).
  Axis axis(const YAML::Node& node, const std::string& what) const;
  /// An axis letter or a vector.
  AxisDescription axisOrVector(const YAML::Node& node, const std::string& what) const;
  /// axisOrVector(node) when the node exists.
  std::optional<AxisDescription> optionalAxis(const YAML::Node& node,
                                              const std::string& what) const;
  /// {axis: z, angle: 30 deg} or {euler: zyx, angles: [a, b, c]}.
  RotationDescription rotation(const YAML::Node& node, const std::string& what) const;

  /// true/yes/on or false/no/off.
  bool boolean(const YAML::Node& node, const std::string& what) const;
  /// boolean(node) when the node exists.
  std::optional<bool> optionalBoolean(const YAML::Node& node, const std::string& what) const;
  /// A list of names or 'all'; `kind` ("frame", "point") words the message.
  NameList nameList(const YAML::Node& node, const std::string& what, const char* kind) const;

  /// The colour `name` (written at `node`) stands for: a colour name or '#rrggbb'; anything
  /// else fails with a "did you mean".
  std::array<float, 4> namedColor(const YAML::Node& node, const std::string& name,
                                  const std::string& what) const;

 private:
  std::string source_;
};

}  // namespace kinviz
