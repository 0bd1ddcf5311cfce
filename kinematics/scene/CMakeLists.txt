# scene: the scene layer. Reads a scene file (YAML) and builds the core's Model and the figure
# specifications (figure/: display, camera, bodies, panels, annotations, styles, label syntax);
# mesh/: mesh files read through assimp (the core stays Eigen-only).
# The core includes nothing of it (tests/layering_check.sh).
file(GLOB_RECURSE SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(scene ${KINVIZ_LIBRARY_TYPE} ${SCENE_SOURCES})
target_include_directories(scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(scene PUBLIC kinematics yaml-cpp PRIVATE assimp::assimp)
# URDF robots (urdf/): urdfdom reads them, tinyxml2 gives the elements' line numbers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
target_link_libraries(scene PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML2)
kinviz_precompile(scene)
