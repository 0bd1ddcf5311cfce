#include "app/cli/configuration_options.hpp"

#include <cstdio>

#include "app/cli/args.hpp"
#include "app/io/scene_source.hpp"
#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/multibody/evaluate.hpp"

namespace kinviz {

namespace {

// Splits at the commas outside parentheses.
std::vector<std::string> items(const std::string& text) {
  std::vector<std::string> out(1);
  int depth = 0;
  for (const char c : text) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  return out;
}

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::vector<CoordinateSetting> parseConfiguration(const std::vector<std::string>& q,
                                                  const std::vector<std::string>& qd,
                                                  const std::vector<std::string>& qdd) {
  std::vector<CoordinateSetting> out;
  const auto add = [&](const std::vector<std::string>& values, const char* option,
                       std::string CoordinateSetting::*part) {
    for (const std::string& value : values) {
      for (const std::string& item : items(value)) {
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
          throw UsageError(std::string("option --") + option + ": '" + item +
                           "' is not NAME=VALUE, expected e.g. --" + option + " theta1=40deg");
        const std::string name = item.substr(0, eq);
        CoordinateSetting* s = nullptr;
        for (CoordinateSetting& c : out)
          if (c.name == name) s = &c;
        if (!s) {
          out.push_back({name, "", "", ""});
          s = &out.back();
        }
        if (!((*s).*part).empty())
          throw UsageError(std::string("option --") + option + ": '" + name +
                           "' is given twice, expected one value per coordinate");
        (*s).*part = item.substr(eq + 1);
      }
    }
  };
  add(q, "q", &CoordinateSetting::q);
  add(qd, "qd", &CoordinateSetting::qd);
  add(qdd, "qdd", &CoordinateSetting::qdd);
  return out;
}

std::vector<Override> configurationOverrides(const Scene& scene,
                                             const std::vector<CoordinateSetting>& settings,
                                             double T, const std::vector<Override>& sets) {
  if (settings.empty()) return {};
  const Model& m = scene.model;
  const auto option = [](const CoordinateSetting& s) {
    return std::string(!s.q.empty() ? "q" : !s.qd.empty() ? "qd" : "qdd");
  };
  std::vector<std::string> names;
  for (const Coordinate& c : m.coordinates) names.push_back(c.name);
  for (const CoordinateSetting& s : settings) {
    const int c = m.coordinateIndex(s.name);
    if (c < 0)
      throw UsageError("option --" + option(s) + ": '" + s.name +
                       "' is not a coordinate of the scene, expected a name `kinviz check` lists" +
                       didYouMean(s.name, names));
    const Coordinate& k = m.coordinates[std::size_t(c)];
    std::string why;
    if (k.kind == MotionKind::Solved) why = "is solved by the loops";
    if (k.kind == MotionKind::Linked)
      why = k.link.base >= 0
                ? "is integrated from the inputs of mobile base '" +
                      m.bases[std::size_t(k.link.base)].name + "' (set those with --set)"
                : "follows coordinate '" + m.coordinates[std::size_t(k.link.coordinate)].name + "'";
    if (k.kind == MotionKind::Simulated) why = "is simulated from its initial value";
    if (k.kind == MotionKind::Flown) why = "is flown by the quadrotor's controller";
    if (!why.empty())
      throw UsageError("option --" + option(s) + ": '" + s.name + "' " + why +
                       ", expected a coordinate with a motion of its own");
    for (const Override& o : sets)
      if (o.name == s.name)
        throw UsageError("option --" + option(s) + ": '" + s.name +
                         "' is also given a motion by --set, expected one of them");
  }
  Data data(m);
  evaluate(m, data, T);
  std::vector<Override> out;
  const std::string dt = "(t - (" + exact(T) + "))";
  for (const CoordinateSetting& s : settings) {
    const Jet& now = data.q[std::size_t(m.coordinateIndex(s.name))];
    const std::string q = s.q.empty() ? exact(now.v) : s.q;
    const std::string qd = s.qd.empty() ? exact(now.d) : s.qd;
    const std::string qdd = s.qdd.empty() ? exact(now.dd) : s.qdd;
    out.push_back(
        {s.name, "(" + q + ") + (" + qd + ")*" + dt + " + 0.5*(" + qdd + ")*" + dt + "^2"});
  }
  return out;
}

Scene loadConfiguredScene(const std::string& name, const std::vector<Override>& sets,
                          const std::vector<CoordinateSetting>& settings,
                          std::optional<double> time) {
  Scene scene = loadScene(name, sets);
  if (settings.empty()) return scene;
  std::vector<Override> all = sets;
  for (Override& o :
       configurationOverrides(scene, settings, time.value_or(scene.model.start_time), sets))
    all.push_back(std::move(o));
  try {
    return loadScene(name, all);
  } catch (const SceneError& e) {
    // A value that does not compile: name the option and the value, not the polynomial.
    if (e.file() != "--set") throw;
    // Each value alone, as the value of a parameter beside the scene's own parameters.
    std::string yaml = "name: values\nparameters:\n";
    for (const auto& [k, v] : scene.parameters) yaml += "  " + k + ": " + exact(v) + "\n";
    yaml += "  kinviz_value: 0\n";
    for (const CoordinateSetting& s : settings) {
      for (const auto& [option, value] :
           {std::pair<const char*, const std::string&>{"q", s.q}, {"qd", s.qd}, {"qdd", s.qdd}}) {
        if (value.empty()) continue;
        try {
          parseScene(yaml, "value", {{"kinviz_value", value}});
        } catch (const SceneError& bad) {
          // The message after the value's own name ("in --set kinviz_value '...': ").
          std::string why = bad.message();
          if (const std::size_t at = why.find("': "); at != std::string::npos)
            why = why.substr(at + 3);
          throw UsageError(std::string("option --") + option + ": '" + s.name + "=" + value +
                           "': " + why);
        }
      }
    }
    throw;
  }
}

}  // namespace kinviz
