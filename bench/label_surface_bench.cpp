// What suiting labels to the surfaces under them costs (render/finish/labels/label_surface.cpp):
// the whole finishing pass of a 960x600 still, and the label-surface step alone (it shades the
// solids when a label lies on one), for three examples with labels on bodies.
#include <benchmark/benchmark.h>

#include <string>

#include "bench/example_figure.hpp"
#include "render/finish/labels/label_surface.hpp"
#include "render/finish/picture.hpp"

namespace {

const char* const kNames[] = {"wheel_on_circle", "rotating_frame", "two_link"};

kinviz::render::DrawList figure(int index) {
  kinviz::render::ViewOptions options;
  options.width = 960;
  options.height = 600;
  options.theme = kinviz::render::Theme::Dark;
  return kinviz::bench::exampleFigure(kinviz::bench::loadedExample(kNames[index]), options);
}

void BM_FinishPicture(benchmark::State& state) {
  const kinviz::render::DrawList list = figure(int(state.range(0)));
  for (auto _ : state) {
    kinviz::render::DrawList copy = list;
    kinviz::render::finishPicture(copy);
    benchmark::DoNotOptimize(copy.finished.labels.data());
  }
  state.SetLabel(kNames[state.range(0)]);
}
BENCHMARK(BM_FinishPicture)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_SuitLabelsToSurfaces(benchmark::State& state) {
  kinviz::render::DrawList list = figure(int(state.range(0)));
  kinviz::render::finishPicture(list);
  for (auto _ : state) {
    kinviz::render::DrawList copy = list;
    kinviz::render::suitLabelsToSurfaces(copy);
    benchmark::DoNotOptimize(copy.finished.labels.data());
  }
  state.SetLabel(kNames[state.range(0)]);
}
BENCHMARK(BM_SuitLabelsToSurfaces)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
