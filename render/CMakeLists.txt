# render: the CPU layer (scene state -> draw list, text layout) and the GL layer (gl_*.cpp:
# OSMesa / EGL context, framebuffer, drawing). Only gl_* files include GL headers.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(render STATIC ${RENDER_SOURCES})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(render PRIVATE GL_GLEXT_PROTOTYPES=1)
target_link_libraries(render PUBLIC kinematics PRIVATE PkgConfig::OSMESA PkgConfig::EGL
                      PkgConfig::GL Threads::Threads)
