#pragma once
// The GL layer: draws a DrawList into an Image through an offscreen, multisampled framebuffer.
// No GL headers here (the implementation is in gl_renderer.cpp).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/backends/gl/gl_context.hpp"
#include "render/compose/composition.hpp"
#include "render/draw_list/draw_list.hpp"
#include "render/draw_list/image.hpp"

namespace kinviz::render {

struct GlFunctions;

/// Extra GL drawing into a finished frame (e.g. an ImGui panel), called after the draw list and
/// the MSAA resolve, before read-back, with the GL table of the current context and the frame
/// size. The single-sample framebuffer is bound, the viewport covers it, depth test is off and
/// blending is ONE, ONE_MINUS_SRC_ALPHA (premultiplied colours); GL row 0 is the top image row.
using GlOverlay = std::function<void(const GlFunctions& gl, int width, int height)>;

/// How to create the renderer.
struct RendererOptions {
  GlBackend backend = GlBackend::OSMesa;
  int samples = 4;  ///< MSAA samples, 1 (none) .. GL_MAX_SAMPLES; larger values are clamped
  /// Reference path for tests: multisample the whole frame, not only the solids' regions
  /// (msaa_regions.hpp). Slower; the solids come out byte for byte the same.
  bool multisample_whole_frame = false;
};

/// Wall-clock milliseconds of the last render() call.
struct RenderTimings {
  double draw_ms = 0;      ///< building vertices, drawing, MSAA resolve, until the GPU is done
  double readback_ms = 0;  ///< glReadPixels into the Image (and un-premultiplying alpha)
};

/// Draws draw lists into RGBA8 images (rows top-down, straight alpha). Reusable frame after
/// frame; the framebuffer is reallocated only when the size changes. Texts are anchored on
/// their baseline: at its left end (Align::Left), middle (Center) or right end (Right).
/// Arrows are flat screen-facing shapes drawn over the solids; double_head stacks two heads at
/// the tip (the convention for angular quantities). Same draw list -> same bytes.
class GlRenderer {
 public:
  /// Creates the GL context and resources; throws GlError (system) or std::invalid_argument
  /// (samples < 1).
  explicit GlRenderer(const RendererOptions& options = {});
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  /// Draws `list` into `out` (resized to list.width x list.height). Throws
  /// std::invalid_argument for a size outside 1..maxImageSize() or a bad scale, std::runtime_error
  /// for malformed UTF-8 text, GlError for GL failures.
  void render(const DrawList& list, Image& out);
  /// Like render(), then runs `overlay` on the same frame before reading it back.
  void render(const DrawList& list, Image& out, const GlOverlay& overlay);
  /// Draws a composition (composition.hpp) whose lists are finished into `out` (resized to its
  /// size): its background, each panel's list into its rectangle (as its viewport), the overlay
  /// over all. Throws as render() does, and std::invalid_argument for an unfinished list, a
  /// panel list not of its rectangle's size or a rectangle outside the image.
  void render(const Composition& composition, Image& out);
  /// Like render(composition, out), then runs `overlay` over the whole frame before read-back.
  void render(const Composition& composition, Image& out, const GlOverlay& overlay);
  /// Timings of the last render().
  RenderTimings lastTimings() const;
  /// The MSAA sample count in use (after clamping).
  int samples() const;
  /// Largest width / height accepted (8192, or less if the driver says so).
  int maxImageSize() const;
  /// Notes about the set-up, e.g. "samples clamped from 64 to 16 (GL_MAX_SAMPLES)".
  const std::vector<std::string>& warnings() const;
  /// The backend and GL implementation, e.g. "osmesa: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe".
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinviz::render
