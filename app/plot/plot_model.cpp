#include "app/plot/plot_model.hpp"

#include <cctype>

#include "app/cli/args.hpp"
#include "app/cli/progress.hpp"
#include "app/cli/time_list.hpp"
#include "app/eval/quantities.hpp"
#include "kinematics/motion/did_you_mean.hpp"

#include <unistd.h>

namespace kinviz {

namespace {

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? dot : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// "theta1" -> ("theta", "1"); "phi_r" -> ("phi", "r"); "x" -> ("x", "").
std::pair<std::string, std::string> symbolAndIndex(const std::string& name) {
  const std::size_t us = name.find('_');
  if (us != std::string::npos && us > 0) return {name.substr(0, us), name.substr(us + 1)};
  std::size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  if (k == 0 || k == name.size()) return {name, ""};
  return {name.substr(0, k), name.substr(k)};
}

std::string sub(const std::string& s) {
  return s.empty() ? "" : "_{" + s + "}";
}

}  // namespace

std::string quantityMarkup(const std::string& path, const std::string& expressed_in) {
  if (path == "time") return "t";
  // category.NAME.quantity[.component[.component]]: NAME may itself contain dots, so the
  // quantity is found from the ends.
  const std::vector<std::string> p = split(path);
  const auto name = [&](std::size_t tail) {
    std::string n;
    for (std::size_t i = 1; i + tail < p.size(); ++i) n += (i > 1 ? "." : "") + p[i];
    return n;
  };
  const std::size_t k = p.size();
  const std::string& last = p.back();
  if (p[0] == "dynamics" && k >= 3) {
    if (p[1] == "energy") return last == "kinetic" ? "T" : last == "potential" ? "V" : "E";
    if (p[1] == "tau") return "tau" + sub(name(0).substr(4));
    if (p[1] == "bias") return "h" + sub(name(0).substr(5));
    if (p[1] == "mass_matrix" && k == 4)
      return "M" + sub(std::to_string(std::stoi(p[2]) + 1) + std::to_string(std::stoi(p[3]) + 1));
  }
  if (p[0] == "coordinates" && k >= 3) {
    const auto [symbol, index] = symbolAndIndex(name(1));
    const std::string dots = last == "qd" ? "dot" : last == "qdd" ? "ddot" : "";
    return symbol + dots + sub(index);
  }
  if (k >= 5 && p[0] == "frames" && p[k - 3] == "rotation")
    return "R" + sub(expressed_in + name(3) + "," + p[k - 2] + last);
  if (k >= 5 && p[0] == "frames" && p[k - 3] == "icr" && p[k - 2] == "position")
    return last + sub("C," + name(3));
  if (k >= 4 && (p[0] == "points" || p[0] == "frames")) {
    const std::string& q = p[k - 2];
    const std::string n = name(2);
    if (q == "position") return last + sub(n);
    if (q == "velocity") return "v" + sub(n + "," + last);
    if (q == "acceleration") return "a" + sub(n + "," + last);
    if (q == "angular_velocity") return "omega" + sub(expressed_in + n + "," + last);
    if (q == "angular_acceleration") return "alpha" + sub(expressed_in + n + "," + last);
  }
  if (k >= 4 && p[0] == "vectors" && p[k - 2] == "components") {
    const auto [symbol, index] = symbolAndIndex(name(2));
    return symbol + sub(index.empty() ? last : index + "," + last);
  }
  // Anything else keeps its path, underscores shown as spaces (not as markup subscripts).
  std::string plain;
  for (char c : path) plain += c == '_' ? ' ' : c;
  return plain;
}

std::vector<std::string> quantityList(const std::vector<std::string>& values,
                                      const std::string& option) {
  std::vector<std::string> names;
  for (const std::string& v : values) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = v.find(',', start);
      const std::string item = v.substr(start, comma == std::string::npos ? comma : comma - start);
      if (item.empty())
        throw UsageError("option --" + option + ": '" + v +
                         "' has an empty quantity name, expected names separated by commas");
      names.push_back(item);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return names;
}

render::PlotModel buildPlotModel(const Scene& scene, const PlotRequest& request) {
  QuantitySet quantities(scene, request.in_frame, request.in_given);
  const std::string& in = scene.model.frames[std::size_t(request.in_frame)].name;
  const auto column = [&](const std::string& name, const std::string& option) {
    const int c = quantities.columnIndex(name);
    if (c < 0) {
      throw UsageError("option --" + option + ": '" + name + "' is not a quantity of the scene" +
                       didYouMean(name, quantities.paths()) +
                       ", expected a name from 'kinviz eval SCENE --csv' (docs/plot.md)");
    }
    return quantities.columns()[std::size_t(c)];
  };
  render::PlotModel model;
  model.title = scene.title.empty() ? scene.name : scene.title;
  model.times = evenTimes(request.from, request.to, request.samples);
  std::vector<QuantityColumn> ys;
  for (const std::string& name : request.y) ys.push_back(column(name, "y"));
  const QuantityColumn xc = column(request.x, "x");
  model.x_is_time = request.x == "time";
  const auto quantity = [&](const QuantityColumn& c) {
    render::PlotQuantity q;
    q.path = c.path;
    q.unit = c.unit;
    q.markup = quantityMarkup(c.path, in);
    q.values.reserve(model.times.size());
    return q;
  };
  model.x = quantity(xc);
  for (const QuantityColumn& c : ys) model.y.push_back(quantity(c));
  std::vector<double> values;
  const int total = int(model.times.size());
  ProgressBar progress(total, stderr, total >= 20000 && ::isatty(STDERR_FILENO) == 1);
  for (int k = 0; k < total; ++k) {
    quantities.evaluate(model.times[std::size_t(k)], values);
    model.x.values.push_back(values[std::size_t(xc.slot)]);
    for (std::size_t i = 0; i < ys.size(); ++i)
      model.y[i].values.push_back(values[std::size_t(ys[i].slot)]);
    if ((k & 1023) == 0) progress.update(k + 1);
  }
  progress.finish();
  return model;
}

}  // namespace kinviz
