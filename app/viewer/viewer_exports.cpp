#include "app/viewer/viewer.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>

#include "app/cli/frame_count.hpp"
#include "app/commands/frame_pipeline.hpp"
#include "app/commands/render_commands.hpp"
#include "app/viewer/view_args.hpp"
#include "app/viewer/viewer_sequence.hpp"

namespace kinviz {

namespace {

// A value for `--set NAME=VALUE` in plain decimal notation that reads back exactly.
std::string setValue(double v) {
  char buf[400];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (ec != std::errc()) return exactNumber(v);
  return std::string(buf, ptr);
}

}  // namespace

std::vector<std::string> ViewerCore::figureCommand(const std::string& png) const {
  std::vector<std::string> w = {"figure", options_.scene, "-o",
                                png,      "--time",       exactNumber(state_.time)};
  w.insert(w.end(),
           {"--size", std::to_string(options_.width) + "x" + std::to_string(options_.height)});
  const render::ViewOptions v = exportView();
  if (v.theme == render::Theme::Dark) w.insert(w.end(), {"--theme", "dark"});
  if (v.transparent) w.push_back("--transparent");
  if (v.projection)
    w.insert(w.end(),
             {"--projection",
              *v.projection == render::Projection::Orthographic ? "orthographic" : "perspective"});
  if (options_.renderer.samples != 4)
    w.insert(w.end(), {"--samples", std::to_string(options_.renderer.samples)});
  if (options_.renderer.backend == render::GlBackend::Egl) w.insert(w.end(), {"--gl", "egl"});
  // The command line's --set options, minus those the sliders now hold, then the holds.
  const Model& m = base_.model;
  for (const std::string& s : options_.sets) {
    const std::string name = s.substr(0, s.find('='));
    const int c = m.coordinateIndex(name);
    const bool held = c >= 0 && std::size_t(c) < state_.overrides.size() &&
                      state_.overrides[std::size_t(c)].enabled;
    if (!held) w.insert(w.end(), {"--set", s});
  }
  for (std::size_t i = 0; i < state_.overrides.size(); ++i) {
    const CoordinateOverride& o = state_.overrides[i];
    const MotionKind k = m.coordinates[i].kind;
    if (o.enabled && k != MotionKind::Solved && k != MotionKind::Linked)
      w.insert(w.end(), {"--set", m.coordinates[i].name + "=" + setValue(o.value)});
  }
  const std::vector<std::string> view_words = viewOptionWords(v);
  w.insert(w.end(), view_words.begin(), view_words.end());
  if (plot_) {
    w.insert(w.end(), {"--plot", state_.plot.quantities});
    if (state_.plot.under) w.push_back("--plot-under");
  }
  return w;
}

std::vector<std::string> ViewerCore::renderCommand(const std::string& dir) const {
  std::vector<std::string> w = figureCommand("");
  // figure SCENE -o PNG --time T ... -> render SCENE -o DIR ...
  w[0] = "render";
  w[3] = dir;
  w.erase(w.begin() + 4, w.begin() + 6);  // --time T
  if (options_.sequence_duration > 0)
    w.insert(w.begin() + 4, {"--duration", exactNumber(options_.sequence_duration)});
  return w;
}

std::string ViewerCore::saveFigure() {
  std::filesystem::create_directories(options_.out_dir);
  char name[64];
  std::snprintf(name, sizeof name, "figure_t%.3f.png", state_.time);
  const std::string png = (std::filesystem::path(options_.out_dir) / name).string();
  const std::vector<std::string> words = figureCommand(png);
  const std::string command = "kinviz " + shellCommand(words);
  message(command);
  const int status = runFigure(std::vector<std::string>(words.begin() + 1, words.end()));
  message(status == 0 ? "wrote " + png : "figure failed (status " + std::to_string(status) + ")");
  return command;
}

bool ViewerCore::sequenceRunning() const {
  return sequence_ != nullptr;
}

void ViewerCore::runRequests() {
  if (state_.save_figure) {
    state_.save_figure = false;
    saveFigure();
  }
  if (state_.render_sequence) {
    state_.render_sequence = false;
    if (sequence_) return;
    auto s = std::make_unique<Sequence>();
    s->scene = scene_;
    s->dir = options_.out_dir;
    s->fps = scene_.fps;
    const double duration = options_.sequence_duration > 0
                                ? options_.sequence_duration
                                : scene_.model.end_time - scene_.model.start_time;
    const std::optional<int> total = animationFrameCount(duration, s->fps);
    if (!total) {
      message("not rendered: more than " + std::to_string(kMaxFrames) +
              " frames (see docs/limits.md)");
      return;
    }
    s->total = *total;
    render::ViewOptions v = exportView();
    if (plot_) {
      // The sequence has the plot panel too, laid out over the whole frame (as `render --plot`).
      try {
        s->plot.emplace(*plot_model_, plotRequest(false), v.width, v.height, v.scale, v.theme,
                        v.transparent);
      } catch (const std::exception& e) {
        message(std::string("not rendered: ") + e.what());
        return;
      }
      v.width = s->plot->mechanismRect().w;
      v.height = s->plot->mechanismRect().h;
    }
    s->view = std::make_unique<render::SceneView>(s->scene, v);
    s->data.emplace(s->scene.model);
    std::filesystem::create_directories(s->dir);
    FramePipelineOptions po;
    po.outputDir = s->dir;
    s->pipeline = std::make_unique<FramePipeline>(po);
    std::vector<std::string> words = renderCommand(s->dir);
    s->command = "kinviz " + shellCommand(words);
    message(s->command);
    sequence_ = std::move(s);
    state_.sequence_progress = 0.0;
  }
}

void ViewerCore::stepSequence() {
  if (!sequence_) return;
  Sequence& s = *sequence_;
  try {
    for (int n = 0; n < 3 && s.next < s.total; ++n, ++s.next) {
      const double t = s.scene.model.start_time + double(s.next) / s.fps;
      evaluate(s.scene.model, *s.data, t);
      render::DrawList list = s.view->build(*s.data);
      render::finishPicture(list, &s.history);
      render::Image frame;
      if (s.plot) {
        renderer_->render(s.plot->compose(std::move(list), t), frame);
      } else {
        renderer_->render(list, frame);
      }
      s.pipeline->push(s.next, std::move(frame));
    }
    state_.sequence_progress = double(s.next) / double(s.total);
    if (s.next >= s.total) {
      s.pipeline->finish();
      message("wrote " + std::to_string(s.total) + " frames to " + s.dir);
      sequence_.reset();
      state_.sequence_progress = -1.0;
    }
  } catch (const std::exception& e) {
    message(std::string("render sequence failed: ") + e.what());
    sequence_.reset();
    state_.sequence_progress = -1.0;
  }
}

}  // namespace kinviz
