# app: the command line (cli/), the commands (commands/), evaluation tables and quantities
# (eval/), plots' command side (plot/), image and video writers and inputs (io/), the viewer
# window with its Dear ImGui side panel (viewer/).
# Built-in scenes: assets/scenes/*.yaml compiled into the binary.
file(GLOB KINVIZ_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/scenes/*.yaml)
set(EMBEDDED_SCENES_INC ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.inc)
add_custom_command(
  OUTPUT ${EMBEDDED_SCENES_INC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_SCENES_INC} -DFILES="${KINVIZ_SCENES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  DEPENDS ${KINVIZ_SCENES} ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  COMMENT "Embedding built-in scenes")

file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(kinviz_app ${KINVIZ_LIBRARY_TYPE} ${APP_SOURCES} ${EMBEDDED_SCENES_INC})
target_include_directories(kinviz_app PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(kinviz_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# The built-in scenes' URDF robots and meshes are read from the source tree's assets/.
target_compile_definitions(kinviz_app PRIVATE KINVIZ_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(kinviz_app PUBLIC scene render render_gl PkgConfig::DEFLATE PNG::PNG ZLIB::ZLIB
                      PkgConfig::SDL2 PkgConfig::IMGUI Threads::Threads)

kinviz_precompile(kinviz_app)

add_executable(kinviz cli/main.cpp)
target_link_libraries(kinviz PRIVATE kinviz_app)
