// Viewer frame cost: one ViewerCore frame (ImGui panel, scene draw list, offscreen render with
// the panel drawn into it) and one HUD frame, at 800x500 with OSMesa; and the viewer's frame at
// its default 1100x680 without and with the plot panel (beside, under), whose wall-clock frames/s
// are the items_per_second column (real time: OSMesa draws on worker threads).

#include <benchmark/benchmark.h>

#include "app/io/scene_source.hpp"
#include "app/viewer/hud.hpp"
#include "app/viewer/viewer.hpp"

namespace {

void BM_ViewerFrame(benchmark::State& state) {
  kinviz::ViewerOptions o;
  o.scene = "two_link";
  o.width = 800;
  o.height = 500;
  kinviz::ViewerCore core(o);
  core.state().playing = true;
  core.frame(1.0 / 60);
  for (auto _ : state) benchmark::DoNotOptimize(core.frame(1.0 / 60).rgba.data());
}
BENCHMARK(BM_ViewerFrame)->Unit(benchmark::kMillisecond);

// range(0): 0 no plot, 1 plot beside, 2 plot under (two series, playing).
void BM_ViewerFramePlot(benchmark::State& state) {
  kinviz::ViewerOptions o;
  o.scene = "two_link";
  if (state.range(0) > 0) o.plot = {"coordinates.theta1.q", "coordinates.theta2.q"};
  o.plot_under = state.range(0) == 2;
  kinviz::ViewerCore core(o);
  core.state().playing = true;
  core.frame(1.0 / 60);
  for (auto _ : state) benchmark::DoNotOptimize(core.frame(1.0 / 60).rgba.data());
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "no plot" : state.range(0) == 1 ? "beside" : "under");
}
BENCHMARK(BM_ViewerFramePlot)->Arg(0)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// Holding a coordinate rebuilds the scene view (it resamples traces and centrodes): the cost
// of each slider step, besides the frame itself.
void BM_HoldCoordinateRebuild(benchmark::State& state) {
  const kinviz::Scene scene = kinviz::loadScene("four_bar");
  kinviz::render::ViewOptions vo;
  vo.width = 800;
  vo.height = 500;
  kinviz::SidePanelState ps = kinviz::initialSidePanelState(scene, vo);
  ps.overrides[0].enabled = true;
  for (auto _ : state) {
    ps.overrides[0].value += 1e-3;
    const kinviz::Scene held = kinviz::applyOverrides(scene, ps.overrides);
    kinviz::render::SceneView view(held, vo);
    benchmark::DoNotOptimize(view.camera());
  }
}
BENCHMARK(BM_HoldCoordinateRebuild)->Unit(benchmark::kMillisecond);

void BM_HudFrame(benchmark::State& state) {
  const kinviz::Scene scene = kinviz::loadScene("two_link");
  kinviz::render::ViewOptions vo;
  vo.width = 800;
  vo.height = 500;
  kinviz::render::SceneView view(scene, vo);
  kinviz::render::GlRenderer renderer;
  kinviz::Hud hud;
  kinviz::Data data(scene.model);
  kinviz::render::LabelHistory history;
  kinviz::render::Image image;
  double t = 0;
  for (auto _ : state) {
    t += 1.0 / 30;
    kinviz::evaluate(scene.model, data, t);
    kinviz::render::DrawList list = view.build(data);
    kinviz::render::finishPicture(list, &history);
    hud.render(renderer, list, scene.model, data, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_HudFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
