#pragma once
// The render tests' plot model: series of the two_link example (assets/scenes/two_link.yaml) in
// closed form. The joint angles are theta1 = pi/6 + 0.45 sin(0.9 t) and
// theta2 = pi/3 + 0.6 sin(1.4 t), the links a1 = 1 and a2 = 0.75 long, P the elbow, Q the tip;
// the paths, units and label markup are the ones `kinviz plot two_link` gives the series, the
// values agree with `kinviz eval two_link` to rounding.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/plot/plot_model.hpp"

namespace kinviz::render {

/// The joint state of two_link at t.
struct TwoLinkState {
  double q1, q2, qd1, qd2, qdd1;
};

inline TwoLinkState twoLinkState(double t) {
  return {std::numbers::pi / 6 + 0.45 * std::sin(0.9 * t),
          std::numbers::pi / 3 + 0.6 * std::sin(1.4 * t), 0.45 * 0.9 * std::cos(0.9 * t),
          0.6 * 1.4 * std::cos(1.4 * t), -0.45 * 0.81 * std::sin(0.9 * t)};
}

/// One series of two_link: its path, unit, label markup and value at a state.
struct TwoLinkSeries {
  const char* path;
  const char* unit;
  const char* markup;
  double (*value)(const TwoLinkState& s);
};

inline constexpr double kTwoLinkA1 = 1.0, kTwoLinkA2 = 0.75;

inline const TwoLinkSeries kTwoLinkSeries[] = {
    {"coordinates.theta1.q", "rad", "theta_{1}", [](const TwoLinkState& s) { return s.q1; }},
    {"coordinates.theta2.q", "rad", "theta_{2}", [](const TwoLinkState& s) { return s.q2; }},
    {"coordinates.theta1.qd", "rad/s", "thetadot_{1}", [](const TwoLinkState& s) { return s.qd1; }},
    {"coordinates.theta2.qd", "rad/s", "thetadot_{2}", [](const TwoLinkState& s) { return s.qd2; }},
    {"points.Q.velocity.x", "m/s", "v_{Q,x}",
     [](const TwoLinkState& s) {
       return -kTwoLinkA1 * std::sin(s.q1) * s.qd1 -
              kTwoLinkA2 * std::sin(s.q1 + s.q2) * (s.qd1 + s.qd2);
     }},
    {"points.Q.velocity.y", "m/s", "v_{Q,y}",
     [](const TwoLinkState& s) {
       return kTwoLinkA1 * std::cos(s.q1) * s.qd1 +
              kTwoLinkA2 * std::cos(s.q1 + s.q2) * (s.qd1 + s.qd2);
     }},
    {"points.P.acceleration.x", "m/s²", "a_{P,x}",
     [](const TwoLinkState& s) {
       return -kTwoLinkA1 * (std::cos(s.q1) * s.qd1 * s.qd1 + std::sin(s.q1) * s.qdd1);
     }},
};

/// The series `paths` (of kTwoLinkSeries) against time at `samples` instants evenly from `from`
/// to `to`, as `kinviz plot two_link --y ...` samples them. Throws std::invalid_argument for
/// another path.
inline PlotModel twoLinkPlot(const std::vector<std::string>& paths, double from = 0.0,
                             double to = 4.0, int samples = 200) {
  PlotModel m;
  m.title = "Two-link planar manipulator";
  for (int k = 0; k < samples; ++k)
    m.times.push_back(k == samples - 1 ? to : from + (to - from) * k / (samples - 1));
  m.x = {"time", "s", "t", m.times};
  m.x_is_time = true;
  for (const std::string& path : paths) {
    const TwoLinkSeries* series = nullptr;
    for (const TwoLinkSeries& s : kTwoLinkSeries)
      if (path == s.path) series = &s;
    if (!series) throw std::invalid_argument("twoLinkPlot: no closed form for " + path);
    PlotQuantity q{path, series->unit, series->markup, {}};
    for (const double t : m.times) q.values.push_back(series->value(twoLinkState(t)));
    m.y.push_back(std::move(q));
  }
  return m;
}

}  // namespace kinviz::render
