#include "tests/fuzz/scene_generator.hpp"

#include <cstdio>
#include <sstream>

namespace kinviz::fuzz {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A number a scene author writes: mostly ordinary, now and then an extreme one.
std::string value(Rng& rng, double lo, double hi) {
  if (rng.chance(3)) {
    static const std::vector<std::string> extreme = {"0",     "1e-12", "1e15",  "-1e15",
                                                     "1e300", "-0",    "1e-300"};
    return rng.pick(extreme);
  }
  return num(rng.uniform(lo, hi));
}

std::string vec3(Rng& rng, double lo, double hi, bool planar) {
  return "[" + value(rng, lo, hi) + ", " + value(rng, lo, hi) + ", " +
         (planar && rng.chance(80) ? std::string("0") : value(rng, lo, hi)) + "]";
}

std::string axis(Rng& rng) {
  static const std::vector<std::string> axes = {"x", "y",         "z",          "z",
                                                "z", "[1, 1, 0]", "[0, 0, -1]", "[0.3, -0.2, 0.9]"};
  if (rng.chance(1)) return "[0, 0, 0]";  // no direction: an error at the axis
  return rng.pick(axes);
}

// A motion expression of t: mostly smooth, sometimes with a pole, a kink, a huge rate or a
// function outside its domain.
std::string expression(Rng& rng, const std::vector<std::string>& params, int depth = 0) {
  const std::string p = params.empty() ? std::string("1") : rng.pick(params);
  if (depth >= 2 || rng.chance(35)) {
    switch (rng.below(6)) {
      case 0:
        return "t";
      case 1:
        return num(rng.uniform(-2, 2));
      case 2:
        return p;
      case 3:
        return num(rng.uniform(0.1, 3)) + "*t";
      case 4:
        return num(rng.uniform(-90, 90)) + " deg";
      default:
        return "pi/" + std::to_string(1 + rng.below(6));
    }
  }
  static const std::vector<std::string> unary = {"sin",  "cos",   "sin",  "cos",  "tanh",
                                                 "atan", "exp",   "sqrt", "abs",  "log",
                                                 "tan",  "floor", "sign", "asin", "cosh"};
  static const std::vector<std::string> binary = {"+", "-", "*", "*", "/", "^"};
  switch (rng.below(5)) {
    case 0:
      return rng.pick(unary) + "(" + expression(rng, params, depth + 1) + ")";
    case 1:
      return "(" + expression(rng, params, depth + 1) + " " + rng.pick(binary) + " " +
             expression(rng, params, depth + 1) + ")";
    case 2: {
      static const std::vector<std::string> calls = {"atan2", "min", "max", "pow", "mod"};
      return rng.pick(calls) + "(" + expression(rng, params, depth + 1) + ", " +
             expression(rng, params, depth + 1) + ")";
    }
    case 3:
      if (rng.chance(15)) {
        static const std::vector<std::string> edges = {
            "1/(t - 0.5)", "sqrt(t - 0.25)", "1e15*t",       "t^0.5", "exp(50*t)",
            "t^3",         "mod(t, 0.3)",    "abs(t - 0.4)", "0*t",   "clamp(t, 0.2, 0.6)"};
        return rng.pick(edges);
      }
      [[fallthrough]];
    default:
      return num(rng.uniform(-1, 1)) + " + " + num(rng.uniform(0.05, 1.2)) + "*sin(" +
             num(rng.uniform(0.2, 4)) + "*t)";
  }
}

struct Builder {
  Rng& rng;
  GeneratedScene out;
  std::ostringstream y;
  std::vector<std::string> params;
  std::vector<std::string> revolute;    // revolute coordinates (angle annotations)
  std::vector<std::string> prismatic;   // frames on prismatic joints (slider guides)
  std::vector<std::string> rolling;     // frames whose motion is planar rolling
  std::vector<std::string> followable;  // signals and coordinates that {follow} may name
  std::vector<std::string> point_frames;
  std::string velocity;  // the shown velocities, as written
  bool has_mass = false;
  bool loops = false;
  bool quadrotor = false;
  int coordinate_count = 0;

  explicit Builder(Rng& r) : rng(r) {}

  std::string newCoordinate() {
    const std::string name = rng.chance(80) ? "q" + std::to_string(++coordinate_count)
                                            : "theta_" + std::to_string(++coordinate_count);
    out.coordinates.push_back(name);
    return name;
  }

