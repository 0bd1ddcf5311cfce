#pragma once
// An offscreen OpenGL 3.3 core context: OSMesa (default) or EGL surfaceless (Mesa). No GL
// headers here; the function table lives in gl_loader.hpp.

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace kinviz::render {

/// Which offscreen GL implementation to use (CLI: --gl osmesa|egl).
enum class GlBackend { OSMesa, Egl };

/// A GL system failure: says what failed and what to do about it.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "osmesa" or "egl".
const char* glBackendName(GlBackend backend);
/// Parses "osmesa" / "egl" (case-sensitive); throws std::invalid_argument naming the choices.
GlBackend parseGlBackend(std::string_view name);

struct GlFunctions;

/// Returns the address of a GL entry point by name (e.g. "glClear"), or null.
using GlProcLoader = void* (*)(const char* name);
struct NativeGlContext;

/// An OpenGL 3.3 core context of the chosen backend with its loaded function table. Not
/// copyable; make it current on the calling thread before issuing GL calls.
class GlContext {
 public:
  /// Creates the context and loads the entry points; throws GlError when that fails.
  explicit GlContext(GlBackend backend);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread; throws GlError when that fails.
  void makeCurrent();
  /// The GL function table (valid while this context is current).
  const GlFunctions& gl() const { return *gl_; }
  /// The backend this context was created with.
  GlBackend backend() const { return backend_; }
  /// GL_VERSION and GL_RENDERER, e.g. "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15...)".
  const std::string& description() const { return description_; }

 private:
  GlBackend backend_;
  std::unique_ptr<NativeGlContext> native_;
  std::unique_ptr<GlFunctions> gl_;
  std::string description_;
};

}  // namespace kinviz::render
