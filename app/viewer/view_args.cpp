#include "app/viewer/view_args.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace kinviz {

namespace {

bool* layerFlag(render::Layers& layers, const std::string& name) {
  for (const render::LayerInfo& l : render::layerTable())
    if (name == l.name) return &(layers.*l.member);
  return nullptr;
}

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  if (!text.empty() && text.back() == ',') out.push_back("");
  return out;
}

double parseNumber(const std::string& text, const std::string& option, const char* expected) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
    throw UsageError("--" + option + " needs " + expected + ", got '" + text + "'");
  return v;
}

// Two comma-separated numbers "A,B".
std::pair<double, double> parsePair(const std::string& text, const std::string& option,
                                    const char* expected) {
  const std::vector<std::string> parts = splitCommas(text);
  if (parts.size() != 2)
    throw UsageError("--" + option + " needs " + expected + ", got '" + text + "'");
  return {parseNumber(parts[0], option, expected), parseNumber(parts[1], option, expected)};
}

double positive(const Args& args, const std::string& option) {
  const double v = parseNumber(*args.get(option), option, "a number greater than 0");
  if (!(v > 0))
    throw UsageError("--" + option + " must be greater than 0, got '" + *args.get(option) + "'");
  return v;
}

}  // namespace

const std::vector<std::string>& layerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const render::LayerInfo& l : render::layerTable()) n.push_back(l.name);
    return n;
  }();
  return names;
}

void declareViewOptions(Args& args) {
  std::string hide_help = "layers to leave out, comma-separated: ";
  for (const std::string& n : layerNames())
    hide_help += (&n == &layerNames().front() ? "" : ",") + n;
  args.option("hide", hide_help)
      .option("velocity-scale", "multiplies the scene's velocity arrow scale (default 1)")
      .option("acceleration-scale", "multiplies the scene's acceleration arrow scale (default 1)")
      .option("angular-velocity-scale",
              "multiplies the scene's angular velocity arrow scale (default 1)")
      .option("orbit", "camera orbit AZ,EL in degrees added to the scene's view (default 0,0)")
      .option("zoom", "camera zoom factor (default 1)")
      .option("pan", "camera pan X,Y in units of the framed half height (default 0,0)");
}

void applyViewOptions(const Args& args, render::ViewOptions& view) {
  if (const auto hide = args.get("hide")) {
    for (const std::string& name : splitCommas(*hide)) {
      bool* flag = layerFlag(view.layers, name);
      if (!flag) {
        std::string all;
        for (const std::string& n : layerNames()) all += (all.empty() ? "" : ", ") + n;
        throw UsageError("--hide: unknown layer '" + name + "' (layers: " + all + ")");
      }
      *flag = false;
    }
  }
  if (args.get("velocity-scale")) view.velocity_scale = positive(args, "velocity-scale");
  if (args.get("acceleration-scale"))
    view.acceleration_scale = positive(args, "acceleration-scale");
  if (args.get("angular-velocity-scale"))
    view.angular_velocity_scale = positive(args, "angular-velocity-scale");
  if (const auto orbit = args.get("orbit")) {
    const auto [az, el] = parsePair(*orbit, "orbit", "two numbers AZ,EL in degrees");
    view.orbit_azimuth_deg = az;
    view.orbit_elevation_deg = el;
  }
  if (args.get("zoom")) view.zoom = positive(args, "zoom");
  if (const auto pan = args.get("pan")) {
    const auto [x, y] = parsePair(*pan, "pan", "two numbers X,Y");
    view.pan = Eigen::Vector2d(x, y);
  }
}

std::string exactNumber(double value) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  (void)ec;
  return std::string(buf, ptr);
}

std::vector<std::string> viewOptionWords(const render::ViewOptions& view) {
  std::vector<std::string> w;
  render::Layers layers = view.layers;
  std::string hidden;
  for (const std::string& name : layerNames()) {
    if (!*layerFlag(layers, name)) hidden += (hidden.empty() ? "" : ",") + name;
  }
  if (!hidden.empty()) w.insert(w.end(), {"--hide", hidden});
  if (view.velocity_scale != 1.0)
    w.insert(w.end(), {"--velocity-scale", exactNumber(view.velocity_scale)});
  if (view.acceleration_scale != 1.0)
    w.insert(w.end(), {"--acceleration-scale", exactNumber(view.acceleration_scale)});
  if (view.angular_velocity_scale != 1.0)
    w.insert(w.end(), {"--angular-velocity-scale", exactNumber(view.angular_velocity_scale)});
  if (view.orbit_azimuth_deg != 0.0 || view.orbit_elevation_deg != 0.0)
    w.insert(w.end(), {"--orbit", exactNumber(view.orbit_azimuth_deg) + "," +
                                      exactNumber(view.orbit_elevation_deg)});
  if (view.zoom != 1.0) w.insert(w.end(), {"--zoom", exactNumber(view.zoom)});
  if (view.pan.x() != 0.0 || view.pan.y() != 0.0)
    w.insert(w.end(), {"--pan", exactNumber(view.pan.x()) + "," + exactNumber(view.pan.y())});
  return w;
}

std::string shellCommand(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& word : words) {
    if (!out.empty()) out += ' ';
    const bool plain = !word.empty() && word.find_first_not_of(
                                            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-+=.,:/@%") == std::string::npos;
    if (plain) {
      out += word;
      continue;
    }
    out += '\'';
    for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

void declareStyleOptions(Args& args) {
  args.option("theme", "light or dark (default light)")
      .option("projection", "orthographic or perspective (default: the scene's)")
      .option("samples",
              "MSAA samples of the GL renderer (default 4; not used by CPU-raster figures)")
      .option("gl", "GL backend, osmesa or egl (default osmesa); a figure PNG then uses GL");
}

void applyStyleOptions(const Args& args, render::ViewOptions& view,
                       render::RendererOptions& renderer) {
  if (const auto theme = args.get("theme")) {
    if (*theme == "dark") {
      view.theme = render::Theme::Dark;
    } else if (*theme != "light") {
      throw UsageError("--theme must be light or dark, got '" + *theme + "'");
    }
  }
  if (const auto p = args.get("projection")) {
    if (*p == "orthographic") {
      view.projection = render::Projection::Orthographic;
    } else if (*p == "perspective") {
      view.projection = render::Projection::Perspective;
    } else {
      throw UsageError("--projection must be orthographic or perspective, got '" + *p + "'");
    }
  }
  if (const auto samples = args.integer("samples")) {
    if (*samples < 1 || *samples > 64) throw UsageError("--samples must be between 1 and 64");
    renderer.samples = *samples;
  }
  if (const auto gl = args.get("gl")) {
    if (*gl == "egl") {
      renderer.backend = render::GlBackend::Egl;
    } else if (*gl != "osmesa") {
      throw UsageError("--gl must be osmesa or egl, got '" + *gl + "'");
    }
  }
}

}  // namespace kinviz