  std::string keyframes() {
    const int keys = 1 + int(rng.below(5));
    std::string s = "{keyframes: [";
    double t = out.start;
    for (int k = 0; k < keys; ++k) {
      char at[32];
      std::snprintf(at, sizeof at, "%.17g", t);
      s += (k ? ", [" : "[") + std::string(at) + ", " + value(rng, -2, 2) + "]";
      t += rng.chance(5) ? 1e-9 : rng.uniform(0.05, (out.end - out.start) / 2);
    }
    s += "]";
    if (rng.chance(50))
      s += std::string(", interpolation: ") + (rng.chance(50) ? "quintic" : "cubic");
    return s + "}";
  }

  // The motion of one scalar coordinate.
  std::string motion(bool may_simulate) {
    const std::size_t kind = rng.below(100);
    if (kind < 55) return "\"" + expression(rng, params) + "\"";
    if (kind < 70) return keyframes();
    if (kind < 78) return value(rng, -1.5, 1.5);
    if (kind < 86 && !followable.empty()) {
      std::string s = "{follow: " + rng.pick(followable);
      if (rng.chance(50)) s += ", scale: " + value(rng, -2, 2);
      if (rng.chance(30)) s += ", offset: " + value(rng, -1, 1);
      return s + "}";
    }
    if (may_simulate && rng.chance(60)) {
      std::string s = "{simulate: " + value(rng, -1.5, 1.5);
      if (rng.chance(40)) s += ", rate: " + value(rng, -2, 2);
      if (rng.chance(30)) s += ", force: \"" + expression(rng, params) + "\"";
      return s + "}";
    }
    return "\"" + expression(rng, params) + "\"";
  }

  void parameters() {
    const int n = int(rng.below(4));
    if (n == 0) return;
    y << "parameters:\n";
    for (int i = 0; i < n; ++i) {
      const std::string name = "p" + std::to_string(i + 1);
      y << "  " << name << ": " << value(rng, -1.5, 1.5) << "\n";
      params.push_back(name);
    }
  }

  void time() {
    out.start = rng.chance(80) ? 0.0 : rng.uniform(-1, 1);
    out.end = out.start + (rng.chance(3) ? 1e-6 : rng.uniform(0.3, 2.5));
    y << "time: {start: " << num(out.start) << ", end: " << num(out.end)
      << ", fps: " << 5 + rng.below(26);
    if (rng.chance(60)) y << ", figure: " << num(rng.uniform(out.start, out.end));
    y << "}\n";
  }

  void inertia(const std::string& indent) {
    if (!rng.chance(out.planar ? 35 : 25)) return;
    has_mass = true;
    y << indent << "inertia: {mass: " << value(rng, 0.1, 3);
    if (rng.chance(60)) y << ", com: " << vec3(rng, -0.5, 0.5, out.planar);
    if (rng.chance(60)) {
      // Principal moments within the triangle inequality (b/a at most 5), now and then not.
      const double a = rng.uniform(0.02, 0.1), b = rng.uniform(0.02, 0.1);
      y << ", tensor: [" << num(a) << ", " << num(b) << ", "
        << num(rng.chance(95) ? (a + b) * 0.75 : a + b * 3) << "]";
    }
    y << "}\n";
  }

