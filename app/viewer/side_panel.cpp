#include "app/viewer/side_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/viewer/side_panel_plot.hpp"

namespace kinviz {

namespace {

constexpr double kPi = 3.14159265358979323846;

void record(SidePanelState& state, const std::string& name) {
  recordWidget(state, name);
}

bool checkbox(SidePanelState& state, const char* label, const std::string& name, bool& value) {
  const bool changed = ImGui::Checkbox(label, &value);
  record(state, name);
  return changed;
}

bool sliderDouble(const char* label, double& value, double lo, double hi, const char* format,
                  bool logarithmic = false) {
  return ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &lo, &hi, format,
                             logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
}

bool isDriven(const Coordinate& c) {
  return c.kind == MotionKind::Constant || c.kind == MotionKind::Expression ||
         c.kind == MotionKind::Keyframes;
}

const std::string& frameName(const Model& m, int f) {
  return m.frames[std::size_t(f)].name;
}

void vectorLine(const char* what, const Eigen::Vector3d& v) {
  ImGui::Text("%s % .4f % .4f % .4f", what, v.x(), v.y(), v.z());
}

}  // namespace

void recordWidget(SidePanelState& state, const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  state.widgets[name] = WidgetRect{a.x, a.y, b.x, b.y};
}

SidePanelState initialSidePanelState(const Scene& scene, const render::ViewOptions& view) {
  SidePanelState s;
  const Model& m = scene.model;
  s.time = m.start_time;
  s.view = view;
  s.overrides.resize(m.coordinates.size());
  s.ranges.resize(m.coordinates.size());
  // Slider ranges: the span each coordinate covers over the motion, padded.
  std::vector<double> lo(m.coordinates.size(), INFINITY), hi(m.coordinates.size(), -INFINITY);
  Data data(m);
  const int samples = 60;
  for (int k = 0; k < samples; ++k) {
    evaluate(m, data, m.start_time + (m.end_time - m.start_time) * k / double(samples - 1));
    for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
      lo[i] = std::min(lo[i], data.q[i].v);
      hi[i] = std::max(hi[i], data.q[i].v);
    }
  }
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    bool angle = false;
    for (const Node& n : m.nodes) angle |= n.coordinate == int(i) && n.joint == AxisJoint::Revolute;
    const double span = hi[i] - lo[i];
    const double pad = span > 1e-9 ? 0.25 * span
                       : angle     ? kPi
                                   : 0.5 * std::max(1.0, std::abs(lo[i]));
    s.ranges[i] = {lo[i] - pad, hi[i] + pad};
    s.overrides[i].value = 0.5 * (lo[i] + hi[i]);
  }
  if (m.points.empty()) {
    s.readout.frame = true;
    s.readout.index = m.frames.size() > 1 ? int(m.frames.size()) - 1 : 0;
  }
  return s;
}

Readout computeReadout(const Model& model, const Data& data, const ReadoutChoice& choice) {
  if (choice.expressed_in < 0 || std::size_t(choice.expressed_in) >= model.frames.size())
    throw std::out_of_range("readout: no frame with index " + std::to_string(choice.expressed_in));
  Readout r;
  PointState p;
  if (choice.frame) {
    if (choice.index < 0 || std::size_t(choice.index) >= model.frames.size())
      throw std::out_of_range("readout: no frame with index " + std::to_string(choice.index));
    const NodeState s = frameState(model, data, choice.index);
    p.I_r_OP = s.I_r_ON;
    p.I_v_P = s.I_v_N;
    p.I_a_P = s.I_a_N;
    r.name = "origin of " + model.frames[std::size_t(choice.index)].name;
  } else {
    if (choice.index < 0 || std::size_t(choice.index) >= model.points.size())
      throw std::out_of_range("readout: no point with index " + std::to_string(choice.index));
    p = pointState(model, data, choice.index);
    r.name = model.points[std::size_t(choice.index)].name;
  }
  const Eigen::Matrix3d R_FI = frameState(model, data, choice.expressed_in).R_IN.transpose();
  r.F_r_OP = R_FI * p.I_r_OP;
  r.F_v_P = R_FI * p.I_v_P;
  r.F_a_P = R_FI * p.I_a_P;
  return r;
}

