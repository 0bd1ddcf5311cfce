// What the vector backend's solids cost: the shaded facets of a still (shadedSolids,
// render/solid_polygons.cpp) and joining them into as few polygons as keep their look
// (mergeSolidFacets, render/solid_facet_merge.cpp), for three examples with many round solids,
// at the figure size of `kinviz figure` (1600x1000).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "kinematics/evaluate.hpp"
#include "kinematics/scene.hpp"
#include "render/picture.hpp"
#include "render/scene_view.hpp"
#include "render/solid_facet_merge.hpp"
#include "render/solid_polygons.hpp"

namespace {

const char* const kNames[] = {"four_bar", "legged_walker", "spatial_arm"};

kinviz::render::DrawList figure(int index) {
  static std::vector<kinviz::Scene> scenes;
  if (scenes.empty())
    for (const char* name : kNames)
      scenes.push_back(kinviz::loadSceneFile(std::string(KINVIZ_SOURCE_DIR) + "/assets/scenes/" +
                                             name + ".yaml"));
  const kinviz::Scene& s = scenes[std::size_t(index)];
  kinviz::render::ViewOptions options;
  options.width = 1600;
  options.height = 1000;
  kinviz::Data now(s.model);
  kinviz::evaluate(s.model, now, s.figure_times.back());
  kinviz::render::SceneView view(s, options);
  view.frameFor(now);
  kinviz::render::DrawList list = view.buildFigure(now);
  kinviz::render::finishPicture(list);
  return list;
}

void BM_ShadedSolids(benchmark::State& state) {
  const kinviz::render::DrawList list = figure(int(state.range(0)));
  std::size_t facets = 0;
  for (auto _ : state) {
    const std::vector<kinviz::render::ShadedPolygon> polys = kinviz::render::shadedSolids(list);
    facets = polys.size();
    benchmark::DoNotOptimize(polys.data());
  }
  state.SetLabel(std::string(kNames[state.range(0)]) + ", " + std::to_string(facets) + " facets");
}
BENCHMARK(BM_ShadedSolids)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_MergeSolidFacets(benchmark::State& state) {
  const kinviz::render::DrawList list = figure(int(state.range(0)));
  const std::vector<kinviz::render::ShadedPolygon> facets = kinviz::render::shadedSolids(list);
  std::size_t merged = 0;
  for (auto _ : state) {
    const std::vector<kinviz::render::ShadedPolygon> out = kinviz::render::mergeSolidFacets(facets);
    merged = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(std::string(kNames[state.range(0)]) + ", " + std::to_string(facets.size()) +
                 " -> " + std::to_string(merged) + " polygons");
}
BENCHMARK(BM_MergeSolidFacets)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