  // One frame of the tree with a joint of a random family.
  void frame(int index) {
    const std::string name = rng.chance(70)
                                 ? "F" + std::to_string(index)
                                 : (rng.chance(50) ? "link" : "B_") + std::to_string(index);
    const std::string parent = out.frames.empty() || rng.chance(25) ? "I" : rng.pick(out.frames);
    y << "  - name: " << name << "\n";
    if (rng.chance(20)) y << "    label: \"" << name << "\"\n";
    if (parent != "I") y << "    parent: " << parent << "\n";
    if (rng.chance(70)) y << "    position: " << vec3(rng, -1, 1, out.planar) << "\n";
    if (rng.chance(20))
      y << "    rotation: {axis: " << axis(rng) << ", angle: " << num(rng.uniform(-180, 180))
        << " deg}\n";
    out.frames.push_back(name);
    const std::size_t kind = rng.below(100);
    const bool dynamics_ok = out.planar && !loops;
    if (kind < 40) {
      const std::string q = newCoordinate();
      revolute.push_back(q);
      y << "    joint: {type: revolute, axis: " << (out.planar && rng.chance(85) ? "z" : axis(rng))
        << ", coordinate: " << q << ", motion: " << motion(dynamics_ok);
      if (rng.chance(15)) y << ", damping: " << value(rng, 0, 0.5);
      y << "}\n";
      followable.push_back(q);
    } else if (kind < 55) {
      const std::string q = newCoordinate();
      prismatic.push_back(name);
      y << "    joint: {type: prismatic, axis: " << (out.planar && rng.chance(80) ? "x" : axis(rng))
        << ", coordinate: " << q << ", motion: " << motion(dynamics_ok) << "}\n";
      followable.push_back(q);
    } else if (kind < 62) {
      y << "    joint: {type: planar, coordinates: [" << newCoordinate() << ", " << newCoordinate()
        << ", " << newCoordinate() << "], motion: [" << motion(false) << ", " << motion(false)
        << ", " << motion(false) << "]}\n";
    } else if (kind < 70) {
      static const std::vector<std::string> sequences = {"zyx", "zxz", "xyz", "extrinsic xyz",
                                                         "zyz"};
      y << "    joint: {type: spherical, sequence: " << rng.pick(sequences) << ", coordinates: ["
        << newCoordinate() << ", " << newCoordinate() << ", " << newCoordinate() << "], motion: ["
        << motion(false) << ", " << motion(false) << ", " << motion(false) << "]";
      if (rng.chance(30)) {
        y << ", intermediate_frames: true";
        out.frames.push_back(name + "'");
        out.frames.push_back(name + "''");
      }
      y << "}\n";
    } else if (kind < 75) {
      y << "    joint: {type: free, sequence: zyx, coordinates: [";
      for (int i = 0; i < 6; ++i) y << (i ? ", " : "") << newCoordinate();
      y << "], motion: [";
      for (int i = 0; i < 6; ++i) y << (i ? ", " : "") << motion(false);
      y << "]}\n";
    } else if (kind < 83) {
      const std::string q = newCoordinate();
      rolling.push_back(name);
      y << "    joint: {type: rolling, radius: " << value(rng, 0.05, 0.6) << ", coordinate: " << q
        << ", motion: " << motion(false);
      if (rng.chance(10)) y << ", along: " << (rng.chance(50) ? "y" : "z");
      y << "}\n";
    } else if (kind < 88) {
      const std::string q = newCoordinate();
      rolling.push_back(name);
      const double R = rng.uniform(0.3, 1.5);
      const bool inside = rng.chance(50);
      y << "    joint: {type: rolling_on_circle, radius: "
        << num(rng.chance(95) ? rng.uniform(0.05, inside ? R * 0.9 : 1.0) : R * 1.1)
        << ", circle_radius: " << num(R) << ", side: " << (inside ? "inside" : "outside")
        << ", coordinate: " << q << ", motion: " << motion(false) << "}\n";
    } else {
      // fixed (the default)
      if (rng.chance(30)) y << "    joint: {type: fixed}\n";
    }
    inertia("    ");
  }

  // A mobile base at the root with wheels that follow its signals.
  void mobileBase() {
    static const std::vector<std::string> kinds = {"diff_drive", "bicycle", "ackermann"};
    const std::string kind = rng.pick(kinds);
    const std::string base = "robot";
    out.frames.push_back(base);
    y << "  - name: " << base << "\n    joint:\n      type: " << kind
      << "\n      wheel_radius: " << value(rng, 0.05, 0.3) << "\n";
    const auto signal = [&] {
      return rng.chance(50) ? num(rng.uniform(-3, 8)) : "\"" + expression(rng, params) + "\"";
    };
    if (kind == "diff_drive") {
      y << "      track: " << value(rng, 0.2, 1) << "\n      left: " << signal()
        << "\n      right: " << signal() << "\n";
      followable.insert(followable.end(), {"robot.left_wheel", "robot.right_wheel"});
    } else {
      y << "      wheelbase: " << value(rng, 0.3, 2) << "\n";
      if (kind == "ackermann") y << "      track: " << value(rng, 0.2, 1) << "\n";
      y << "      speed: " << signal() << "\n      steering: "
        << (rng.chance(50) ? num(rng.uniform(-0.6, 0.6))
                           : "\"" + num(rng.uniform(-0.5, 0.5)) + "*sin(t)\"")
        << "\n";
      followable.push_back(kind == "bicycle" ? "robot.front_wheel" : "robot.front_left_wheel");
      followable.push_back("robot.steer");
    }
    if (rng.chance(50)) y << "      initial: " << vec3(rng, -1, 1, false) << "\n";
    followable.insert(followable.end(), {"robot.x", "robot.theta"});
    for (const char* side : {"left", "right"}) {
      if (!rng.chance(60)) continue;
      out.frames.push_back(side);
      y << "  - name: " << side << "\n    parent: robot\n    position: [0, "
        << (side[0] == 'l' ? "0.2" : "-0.2")
        << ", 0]\n    joint: {type: revolute, axis: y, motion: "
        << "{follow: " << rng.pick(followable) << "}}\n";
    }
  }

