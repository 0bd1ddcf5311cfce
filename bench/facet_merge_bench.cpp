// What the vector backend's solids cost: the shaded facets of a still (shadedSolids,
// render/solids/solid_polygons.cpp) and joining them into as few polygons as keep their look
// (mergeSolidFacets, render/solids/solid_facet_merge.cpp), for three examples with many round
// solids, at the figure size of `kinviz figure` (1600x1000); each with the sphere parts' faces
// shaded on their own (second argument 0) and with their parts' radial gradients (1: what the
// vector backend draws; the fits are in BM_ShadedSolids).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/example_figure.hpp"
#include "render/finish/picture.hpp"
#include "render/solids/solid_facet_merge.hpp"
#include "render/solids/solid_polygons.hpp"

namespace {

const char* const kNames[] = {"four_bar", "legged_walker", "spatial_arm"};

kinviz::render::DrawList figure(int index) {
  kinviz::render::ViewOptions options;
  options.width = 1600;
  options.height = 1000;
  kinviz::render::DrawList list =
      kinviz::bench::exampleFigure(kinviz::bench::loadedExample(kNames[index]), options);
  kinviz::render::finishPicture(list);
  return list;
}

kinviz::render::SphereFill fill(const benchmark::State& state) {
  return state.range(1) ? kinviz::render::SphereFill::Radial : kinviz::render::SphereFill::Facets;
}

void BM_ShadedSolids(benchmark::State& state) {
  const kinviz::render::DrawList list = figure(int(state.range(0)));
  std::size_t facets = 0;
  for (auto _ : state) {
    const std::vector<kinviz::render::ShadedPolygon> polys =
        kinviz::render::shadedSolids(list, fill(state));
    facets = polys.size();
    benchmark::DoNotOptimize(polys.data());
  }
  state.SetLabel(std::string(kNames[state.range(0)]) + ", " + std::to_string(facets) + " facets");
}
BENCHMARK(BM_ShadedSolids)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

void BM_MergeSolidFacets(benchmark::State& state) {
  const kinviz::render::DrawList list = figure(int(state.range(0)));
  const std::vector<kinviz::render::ShadedPolygon> facets =
      kinviz::render::shadedSolids(list, fill(state));
  std::size_t merged = 0;
  for (auto _ : state) {
    const std::vector<kinviz::render::ShadedPolygon> out = kinviz::render::mergeSolidFacets(facets);
    merged = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(std::string(kNames[state.range(0)]) + ", " + std::to_string(facets.size()) +
                 " -> " + std::to_string(merged) + " polygons");
}
BENCHMARK(BM_MergeSolidFacets)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
