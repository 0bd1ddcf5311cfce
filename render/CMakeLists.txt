# render: the CPU layer (scene state -> draw list, text layout) and the GL layer (gl_*.cpp:
# OSMesa / EGL context, framebuffer, drawing). Only gl_* files include GL headers.
# GL entry points are loaded at run time through OSMesaGetProcAddress / eglGetProcAddress
# (render/gl_loader.cpp): libGL's dispatch (glvnd) does not reach an OSMesa context, so libGL
# is deliberately not linked. stb_truetype comes from Debian's prebuilt libstb. The vector
# backend (vector_backend.cpp) draws through cairo and FreeType, without GL.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(render STATIC ${RENDER_SOURCES})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(render PRIVATE EGL_NO_X11 MESA_EGL_NO_X11_HEADERS)
# libOSMesa is opened with dlopen (render/gl_native_osmesa.cpp), so only its headers are used.
target_include_directories(render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(render PUBLIC kinematics PRIVATE PkgConfig::EGL PkgConfig::STB PkgConfig::CAIRO
                      Threads::Threads ${CMAKE_DL_LIBS})