  // A four-bar closed by a loop: the example's proportions scaled (Grashof), or a rocker that
  // reaches its toggle.
  void fourBar() {
    loops = true;
    const double s = rng.chance(5) ? 1e6 : rng.uniform(0.3, 3);
    const bool toggle = rng.chance(30);
    const double a = (toggle ? 1.4 : 0.4) * s, b = (toggle ? 0.6 : 1.0) * s,
                 c = (toggle ? 0.7 : 0.8) * s, d = 1.0 * s;
    const std::string crank = toggle
                                  ? "1.1000277069974402 - " + num(rng.uniform(0.05, 0.4)) + "*(t-" +
                                        num(out.start + (out.end - out.start) / 2) + ")^2"
                                  : "0.6 + " + num(rng.uniform(-2, 2)) + "*t";
    const double g3 = (toggle ? -3.0997 : -0.008) + rng.uniform(-0.05, 0.05);
    const double g4 = (toggle ? 2.2219 : 1.369) + rng.uniform(-0.05, 0.05);
    y << "  - name: crank\n    joint: {type: revolute, axis: z, coordinate: c2, motion: \"" << crank
      << "\"}\n";
    inertia("    ");
    y << "  - name: coupler\n    parent: crank\n    position: [" << num(a)
      << ", 0, 0]\n    joint: {type: revolute, axis: z, coordinate: c3, motion: {solve: " << num(g3)
      << "}}\n";
    y << "  - name: rocker\n    position: [" << num(d)
      << ", 0, 0]\n    joint: {type: revolute, axis: z, coordinate: c4, motion: {solve: " << num(g4)
      << "}}\n";
    out.frames.insert(out.frames.end(), {"crank", "coupler", "rocker"});
    out.coordinates.insert(out.coordinates.end(), {"c2", "c3", "c4"});
    revolute.insert(revolute.end(), {"c2", "c3", "c4"});
    followable.push_back("c2");
    loop_text = "loops:\n  - name: L\n    a: {frame: coupler, position: [" + num(b) +
                ", 0, 0]}\n    b: {frame: rocker, position: [" + num(c) +
                ", 0, 0]}\n    components: [x, y]\n";
  }
  std::string loop_text;

  // A quadrotor on a free joint, flown by a PD law on its position and attitude.
  void quadrotorFrames() {
    quadrotor = true;
    out.planar = false;
    y << "  - name: body\n    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, "
         "pitch, roll]}\n";
    out.frames.push_back("body");
    out.coordinates.insert(out.coordinates.end(), {"x", "y", "z", "yaw", "pitch", "roll"});
    if (rng.chance(60)) {
      y << "  - {name: rotor1, parent: body, position: [0.3, 0, 0.05], joint: {type: revolute, "
           "axis: z, motion: \"30*t\"}}\n";
      out.frames.push_back("rotor1");
    }
  }