Scene applyOverrides(const Scene& scene, const std::vector<CoordinateOverride>& overrides) {
  Scene out = scene;
  for (std::size_t i = 0; i < overrides.size() && i < out.model.coordinates.size(); ++i) {
    if (!overrides[i].enabled) continue;
    Coordinate& c = out.model.coordinates[i];
    if (!isDriven(c)) continue;  // loop-closure and linked coordinates stay as they are
    c.kind = MotionKind::Constant;
    c.value = overrides[i].value;
    c.expression.reset();
    c.keyframes.reset();
  }
  return out;
}

bool advancePlayback(const Scene& scene, double dt, SidePanelState& state) {
  if (!state.playing || !(dt > 0)) return false;
  const double t0 = scene.model.start_time, t1 = scene.model.end_time;
  double t = state.time + dt * state.speed;
  if (t > t1) {
    if (state.loop && t1 > t0) {
      t = t0 + std::fmod(t - t0, t1 - t0);
    } else {
      t = t1;
      state.playing = false;
    }
  }
  const bool changed = t != state.time;
  state.time = t;
  return changed;
}

void resetView(SidePanelState& state) {
  state.view.orbit_azimuth_deg = 0.0;
  state.view.orbit_elevation_deg = 0.0;
  state.view.zoom = 1.0;
  state.view.pan = Eigen::Vector2d::Zero();
}

bool handleCameraMouse(SidePanelState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return false;
  bool changed = false;
  const double h = std::max(1.0f, io.DisplaySize.y);
  const ImVec2 d = io.MouseDelta;
  const bool moved = (d.x != 0.0f || d.y != 0.0f) && d.x > -1e6f && d.y > -1e6f;
  if (moved && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    state.view.orbit_azimuth_deg -= 0.4 * d.x;
    state.view.orbit_elevation_deg =
        std::clamp(state.view.orbit_elevation_deg + 0.4 * d.y, -179.0, 179.0);
    changed = true;
  } else if (moved && (ImGui::IsMouseDown(ImGuiMouseButton_Right) ||
                       ImGui::IsMouseDown(ImGuiMouseButton_Middle))) {
    // Pan is in units of the framed half height, which spans h / 2 pixels.
    state.view.pan.x() += 2.0 * d.x / h;
    state.view.pan.y() += 2.0 * d.y / h;
    changed = true;
  }
  if (io.MouseWheel != 0.0f) {
    state.view.zoom =
        std::clamp(state.view.zoom * std::pow(1.15, double(io.MouseWheel)), 0.05, 50.0);
    changed = true;
  }
  return changed;
}

namespace {
bool drawViewTab(const Scene& scene, SidePanelState& state);
bool drawMotionTab(const Scene& scene, const Data& data, SidePanelState& state);
void drawReadout(const Model& m, const Data& data, SidePanelState& state);
void drawExportTab(SidePanelState& state);
}  // namespace

