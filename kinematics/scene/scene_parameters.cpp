#include "kinematics/scene/scene_parameters.hpp"

#include <string>

#include "kinematics/scene/build_context.hpp"
#include "kinematics/scene/yaml_location.hpp"
#include "kinematics/scene/yaml_reader.hpp"

namespace kinviz {

void readParameters(const YAML::Node& root, ParametersDescription& out, const YamlReader& r) {
  const YAML::Node node = root[kParametersKey];
  if (!node) return;
  if (!node.IsMap()) r.fail(node, "parameters must be a mapping of names to numbers");
  for (const auto& kv : node) {
    const std::string name = r.keyName(kv.first, "parameters");
    if (name.size() > kMaxNameLength) r.text(kv.first, "parameter name");
    if (name == "t" || name == "pi" || name == "e" || name == "deg")
      r.fail(kv.first, "parameter name '" + name + "' is reserved (t, pi, e and deg are built in)");
    out.push_back({SourceText{name, yamlLocation(kv.first), kv.first.Tag() == "!"},
                   r.scalar(kv.second, "parameter '" + name + "'")});
  }
}

void buildParameters(const ParametersDescription& parameters, BuildContext& b) {
  for (const auto& [key, value] : parameters) {
    const std::string& name = key.text;
    double v;
    if (const Override* over = b.findOverride(name)) {
      b.used_overrides.insert(name);
      try {
        v = b.number(SourceText{over->value, {1, 1}, false}, "--set " + name);
      } catch (const SceneError& e) {
        throw BuildContext::overrideError(name, e);
      }
    } else {
      v = b.number(value, "parameter '" + name + "'");
    }
    b.scene.parameters[name] = v;
  }
}

}  // namespace kinviz