  std::string quadrotorBlock() {
    const double kp = rng.uniform(0, 8), kd = rng.uniform(0, 6);
    std::ostringstream q;
    q << "quadrotors:\n  - frame: body\n    mass: " << value(rng, 0.2, 2)
      << "\n    inertia: [2.3e-3, 2.3e-3, " << (rng.chance(95) ? "4e-3" : "9e-3")
      << "]\n    arm: " << value(rng, 0.1, 0.5) << "\n    drag: 0.02\n";
    if (rng.chance(30)) q << "    max_thrust: " << value(rng, 0.5, 5) << "\n";
    q << "    start: {position: " << vec3(rng, -1, 1, false)
      << (rng.chance(30) ? ", velocity: [0.5, 0, 0]" : "") << "}\n";
    if (rng.chance(25)) {
      q << "    rotors: [\"mass*gravity/4\", \"mass*gravity/4 + " << num(rng.uniform(-0.2, 0.2))
        << "\", \"mass*gravity/4\", \"mass*gravity/4\"]\n";
      return q.str();
    }
    q << "    let:\n      Fz: \"mass*(gravity - " << num(kp) << "*(z - 1) - " << num(kd)
      << "*z_dot)\"\n    thrust: \"Fz*R33\"\n";
    if (rng.chance(70)) {
      q << "    torque:\n";
      for (const char* a : {"x", "y", "z"})
        q << "      - \"I" << char(a[0] - 'x' + 'x') << a << "*(-" << num(rng.uniform(10, 150))
          << "*attitude_error(" << a << ", 0, 0, 0) - " << num(rng.uniform(2, 30)) << "*omega_" << a
          << ")\"\n";
    }
    return q.str();
  }

  void points() {
    const int n = 1 + int(rng.below(4));
    y << "points:\n";
    for (int i = 0; i < n; ++i) {
      const std::string name =
          rng.chance(70) ? std::string(1, char('P' + i)) : "P_" + std::to_string(i + 1);
      const std::string frame = rng.chance(20) ? "I" : rng.pick(out.frames);
      point_frames.push_back(frame);
      y << "  - {name: " << name << ", frame: \"" << frame << "\"";
      if (rng.chance(70)) y << ", position: " << vec3(rng, -1, 1, out.planar);
      if (rng.chance(15)) y << ", label: \"" << name << "'\"";
      y << "}\n";
      out.points.push_back(name);
    }
    if (out.points.size() >= 2 && rng.chance(50)) {
      y << "vectors:\n  - {from: " << out.points[0] << ", to: " << out.points[1];
      if (rng.chance(30)) y << ", in: \"" << rng.pick(out.frames) << "\"";
      y << "}\n";
    }
  }

  void bodies() {
    bool first = true;
    for (const std::string& f : out.frames) {
      if (f.back() == '\'' || !rng.chance(70)) continue;
      if (first) y << "bodies:\n";
      first = false;
      y << "  - {frame: \"" << f << "\", ";
      switch (rng.below(7)) {
        case 0:
          y << "shape: box, size: " << vec3(rng, 0.05, 0.5, false);
          break;
        case 1:
          y << "shape: cylinder, radius: " << value(rng, 0.02, 0.3)
            << ", length: " << value(rng, 0.02, 0.5);
          break;
        case 2:
          y << "shape: sphere, radius: " << value(rng, 0.02, 0.3);
          break;
        case 3:
          y << "shape: capsule, radius: " << value(rng, 0.02, 0.2)
            << ", length: " << value(rng, 0.05, 0.6);
          break;
        case 4:
          y << "shape: cone, radius: " << value(rng, 0.02, 0.3)
            << ", length: " << value(rng, 0.05, 0.6);
          break;
        default:
          y << "shape: link, to: " << vec3(rng, -1, 1, out.planar)
            << ", width: " << value(rng, 0.01, 0.12);
          break;
      }
      if (rng.chance(40)) {
        static const std::vector<std::string> colours = {
            "blue", "red", "\"#4a78c2\"", "[0.3, 0.6, 0.2, 0.5]", "teal", "grey"};
        y << ", color: " << rng.pick(colours);
      }
      if (rng.chance(20)) {
        has_mass = true;
        y << (rng.chance(50) ? ", mass: " : ", density: ") << value(rng, 0.1, 3);
      }
      y << "}\n";
    }
  }

  // A few names drawn from `names` as a YAML flow list.
  std::string some(const std::vector<std::string>& names, int percent = 50) {
    std::string s = "[";
    bool first = true;
    for (const std::string& n : names) {
      if (!rng.chance(percent)) continue;
      s += (first ? "\"" : ", \"") + n + "\"";
      first = false;
    }
    return s + "]";
  }

