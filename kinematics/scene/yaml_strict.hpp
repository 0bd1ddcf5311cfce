#pragma once
// Strict YAML: the scene file is exactly one YAML document whose mappings have no duplicate
// keys and whose nodes carry no tags but YAML's own (!!str, !!float, ...). yaml-cpp accepts all
// three (the first of two equal keys wins, a second document after `---` is dropped, `!foo 1.0`
// reads as 1.0); a scene file that relies on any of them is almost surely a mistake, so each is a
// located error.

#include <yaml-cpp/yaml.h>

#include <string>

namespace kinviz {

/// The one document of `yaml`. Throws SceneError of `source`: a byte that is not UTF-8 or a
/// control character other than tab, line feed, carriage return; a YAML syntax error at its place;
/// "a second YAML document" at the second document; "duplicate key 'K' ..., first at L:C" at the
/// second of two equal keys of a mapping; "unknown tag '!T'" at a node with another tag.
YAML::Node loadStrictYaml(const std::string& yaml, const std::string& source);

}  // namespace kinviz
