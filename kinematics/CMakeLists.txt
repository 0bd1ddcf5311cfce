# kinematics: rigid-body maths, motion expressions, the scene model and its evaluation.
# Eigen and yaml-cpp only; no GL.
file(GLOB KINEMATICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinematics ${KINVIZ_LIBRARY_TYPE} ${KINEMATICS_SOURCES})
target_include_directories(kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinematics PUBLIC Eigen3::Eigen yaml-cpp)
kinviz_precompile(kinematics)
