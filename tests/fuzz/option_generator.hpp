#pragma once
// Option sets for the fuzz driver's `generated` target: a kinviz command line (check, eval,
// figure, render or plot) for a generated scene, with the options a user combines (times, sizes,
// scales, themes, formats, layers, frame ranges, quantities) and now and then one a user gets
// wrong (a bad size, an unknown layer, a time outside the span).

#include <filesystem>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_rng.hpp"
#include "tests/fuzz/scene_generator.hpp"

namespace kinviz::fuzz {

/// The words of one command line (the command first, without "kinviz") for the scene file
/// `scene_path`, writing any output under `out_dir`.
std::vector<std::string> generateOptions(Rng& rng, const GeneratedScene& scene,
                                         const std::filesystem::path& scene_path,
                                         const std::filesystem::path& out_dir);

}  // namespace kinviz::fuzz
