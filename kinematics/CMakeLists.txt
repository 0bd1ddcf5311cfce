# kinematics: two libraries, one per layer (docs/architecture.md).
#   kinematics  the maths core: spatial maths, coordinate motions with exact derivatives, the
#               multibody model and its evaluation, analyses, dynamics, mobile bases,
#               quadrotors. Eigen only: no files, no YAML, no picture settings.
#   scene       the scene layer (scene/): the scene file's reading and building, and the figure
#               specifications (scene/figure/). Built on the core and yaml-cpp.
set(KINVIZ_CORE_FOLDERS spatial motion multibody algorithm graphical dynamics bases quadrotor)
set(KINEMATICS_SOURCES)
foreach(folder ${KINVIZ_CORE_FOLDERS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  list(APPEND KINEMATICS_SOURCES ${sources})
endforeach()
add_library(kinematics ${KINVIZ_LIBRARY_TYPE} ${KINEMATICS_SOURCES})
target_include_directories(kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinematics PUBLIC Eigen3::Eigen)
kinviz_precompile(kinematics)

add_subdirectory(scene)
