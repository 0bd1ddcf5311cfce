# render: two libraries.
#   render     the CPU layer, no GL: scene view (scene state -> draw list), the finishing pass
#              (screen geometry, text layout, label placement), fonts, unit meshes.
#   render_gl  the GL backend (gl_*.cpp): OSMesa / EGL context, GL loader, the renderer that
#              rasterises finished draw lists, with its GLSL sources (render/shaders/*.glsl)
#              embedded at build time. Only gl_* files include GL headers (a test checks).
# GL entry points are loaded at run time through OSMesaGetProcAddress / eglGetProcAddress
# (render/gl_loader.cpp): libGL's dispatch (glvnd) does not reach an OSMesa context, so libGL
# is deliberately not linked. stb_truetype comes from Debian's prebuilt libstb. The vector
# backend (vector_backend.cpp) draws through cairo and FreeType, without GL.
file(GLOB RENDER_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB RENDER_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl_*.cpp)
set(RENDER_SOURCES ${RENDER_ALL})
list(REMOVE_ITEM RENDER_SOURCES ${RENDER_GL_SOURCES})

add_library(render ${KINVIZ_LIBRARY_TYPE} ${RENDER_SOURCES})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(render PUBLIC kinematics PRIVATE PkgConfig::STB PkgConfig::CAIRO)
kinviz_precompile(render)

# GLSL sources compiled into the binary (as the built-in scenes are).
file(GLOB KINVIZ_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(EMBEDDED_SHADERS_INC ${CMAKE_CURRENT_BINARY_DIR}/gl_shader_sources.inc)
add_custom_command(
  OUTPUT ${EMBEDDED_SHADERS_INC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_SHADERS_INC} -DFILES="${KINVIZ_SHADERS}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  DEPENDS ${KINVIZ_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  COMMENT "Embedding GLSL shaders")

add_library(render_gl ${KINVIZ_LIBRARY_TYPE} ${RENDER_GL_SOURCES} ${EMBEDDED_SHADERS_INC})
target_include_directories(render_gl PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(render_gl PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(render_gl PRIVATE EGL_NO_X11 MESA_EGL_NO_X11_HEADERS)
# libOSMesa is opened with dlopen (render/gl_native_osmesa.cpp), so only its headers are used.
target_include_directories(render_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(render_gl PUBLIC render PRIVATE PkgConfig::EGL Threads::Threads
                      ${CMAKE_DL_LIBS})
kinviz_precompile(render_gl)