SidePanelChanges drawSidePanel(const Scene& scene, const Data& data, SidePanelState& state) {
  const Model& m = scene.model;
  SidePanelChanges ch;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - kPanelWidth, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y), ImGuiCond_Always);
  state.widgets.clear();
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6.0f, 3.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(5.0f, 2.0f));
  ImGui::Begin("kinviz", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar);
  record(state, "panel");
  ImGui::TextUnformatted(scene.title.empty() ? scene.name.c_str() : scene.title.c_str());
  ImGui::PushItemWidth(-110.0f);

  // Timeline.
  ImGui::Separator();
  double t = state.time;
  if (sliderDouble("time (s)", t, m.start_time, m.end_time, "%.3f")) {
    state.time = std::clamp(t, m.start_time, m.end_time);
    ch.time = true;
  }
  record(state, "time");
  if (ImGui::Button(state.playing ? "Pause" : "Play", ImVec2(70, 0))) {
    state.playing = !state.playing;
    if (state.playing && state.time >= m.end_time && !state.loop) state.time = m.start_time;
    ch.time = true;
  }
  record(state, "play");
  ImGui::SameLine();
  if (ImGui::Button("|<")) {
    state.time = m.start_time;
    ch.time = true;
  }
  record(state, "rewind");
  ImGui::SameLine();
  checkbox(state, "loop", "loop", state.loop);
  if (sliderDouble("speed", state.speed, 0.05, 4.0, "%.2fx", true)) ch.time = true;
  record(state, "speed");

  ImGui::BeginTabBar("sections");
  const bool view_tab = ImGui::BeginTabItem("View");
  record(state, "tab.view");
  if (view_tab) {
    ch.view |= drawViewTab(scene, state);
    ImGui::EndTabItem();
  }
  const bool motion_tab = ImGui::BeginTabItem("Motion");
  record(state, "tab.motion");
  if (motion_tab) {
    ch.overrides |= drawMotionTab(scene, data, state);
    ImGui::EndTabItem();
  }
  const bool plot_tab = ImGui::BeginTabItem("Plot");
  record(state, "tab.plot");
  if (plot_tab) {
    ch.plot |= drawPlotTab(scene, state);
    ImGui::EndTabItem();
  }
  const bool export_tab = ImGui::BeginTabItem("Export");
  record(state, "tab.export");
  if (export_tab) {
    drawExportTab(state);
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
  ImGui::PopItemWidth();
  ImGui::PopStyleVar(2);
  ImGui::End();
  return ch;
}

namespace {

bool drawMotionTab(const Scene& scene, const Data& data, SidePanelState& state) {
  const Model& m = scene.model;
  bool changed = false;
  if (ImGui::CollapsingHeader("Coordinates", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
      const Coordinate& c = m.coordinates[i];
      ImGui::PushID(int(i));
      if (isDriven(c) && i < state.overrides.size()) {
        CoordinateOverride& o = state.overrides[i];
        if (checkbox(state, "##hold", "hold." + c.name, o.enabled)) changed = true;
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("hold %s at the slider's value", c.name.c_str());
        ImGui::SameLine();
        double v = o.enabled ? o.value : data.q[i].v;
        const auto [lo, hi] = state.ranges[i];
        if (sliderDouble(c.name.c_str(), v, lo, hi, "%.4f")) {
          o.enabled = true;
          o.value = v;
          changed = true;
        }
        record(state, "coordinate." + c.name);
      } else {
        ImGui::Text("%s = %.4f (%s)", c.name.c_str(), data.q[i].v,
                    c.kind == MotionKind::Solved      ? "loop closure"
                    : c.kind == MotionKind::Simulated ? "simulated"
                                                      : "linked");
      }
      ImGui::TextDisabled("  q' %.4f   q'' %.4f", data.q[i].d, data.q[i].dd);
      ImGui::PopID();
    }
  }

  // Readout.
  if (ImGui::CollapsingHeader("Readout", ImGuiTreeNodeFlags_DefaultOpen))
    drawReadout(m, data, state);
  return changed;
}

bool drawViewTab(const Scene& scene, SidePanelState& state) {
  SidePanelChanges ch;
  if (ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) {
    render::Layers& L = state.view.layers;
    int k = 0;
    for (const render::LayerInfo& it : render::layerTable()) {
      // Three to a row, so the panel's lower sections stay in view.
      if (k % 3 != 0) ImGui::SameLine(kPanelWidth * float(k % 3) / 3.0f);
      if (checkbox(state, it.label, std::string("layer.") + it.name, L.*it.member)) ch.view = true;
      ++k;
    }
  }

  // Arrow scales.
  if (ImGui::CollapsingHeader("Arrow scales", ImGuiTreeNodeFlags_DefaultOpen)) {
    ch.view |=
        sliderDouble("velocity##scale", state.view.velocity_scale, 0.05, 20.0, "%.2fx", true);
    record(state, "scale.velocity");
    ch.view |= sliderDouble("acceleration##scale", state.view.acceleration_scale, 0.05, 20.0,
                            "%.2fx", true);
    record(state, "scale.acceleration");
    ch.view |= sliderDouble("angular vel.##scale", state.view.angular_velocity_scale, 0.05, 20.0,
                            "%.2fx", true);
    record(state, "scale.angular_velocity");
  }

  // Camera.
  if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool planar = scene.show.planar;
    const bool ortho = state.view.projection
                           ? *state.view.projection == render::Projection::Orthographic
                           : scene.camera.orthographic.value_or(planar);
    if (ImGui::RadioButton("orthographic", ortho)) {
      state.view.projection = render::Projection::Orthographic;
      ch.view |= !ortho;
    }
    record(state, "orthographic");
    ImGui::SameLine();
    if (ImGui::RadioButton("perspective", !ortho)) {
      state.view.projection = render::Projection::Perspective;
      ch.view |= ortho;
    }
    record(state, "perspective");
    ch.view |= sliderDouble("azimuth", state.view.orbit_azimuth_deg, -180.0, 180.0, "%.1f deg");
    ch.view |= sliderDouble("elevation", state.view.orbit_elevation_deg, -179.0, 179.0, "%.1f deg");
    ch.view |= sliderDouble("zoom", state.view.zoom, 0.05, 50.0, "%.2fx", true);
    if (ImGui::Button("Reset view")) {
      resetView(state);
      ch.view = true;
    }
    record(state, "reset_view");
    ImGui::SameLine();
    ImGui::TextDisabled("drag: orbit / pan, wheel: zoom");
  }

