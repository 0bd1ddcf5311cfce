# One test executable per tests/<module>/**/*_test.cpp (the tests mirror the sources' folders),
# linked against that module's library.
find_package(GTest REQUIRED)
include(GoogleTest)

# The test programs' own code (assertions, small oracles) is compiled at -O1 in every build: the
# code under test is the libraries', compiled as the build type says. It makes the tests' compile
# 20% cheaper and lets them use precompiled headers in the Release build too
# (cmake/precompiled_headers.cmake). At -O1 GCC 12 reports false -Wmaybe-uninitialized inside
# Eigen's copies (as in the sanitizer build, CMakeLists.txt): off for the tests' own code.
set(kinviz_test_optimisation -O1 -Wno-maybe-uninitialized)
add_library(kinviz_test_main STATIC test_main.cpp)
target_compile_options(kinviz_test_main PRIVATE ${kinviz_test_optimisation})
target_include_directories(kinviz_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinviz_test_main PUBLIC GTest::gtest GTest::gmock Eigen3::Eigen)
target_compile_definitions(kinviz_test_main PUBLIC KINVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           KINVIZ_BINARY_DIR="${PROJECT_BINARY_DIR}")

# Under the sanitizers a test that goes over every built-in example checks every fourth one
# (tests/example_names.hpp, tests/cli/vector_figures.sh): the same drawing and evaluation code in
# a quarter of the time; the Release run checks them all.
set(examples_every)
if(KINVIZ_SANITIZE)
  set(examples_every ENVIRONMENT KINVIZ_EXAMPLES_EVERY=4)
endif()

# The longest tests start first (ctest runs the tests of highest COST first): a fresh build folder
# has no timings of an earlier run, and ctest -j2 would start them in the order they are defined,
# fuzz_smoke last, and leave one core idle while the last long one runs alone. A COST is roughly
# the seconds the test took in the sanitizer build; a test executable's COST is its longest test's.
set(kinviz_cost_picture_test 46)
set(kinviz_cost_scene_framing_test 45)
set(kinviz_cost_simulation_test 8)
set(kinviz_cost_loop_dynamics_test 22)
set(kinviz_cost_scene_view_test 22)
set(kinviz_cost_evaluate_test 16)
set(kinviz_cost_ghost_contrast_test 15)
set(kinviz_cost_eval_extras_test 15)

function(kinviz_add_tests module library)
  file(GLOB_RECURSE tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  # One precompiled header per module, made by a carrier that links what the module's tests link,
  # so it is compiled with exactly their definitions (the app's tests get SDL2's _REENTRANT).
  if(KINVIZ_TEST_PCH)
    add_library(kinviz_test_pch_${module} STATIC ${CMAKE_CURRENT_SOURCE_DIR}/pch_carrier.cpp)
    target_link_libraries(kinviz_test_pch_${module} PRIVATE kinviz_test_main ${library})
    target_compile_options(kinviz_test_pch_${module} PRIVATE ${kinviz_test_optimisation})
    kinviz_precompile_tests(kinviz_test_pch_${module})
  endif()
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE kinviz_test_main ${library})
    target_compile_options(${name} PRIVATE ${kinviz_test_optimisation})
    kinviz_reuse_precompiled_tests(${name} kinviz_test_pch_${module})
    set(cost)
    if(DEFINED kinviz_cost_${name})
      set(cost COST ${kinviz_cost_${name}})
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module} ${cost}
                         ${examples_every} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  endforeach()
endfunction()

