# Google Benchmarks: one executable per bench/*_bench.cpp. Run them by hand (see docs/benchmarks.md).
find_package(benchmark REQUIRED)
# dynamics_bench measures against Orocos KDL and MuJoCo; both are benchmark-only packages
# (packages.txt), linked into nothing else. Without them that one benchmark is skipped.
find_package(orocos_kdl QUIET)
# MuJoCo by its library and header (Debian's mujoco CMake config names a qhull include folder
# that libmujoco-dev does not need).
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "dynamics_bench" AND NOT (orocos_kdl_FOUND AND MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR))
    message(STATUS "dynamics_bench skipped: liborocos-kdl-dev and libmujoco-dev are not installed")
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE kinviz_app benchmark::benchmark)
  # The benchmarks load the built-in scenes from the source tree.
  target_compile_definitions(${name} PRIVATE KINVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name STREQUAL "dynamics_bench")
    target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS}
                                                      ${MUJOCO_INCLUDE_DIR})
    target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES} ${MUJOCO_LIBRARY})
  endif()
endforeach()
# The label ink census (render/finish/labels/label_census.hpp over every example and the crowded
# scenes of tests/scenes): a plain program that prints its counts, run by hand.
add_executable(label_ink_census label_ink_census.cpp)
target_link_libraries(label_ink_census PRIVATE render)
target_compile_definitions(label_ink_census PRIVATE KINVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