  void show() {
    y << "show:\n";
    if (!out.planar) y << "  planar: false\n";
    y << "  frames: " << (rng.chance(20) ? "all" : some(out.frames, 40)) << "\n";
    if (rng.chance(40)) y << "  frame_size: " << value(rng, 0.05, 0.5) << "\n";
    const std::string pts = some(out.points, 70);
    y << "  points: " << pts << "\n";
    if (rng.chance(60)) {
      velocity = some(out.points);
      y << "  velocity: " << velocity << "\n";
    }
    if (rng.chance(35)) y << "  acceleration: " << some(out.points) << "\n";
    if (rng.chance(35)) y << "  angular_velocity: " << some(out.frames, 30) << "\n";
    if (rng.chance(50)) y << "  traces: " << some(out.points) << "\n";
    if (out.points.size() >= 2 && rng.chance(20))
      y << "  velocity_sum: [{point: " << out.points[1] << ", base: " << out.points[0]
        << ", frame: \"" << (rng.chance(85) ? point_frames[1] : rng.pick(out.frames)) << "\"}]\n";
    if (out.planar) {
      if (rng.chance(30)) y << "  icr: " << some(out.frames, 40) << "\n";
      if (rng.chance(15)) y << "  centrodes: " << some(out.frames, 30) << "\n";
      if (rng.chance(15) && out.frames.size() >= 2)
        y << "  instant_centres: [I, \"" << out.frames[0] << "\", \"" << out.frames[1] << "\"]\n";
    } else if (rng.chance(30)) {
      y << "  screw_axis: " << some(out.frames, 40) << "\n";
    }
    if (rng.chance(30)) y << "  grid: " << (rng.chance(50) ? "true" : "false") << "\n";
    if (rng.chance(30))
      y << "  scale: {velocity: " << value(rng, 0.05, 2)
        << ", acceleration: " << value(rng, 0.01, 1) << "}\n";
    if (has_mass && out.planar && !quadrotor) {
      if (rng.chance(40)) y << "  torques: " << some(revolute, 60) << "\n";
      if (rng.chance(30)) y << "  gravity_forces: all\n";
      if (rng.chance(30)) y << "  centre_of_mass: true\n";
      if (loops && rng.chance(40)) y << "  constraint_reactions: true\n";
    }
  }

  std::string place() {
    if (rng.chance(20)) return vec3(rng, -1, 1, out.planar);
    return "\"" +
           (rng.chance(60) && !out.points.empty() ? rng.pick(out.points) : rng.pick(out.frames)) +
           "\"";
  }

  std::string direction() {
    if (!out.points.empty() && rng.chance(30)) return "\"v(" + rng.pick(out.points) + ")\"";
    if (out.points.size() >= 2 && rng.chance(30))
      return "[" + out.points[0] + ", " + out.points[1] + "]";
    static const std::vector<std::string> axes = {".x", ".y", ".z"};
    return "\"" + rng.pick(out.frames) + rng.pick(axes) + "\"";
  }

  void annotations() {
    if (!rng.chance(40)) return;
    y << "annotations:\n";
    const int n = 1 + int(rng.below(4));
    for (int i = 0; i < n; ++i) {
      switch (rng.below(9)) {
        case 0:
          if (!revolute.empty()) {
            y << "  - {type: angle, coordinate: " << rng.pick(revolute) << "}\n";
            break;
          }
          [[fallthrough]];
        case 1:
          y << "  - {type: angle, from: " << direction() << ", to: " << direction()
            << (rng.chance(40) ? ", arrow: true" : "") << ", label: alpha}\n";
          break;
        case 2:
          y << "  - {type: right_angle, from: " << direction() << ", to: " << direction() << "}\n";
          break;
        case 3:
          y << "  - {type: text, text: 'l = 0.75 \"m\"', at: " << place() << "}\n";
          break;
        case 4:
          y << "  - {type: " << (rng.chance(50) ? "title" : "caption")
            << ", text: \"A mechanism, v_P and omega_B\"}\n";
          break;
        case 5:
          y << "  - {type: dimension, from: " << place() << ", to: " << place()
            << (rng.chance(50) ? ", label: l_1" : ", value: true") << "}\n";
          break;
        case 6:
          y << "  - {type: ground, from: [-1, 0, 0], to: [1, 0, 0]}\n";
          break;
        case 7:
          y << "  - {type: pin, at: " << place() << "}\n";
          break;
        default:
          if (!prismatic.empty())
            y << "  - {type: slider_guide, frame: " << rng.pick(prismatic) << "}\n";
          else if (!out.points.empty())
            y << "  - {type: point_label, point: " << rng.pick(out.points) << "}\n";
          else
            y << "  - {type: title, text: \"t\"}\n";
          break;
      }
    }
  }