# The core's tests load scene files too: they link the scene layer (production code of the core
# never does; tests/layering_check.sh).
kinviz_add_tests(kinematics scene)
kinviz_add_tests(render render_gl)
kinviz_add_tests(app kinviz_app)
# A test that uses a library directly links it itself (the sanitizer build's shared libraries do
# not pass on their private dependencies).
target_link_libraries(gl_renderer_test PRIVATE PkgConfig::STB)
# The URDF reader against KDL (kdl_parser) and MuJoCo's own URDF loader: test-only packages
# (packages.txt), never linked into kinviz.
# kdl_parser's pkg-config file requires ROS's pluginlib, which Debian does not package with it: the
# library and headers are found directly.
find_package(orocos_kdl REQUIRED)
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_library(MUJOCO_TEST_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_TEST_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
target_include_directories(urdf_reference_test SYSTEM PRIVATE ${MUJOCO_TEST_INCLUDE_DIR}
                                                            ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(urdf_reference_test PRIVATE ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES}
                      ${MUJOCO_TEST_LIBRARY})

# Command-line tests: shell scripts tests/cli/*.sh run against the built binary. A tool one of them
# needs (python3, ffmpeg, rsvg-convert, pdftoppm, Xvfb, xdotool...) is in packages.txt; without it
# the script fails with one line naming the tool and its Debian package (require_tool,
# tests/cli/common.bash).
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:kinviz> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endforeach()
set_tests_properties(cli.figure_test PROPERTIES COST 57)
set_tests_properties(cli.scene_commands cli.render_test PROPERTIES COST 33)
set_tests_properties(cli.vector_figures PROPERTIES COST 23)
set_tests_properties(cli.composition_commands cli.viewer_xvfb PROPERTIES COST 14)
set_tests_properties(cli.svg_text PROPERTIES COST 25)
set_tests_properties(cli.doc_commands PROPERTIES COST 30)
if(KINVIZ_SANITIZE)
  set_tests_properties(cli.vector_figures cli.scene_commands PROPERTIES ${examples_every})
endif()

# Python tests (pytest): the module against the command line, the notebook, the Dask sweep and
# the examples of docs/python.md and docs/batch.md. Only in the build that has the module (not
# under the sanitizers: python/CMakeLists.txt, docs/testing.md).
if(TARGET kinviz_python)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(
      python.${name}
      PROPERTIES LABELS python ENVIRONMENT
                 "PYTHONPATH=${PROJECT_BINARY_DIR}/python;KINVIZ_BINARY=$<TARGET_FILE:kinviz>;KINVIZ_SOURCE_DIR=${PROJECT_SOURCE_DIR};KINVIZ_BUILD_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endif()

# Fuzzing: a deterministic mutation driver over the scene parser and evaluator, the expression
# compiler and the PNG decoder (tests/fuzz/fuzz_driver.cpp). fuzz_smoke runs it with a fixed
# seed for a fixed number of inputs: 30,000 in the Release build, 5,000 in the sanitizer build
# (ASan+UBSan, the CI's second stage, where each input costs ~5x more; the targets take turns, so
# each gets 1,666). Findings are written to BUILD/fuzz-findings, the input being run to
# BUILD/fuzz-current.bin (what a crash leaves behind).
add_executable(kinviz_fuzz fuzz/fuzz_driver.cpp fuzz/fuzz_targets.cpp fuzz/generated_target.cpp
                           fuzz/scene_generator.cpp fuzz/option_generator.cpp)
target_link_libraries(kinviz_fuzz PRIVATE kinviz_app)
target_compile_definitions(kinviz_fuzz PRIVATE KINVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# An input slower than fuzz_max_ms is a finding (the sanitizers make everything ~10x slower).
# The run tries exactly fuzz_runs inputs (fuzz_seconds is then no bound), so every machine, fast
# or slow, tries the same inputs (seed 1 gives no finding in its first 60,000 inputs in the
# Release build nor in its first 21,000 under the sanitizers; the sanitizer run keeps the first
# 5,000, which cover every target, in well under a minute).
if(KINVIZ_SANITIZE)
  set(fuzz_seconds 60)
  set(fuzz_runs 5000)
  set(fuzz_max_ms 20000)
else()
  set(fuzz_seconds 15)
  set(fuzz_runs 30000)
  set(fuzz_max_ms 2000)
endif()
add_test(NAME fuzz_smoke
         COMMAND kinviz_fuzz --source ${PROJECT_SOURCE_DIR} --seed 1 --seconds ${fuzz_seconds}
                 --runs ${fuzz_runs} --max-ms ${fuzz_max_ms}
                 --findings ${PROJECT_BINARY_DIR}/fuzz-findings
                 --current ${PROJECT_BINARY_DIR}/fuzz-current.bin)
set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 600 COST 55)
# The grammar-aware run: generated scenes and command lines (tests/fuzz/scene_generator.cpp,
# option_generator.cpp), each run as `kinviz` runs it, in this process (generated_target.cpp).
# A fixed number of inputs, a few seconds of CPU: each input costs a figure or a short render.
# Seed 1 draws a picture in 79 of its first 200 inputs and 11 of its first 40 (docs/testing.md);
# fewer than min_drew fails, so that the generator keeps reaching the drawing.
if(KINVIZ_SANITIZE)
  set(fuzz_generated_runs 40)
  set(fuzz_generated_max_ms 20000)
  set(fuzz_generated_min_drew 10)
else()
  set(fuzz_generated_runs 200)
  set(fuzz_generated_max_ms 2000)
  set(fuzz_generated_min_drew 75)
endif()
add_test(NAME fuzz_generated
         COMMAND kinviz_fuzz --source ${PROJECT_SOURCE_DIR} --target generated --seed 1
                 --runs ${fuzz_generated_runs} --max-ms ${fuzz_generated_max_ms}
                 --min-drew ${fuzz_generated_min_drew}
                 --findings ${PROJECT_BINARY_DIR}/fuzz-findings-generated
                 --current ${PROJECT_BINARY_DIR}/fuzz-current-generated.bin)
set_tests_properties(fuzz_generated PROPERTIES LABELS fuzz TIMEOUT 600 COST 20)
if(KINVIZ_LIBFUZZER)
  include(fuzz/libfuzzer.cmake)
endif()
if(KINVIZ_SANITIZE)
  # An allocation over 2 GiB is a finding (ASan reports it and aborts) rather than swapping.
  set_tests_properties(
    fuzz_smoke fuzz_generated PROPERTIES ENVIRONMENT
                          "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:max_allocation_size_mb=2048")
endif()

# The tracked C++ sources are formatted by the project's .clang-format (clang-format from
# packages.txt; Debian 12 ships version 14, whose output this tree follows). Without clang-format
# or git, or outside a git checkout, the test fails with one line saying what is missing, as the
# command-line tests do.
find_program(CLANG_FORMAT clang-format)
if(NOT CLANG_FORMAT)
  set(CLANG_FORMAT clang-format)
endif()
add_test(NAME format.clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh
                                          ${CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
set_tests_properties(format.clang_format PROPERTIES LABELS format)

# The layers include only downwards and only the GL files include GL (tests/layering_check.sh).
add_test(NAME layering.includes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.sh
                                        ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.includes PROPERTIES LABELS layering)
add_test(NAME layering.render_calls_no_dynamics
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_symbols_check.sh $<TARGET_FILE:render>)
set_tests_properties(layering.render_calls_no_dynamics PROPERTIES LABELS layering)
