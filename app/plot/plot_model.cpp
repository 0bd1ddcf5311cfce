#include "app/plot/plot_model.hpp"

#include <cctype>

#include "app/cli/args.hpp"
#include "app/cli/progress.hpp"
#include "app/cli/time_list.hpp"
#include "app/eval/quantities.hpp"
#include "kinematics/motion/did_you_mean.hpp"
#include "kinematics/scene/figure/quantity_names.hpp"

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

std::string sub(const std::string& s) {
  return s.empty() ? "" : "_{" + s + "}";
}

}  // namespace

std::string quantityMarkup(const std::string& path, const std::string& expressed_in,
                           const Scene* scene) {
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
    if (p[1] == "tau") {
      const std::string coordinate = name(0).substr(4);
      if (scene) {
        const Model& m = scene->model;
        for (std::size_t c = 0; c < m.coordinates.size(); ++c)
          if (m.coordinates[c].name == coordinate)
            return jointForceMarkup(m, scene->show.dynamics.torques, int(c));
      }
      return "tau" + sub(coordinate);
    }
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
  // The terms of the formulas (eval --terms) when a quantity asks for them, relative to each
  // point's own frame.
  TermsRequest terms;
  for (const std::string& name : request.y) terms.on = terms.on || name.rfind("terms.", 0) == 0;
  terms.on = terms.on || request.x.rfind("terms.", 0) == 0;
  QuantitySet quantities(scene, request.in_frame, request.in_given, {}, terms);
  const std::string& in = scene.model.frames[std::size_t(request.in_frame)].name;
  // A quantity with the unit it is shown in: the name as a whole, or the name before a unit
  // suffix (":deg", ":rad"), which only an angle quantity takes.
  struct Shown {
    QuantityColumn column;
    bool degrees;  ///< an angle quantity shown in degrees
  };
  const auto column = [&](const std::string& spec, const std::string& option) {
    std::string name = spec;
    AngleUnit angles = request.angles;
    bool suffix = false;
    if (const std::size_t colon = spec.rfind(':');
        quantities.columnIndex(spec) < 0 && colon != std::string::npos) {
      const std::string unit = spec.substr(colon + 1);
      const std::optional<AngleUnit> a = parseAngleUnit(unit);
      if (!a)
        throw UsageError("option --" + option + ": '" + spec + "' asks for the unit '" + unit +
                         "', expected :deg or :rad after an angle quantity");
      name = spec.substr(0, colon);
      angles = *a;
      suffix = true;
    }
    const int c = quantities.columnIndex(name);
    if (c < 0) {
      throw UsageError("option --" + option + ": '" + name + "' is not a quantity of the scene" +
                       didYouMean(name, quantities.paths()) +
                       ", expected a name from 'kinviz eval SCENE --csv' (docs/plot.md)");
    }
    const QuantityColumn& qc = quantities.columns()[std::size_t(c)];
    if (suffix && !isAngleUnit(qc.unit))
      throw UsageError("option --" + option + ": '" + spec + "': '" + name + "' is in " +
                       (qc.unit.empty() ? std::string("no unit") : qc.unit) +
                       ", not an angle, expected :deg or :rad only after an angle or an angular "
                       "rate (rad, rad/s, rad/s\u00b2)");
    return Shown{qc, angles == AngleUnit::Degree && isAngleUnit(qc.unit)};
  };
  render::PlotModel model;
  model.title = scene.title.empty() ? scene.name : scene.title;
  model.times = evenTimes(request.from, request.to, request.samples);
  model.x_axis = request.x_axis;
  model.y_axis = request.y_axis;
  std::vector<Shown> ys;
  for (const std::string& name : request.y) ys.push_back(column(name, request.y_option));
  const Shown xc = column(request.x, request.x_option);
  model.x_is_time = xc.column.path == "time";
  const auto quantity = [&](const Shown& c) {
    render::PlotQuantity q;
    q.path = c.column.path;
    q.unit = shownAngleUnit(c.column.unit, c.degrees ? AngleUnit::Degree : AngleUnit::Radian);
    q.markup = quantityMarkup(c.column.path, in, &scene);
    q.values.reserve(model.times.size());
    return q;
  };
  const auto shown = [](double v, bool degrees) { return degrees ? radiansToDegrees(v) : v; };
  model.x = quantity(xc);
  for (const Shown& c : ys) model.y.push_back(quantity(c));
  std::vector<double> values;
  const int total = int(model.times.size());
  ProgressBar progress(total, stderr, total >= 20000 && ::isatty(STDERR_FILENO) == 1);
  for (int k = 0; k < total; ++k) {
    quantities.evaluate(model.times[std::size_t(k)], values);
    model.x.values.push_back(shown(values[std::size_t(xc.column.slot)], xc.degrees));
    for (std::size_t i = 0; i < ys.size(); ++i)
      model.y[i].values.push_back(shown(values[std::size_t(ys[i].column.slot)], ys[i].degrees));
    if ((k & 1023) == 0) progress.update(k + 1);
  }
  progress.finish();
  return model;
}

}  // namespace kinviz