  void styles() {
    if (!rng.chance(30)) return;
    y << "styles:\n";
    if (out.points.empty() || rng.chance(60))
      y << "  frames: {\"" << rng.pick(out.frames)
        << "\": {triad: single, color: teal, width: " << value(rng, 0.5, 4) << "}}\n";
    if (!out.points.empty() && rng.chance(50))
      y << "  traces: {" << out.points[0] << ": {width: " << value(rng, 0.5, 4)
        << ", dash: [6, 3], opacity: " << num(rng.uniform(0, 1))
        << (rng.chance(40) ? ", tail: 0.5" : "") << "}}\n";
    if (!out.points.empty() && rng.chance(40))
      y << "  points: {" << out.points[0] << ": {color: red, width: " << value(rng, 2, 14)
        << "}}\n";
    if (rng.chance(40)) y << "  ghost: {opacity: 0.35, dash: [6, 4], times: true}\n";
  }

  void labels() {
    // Mostly a velocity the scene shows; now and then one it does not (a located error).
    if (out.points.empty() || !rng.chance(15)) return;
    if (velocity.find("\"" + out.points[0] + "\"") == std::string::npos && rng.chance(80)) return;
    // Only a velocity the scene shows may be relabelled; an unknown key is a located error.
    y << "labels: {velocity." << out.points[0] << ": " << (rng.chance(50) ? "\"v_1\"" : "false")
      << "}\n";
  }

  void camera() {
    if (!rng.chance(25)) return;
    y << "camera: {";
    if (rng.chance(50))
      y << "projection: " << (rng.chance(50) ? "perspective" : "orthographic") << ", ";
    y << "azimuth: " << num(rng.uniform(-90, 90)) << ", elevation: " << num(rng.uniform(-30, 60));
    if (rng.chance(30)) y << ", margin: " << num(rng.uniform(0, 0.2));
    if (rng.chance(25)) y << ", focus: \"" << out.frames[0] << "\"";
    y << "}\n";
  }

  void panels() {
    if (!rng.chance(10)) return;
    out.panels = true;
    y << "panels:\n  title: \"Panels\"\n  list:\n";
    const int n = 1 + int(rng.below(3));
    for (int i = 0; i < n; ++i) {
      y << "    - {time: " << num(out.start + (out.end - out.start) * i / n) << ", caption: \"t_"
        << i << "\"";
      if (i > 0 && rng.chance(50)) y << ", arrow: \"R_z\"";
      y << "}\n";
    }
  }

  GeneratedScene build() {
    y << "name: generated\n";
    out.planar = rng.chance(80);
    parameters();
    time();
    const std::size_t shape = rng.below(100);
    y << "frames:\n";
    if (shape < 12) {
      fourBar();
    } else if (shape < 20) {
      quadrotorFrames();
    } else if (shape < 32) {
      out.planar = true;
      mobileBase();
    }
    const int extra = int(rng.below(shape < 32 ? 3 : 5)) + (shape < 32 ? 0 : 1);
    for (int i = 0; i < extra; ++i) frame(int(out.frames.size()) + 1);
    if (out.frames.empty()) frame(1);
    y << loop_text;
    if (quadrotor)
      y << quadrotorBlock() << "simulation: {step: 0.002}\n";
    else if (rng.chance(10))
      y << "simulation: {integrator: " << (rng.chance(70) ? "rk4" : "semi_implicit_euler")
        << ", step: " << (rng.chance(95) ? "0.002" : "0.5") << "}\n";
    if (rng.chance(10)) y << "gravity: " << vec3(rng, -10, 10, false) << "\n";
    points();
    bodies();
    show();
    annotations();
    styles();
    labels();
    camera();
    panels();
    out.yaml = y.str();
    return out;
  }
};

}  // namespace

GeneratedScene generateScene(Rng& rng) {
  Builder b(rng);
  return b.build();
}

}  // namespace kinviz::fuzz
