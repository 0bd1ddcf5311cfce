# python: the kinviz Python module, `import kinviz` with PYTHONPATH=build/python. Its compiled
# part kinviz._kinviz (bindings/, pybind11 from Debian's pybind11-dev) calls the functions the
# command line calls (app/); the package's Python files (kinviz/) are copied next to it.
find_package(pybind11 CONFIG REQUIRED)

file(GLOB KINVIZ_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
# NO_EXTRAS: no link-time optimisation of the whole static kinviz into the module (minutes of
# linking), no stripping.
pybind11_add_module(kinviz_python MODULE NO_EXTRAS ${KINVIZ_PYTHON_SOURCES})
target_link_libraries(kinviz_python PRIVATE kinviz_app)
# The module is a shared object that links the project's static libraries: their objects are
# position independent (-fPIC). The programs and the tests' precompiled headers keep the
# compiler's default (-fPIE), so that the test programs and their headers agree.
set_target_properties(kinematics scene render render_gl kinviz_app
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(kinviz_python PROPERTIES OUTPUT_NAME _kinviz LIBRARY_OUTPUT_DIRECTORY
                                               ${PROJECT_BINARY_DIR}/python/kinviz)

file(GLOB KINVIZ_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinviz/*.py)
set(copied)
foreach(file ${KINVIZ_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  set(out ${PROJECT_BINARY_DIR}/python/kinviz/${name})
  add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${out}
                     DEPENDS ${file})
  list(APPEND copied ${out})
endforeach()
add_custom_target(kinviz_python_files ALL DEPENDS ${copied})
add_dependencies(kinviz_python kinviz_python_files)
