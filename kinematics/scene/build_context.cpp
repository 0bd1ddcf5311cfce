#include "kinematics/scene/build_context.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "kinematics/dynamics/force_law.hpp"
#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/scene_description.hpp"
#include "kinematics/spatial/euler.hpp"
#include "kinematics/spatial/rotation.hpp"

namespace kinviz {

BuildContext::BuildContext(const SceneDescription& d, const std::vector<Override>& o)
    : description(d), source(d.source), overrides(o) {}

void BuildContext::fail(const SourceLocation& at, const std::string& message) const {
  throw SceneError(source, at.line, at.column, message);
}

std::vector<std::string> BuildContext::parameterNames() const {
  std::vector<std::string> names{"deg"};
  for (const auto& [k, v] : scene.parameters) names.push_back(k);
  std::sort(names.begin(), names.end());
  return names;
}

const Override* BuildContext::findOverride(const std::string& name) const {
  const auto over = std::find_if(overrides.begin(), overrides.end(),
                                 [&](const Override& o) { return o.name == name; });
  return over != overrides.end() ? &*over : nullptr;
}

SceneError BuildContext::overrideError(const std::string& name, const SceneError& e) {
  return SceneError("--set", 1, int(name.size()) + 1 + std::max(1, e.column()), e.message());
}

std::string BuildContext::overridesNote() const {
  std::string note;
  for (const Override& o : overrides)
    note += (note.empty() ? " (with --set " : ", --set ") + excerpt(o.name + "=" + o.value);
  return note.empty() ? note : note + ")";
}

Expression BuildContext::expression(const SourceText& node, const std::string& what, bool law,
                                    const ExpressionSymbols* symbols) const {
  try {
    const auto& params = scene.parameters;
    const ParameterLookup lookup = [&params](std::string_view name) -> std::optional<double> {
      const auto it = params.find(name);
      if (it == params.end()) return std::nullopt;
      return it->second;
    };
    if (law) return compileForceLaw(node.text, scene.model, lookup, parameterNames());
    if (symbols) return Expression::parseWith(node.text, lookup, parameterNames(), *symbols);
    return Expression::parseWith(node.text, lookup, parameterNames());
  } catch (const ExpressionError& e) {
    const int quote = node.quoted ? 1 : 0;  // quoted scalars start one column later
    const int col = node.at.column + quote + e.column() - 1;
    throw SceneError(source, node.at.line, col,
                     "in " + what + " '" + excerpt(node.text) + "': " + e.detail());
  }
}

double BuildContext::number(const SourceText& node, const std::string& what) const {
  const Expression e = expression(node, what);
  if (e.dependsOnTime()) fail(node.at, what + " must not depend on time t");
  const double v = e.value(0.0);
  if (!std::isfinite(v))
    fail(node.at, what + " is not a finite number (got " + excerpt(node.text) + ")");
  return v;
}

double BuildContext::positive(const SourceText& node, const std::string& what) const {
  const double v = number(node, what);
  if (!(v > 0.0)) fail(node.at, what + " must be greater than 0");
  return v;
}

Eigen::Vector3d BuildContext::vec3(const SourceVector& node, const std::string& what) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < node.components.size(); ++i)
    v(Eigen::Index(i)) = number(node.components[i], what + " component " + std::to_string(i + 1));
  return v;
}

Eigen::Vector3d BuildContext::axisOrVector(const AxisDescription& node,
                                           const std::string& what) const {
  if (node.named) return axisVector(*node.named);
  const Eigen::Vector3d v = vec3(node.vector, what);
  if (v.norm() < 1e-12) fail(node.at, what + " must not be the zero vector");
  return v.normalized();
}

Eigen::Matrix3d BuildContext::rotation(const RotationDescription& node,
                                       const std::string& what) const {
  if (node.axis_angle) {
    const Eigen::Vector3d a = axisOrVector(node.axis, what + " axis");
    return Eigen::AngleAxisd(number(node.angle, what + " angle"), a).toRotationMatrix();
  }
  return eulerToRotation(node.sequence, vec3(node.angles, what + " angles"));
}

NumberCompiler BuildContext::numberCompiler() const {
  return [this](const SourceText& text, const std::string& what) { return number(text, what); };
}

std::string BuildContext::rollingHint(const std::string& name,
                                      const std::vector<std::string>& names) const {
  // W.carrier, W.travel, W.contact: the inner parts of rolling joint W, asked for by name.
  const auto dot = name.rfind('.');
  if (dot != std::string::npos && rolling_contacts.count(name.substr(0, dot)) > 0) {
    const std::string wheel = name.substr(0, dot);
    return ": it is a part inside the rolling joint of '" + wheel +
           "'; its contact point is a point of its own, expected {name: K, contact: " + wheel +
           "} in points";
  }
  return didYouMean(name, names);
}

int BuildContext::frameRef(const SourceText& node, const std::string& what) const {
  const std::string& name = node.text;
  const int i = scene.model.frameIndex(name);
  if (i < 0) {
    std::vector<std::string> names;
    for (const auto& f : scene.model.frames) names.push_back(f.name);
    fail(node.at, what + " '" + name + "' is not a frame" + rollingHint(name, names));
  }
  return i;
}

int BuildContext::pointRef(const SourceText& node, const std::string& what) const {
  const std::string& name = node.text;
  const int i = scene.model.pointIndex(name);
  if (i < 0) {
    std::vector<std::string> names;
    for (const auto& p : scene.model.points) names.push_back(p.name);
    fail(node.at, what + " '" + name + "' is not a point" + rollingHint(name, names));
  }
  return i;
}

}  // namespace kinviz
