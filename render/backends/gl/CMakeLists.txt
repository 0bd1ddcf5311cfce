# render_gl: the GL backend. Everything in this folder, and only this folder, includes GL.
file(GLOB RENDER_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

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
# libOSMesa is opened with dlopen (gl_native_osmesa.cpp), so only its headers are used.
target_include_directories(render_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(render_gl PUBLIC render PRIVATE PkgConfig::EGL Threads::Threads
                      ${CMAKE_DL_LIBS})
kinviz_precompile(render_gl)