  return ch.view;
}

void drawReadout(const Model& m, const Data& data, SidePanelState& state) {
  {
    ReadoutChoice& rc = state.readout;
    std::string preview = rc.frame           ? "frame " + frameName(m, rc.index)
                          : m.points.empty() ? std::string("-")
                                             : "point " + m.points[std::size_t(rc.index)].name;
    if (ImGui::BeginCombo("of", preview.c_str())) {
      for (std::size_t p = 0; p < m.points.size(); ++p) {
        const std::string label = "point " + m.points[p].name;
        if (ImGui::Selectable(label.c_str(), !rc.frame && rc.index == int(p))) {
          rc.frame = false;
          rc.index = int(p);
        }
      }
      for (std::size_t f = 0; f < m.frames.size(); ++f) {
        const std::string label = "frame " + m.frames[f].name;
        if (ImGui::Selectable(label.c_str(), rc.frame && rc.index == int(f))) {
          rc.frame = true;
          rc.index = int(f);
        }
      }
      ImGui::EndCombo();
    }
    record(state, "readout.of");
    if (ImGui::BeginCombo("in frame", frameName(m, rc.expressed_in).c_str())) {
      for (std::size_t f = 0; f < m.frames.size(); ++f) {
        if (ImGui::Selectable(m.frames[f].name.c_str(), rc.expressed_in == int(f)))
          rc.expressed_in = int(f);
      }
      ImGui::EndCombo();
    }
    record(state, "readout.in");
    if (rc.frame || !m.points.empty()) {
      const Readout r = computeReadout(m, data, rc);
      ImGui::TextDisabled("relative to I, components in %s", frameName(m, rc.expressed_in).c_str());
      vectorLine("r ", r.F_r_OP);
      vectorLine("v ", r.F_v_P);
      vectorLine("a ", r.F_a_P);
      ImGui::Text("|v| %.4f   |a| %.4f", r.F_v_P.norm(), r.F_a_P.norm());
    }
  }
}

void drawExportTab(SidePanelState& state) {
  {
    if (ImGui::Button("Save figure")) state.save_figure = true;
    record(state, "save_figure");
    ImGui::SameLine();
    const bool busy = state.sequence_progress >= 0.0;
    if (ImGui::Button(busy ? "Rendering..." : "Render sequence") && !busy)
      state.render_sequence = true;
    record(state, "render_sequence");
    if (busy) ImGui::ProgressBar(float(state.sequence_progress), ImVec2(-1.0f, 0.0f));
    for (const std::string& line : state.messages) ImGui::TextWrapped("%s", line.c_str());
  }
}

}  // namespace

}  // namespace kinviz
