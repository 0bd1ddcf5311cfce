# render: two libraries.
#   render     the CPU layer, no GL: the view (scene state -> draw list, view/), framing
#              (framing/), the finishing pass (finish/: screen geometry, label placement in
#              finish/labels/), text (text/), solids as polygons (solids/), composition
#              (compose/), plots (plot/), the draw list itself (draw_list/) and the vector backend
#              (backends/vector/, cairo and FreeType).
#   render_gl  the GL backend (backends/gl/): OSMesa / EGL context, GL loader, the renderer that
#              rasterises finished draw lists, with its GLSL sources (backends/gl/shaders/)
#              embedded at build time. Only backends/gl/ includes GL headers (a test checks).
# GL entry points are loaded at run time through OSMesaGetProcAddress / eglGetProcAddress
# (backends/gl/gl_loader.cpp): libGL's dispatch (glvnd) does not reach an OSMesa context, so
# libGL is deliberately not linked. stb_truetype comes from Debian's prebuilt libstb.
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER RENDER_SOURCES EXCLUDE REGEX "/render/backends/gl/")

add_library(render ${KINVIZ_LIBRARY_TYPE} ${RENDER_SOURCES})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(render PUBLIC scene PRIVATE PkgConfig::STB PkgConfig::CAIRO)
kinviz_precompile(render)

add_subdirectory(backends/gl)
