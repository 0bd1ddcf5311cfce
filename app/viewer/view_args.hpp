#pragma once
// Command-line options for what the viewer's panel changes (hidden layers, arrow scales,
// camera orbit, zoom and pan), shared by `render` and `figure`, and the reverse: the words that
// reproduce a set of view options, so the viewer can print an equivalent command line.

#include <string>
#include <vector>

#include "app/cli/args.hpp"
#include "render/backends/gl/gl_renderer.hpp"
#include "render/view/view_options.hpp"

namespace kinviz {

/// Declares --hide, --velocity-scale, --acceleration-scale, --angular-velocity-scale, --orbit,
/// --zoom and --pan on `args`.
void declareViewOptions(Args& args);

/// Applies the options declared by declareViewOptions() to `view`. Throws UsageError naming the
/// option and what it expects.
void applyViewOptions(const Args& args, render::ViewOptions& view);

/// Declares --theme, --projection, --samples and --gl (the picture's style and renderer), shared
/// by render, figure and view.
void declareStyleOptions(Args& args);

/// Applies the options declared by declareStyleOptions(). Throws UsageError.
void applyStyleOptions(const Args& args, render::ViewOptions& view,
                       render::RendererOptions& renderer);

/// Names of the layers --hide accepts, in a fixed order.
const std::vector<std::string>& layerNames();

/// The words (e.g. {"--hide", "velocity,grid", "--zoom", "1.5"}) that make applyViewOptions()
/// reproduce the layers, scales, orbit, zoom and pan of `view` from the defaults exactly.
std::vector<std::string> viewOptionWords(const render::ViewOptions& view);

/// Shortest decimal text that reads back as exactly `value`.
std::string exactNumber(double value);

/// Joins words into one shell command line, quoting where needed.
std::string shellCommand(const std::vector<std::string>& words);

}  // namespace kinviz
