cmake_minimum_required(VERSION 3.25)
project(kinviz VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(KINVIZ_WERROR "Treat warnings as errors" OFF)
option(KINVIZ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KINVIZ_BUILD_TESTS "Build the test suite" ON)
option(KINVIZ_BUILD_BENCH "Build the benchmarks" ON)
option(KINVIZ_LIBFUZZER "Build the libFuzzer entry points (clang only; tests/fuzz/libfuzzer.cmake)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string at -O3 (GCC bug
# 105329); the warning says nothing about our code there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(KINVIZ_WERROR)
  add_compile_options(-Werror)
endif()
if(KINVIZ_SANITIZE)
  # GCC's -Wmaybe-uninitialized gives false positives under the sanitizers' instrumentation
  # (e.g. moving a std::optional<Eigen::Vector2f> member); the Release build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  # float-cast-overflow (not part of "undefined" in GCC): a double too large for the integer it
  # is converted to, e.g. int(std::floor(duration * fps)).
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # The sanitizer build is for finding errors, not for speed: -O1 with line tables only (-g1)
  # compiles in about half the time of -O2 -g (scene_view.cpp: 44 s instead of 98 s of CPU) and
  # its reports still name file and line. Whatever the build type, these flags win.
  foreach(config DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
    set(CMAKE_CXX_FLAGS_${config} "-O1 -g1 -DNDEBUG")
    set(CMAKE_C_FLAGS_${config} "-O1 -g1 -DNDEBUG")
  endforeach()
endif()
# The project's libraries are static, so that kinviz is one self-contained program. The
# sanitizer build makes them shared: its ninety test programs then link in a fraction of a second
# each instead of copying ~150 MB of instrumented code into every one (15 GB in all).
set(KINVIZ_LIBRARY_TYPE STATIC)
if(KINVIZ_SANITIZE)
  set(KINVIZ_LIBRARY_TYPE SHARED)
endif()
if(KINVIZ_LIBFUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KINVIZ_LIBFUZZER needs clang (-DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # Coverage for libFuzzer and ASan+UBSan in every object the entry points link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# Mesh files (STL, OBJ, COLLADA) of scene bodies and robot descriptions: kinematics/scene/mesh/.
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GL REQUIRED IMPORTED_TARGET gl)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# The vector backend (SVG, PDF) and its fonts: cairo with its FreeType font backend.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf cairo-ft freetype2)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)

# Debian's Eigen headers trigger these under -Wpedantic/-Wextra; treat them as system headers.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_eigen_inc}")

include(cmake/precompiled_headers.cmake)
add_subdirectory(kinematics)
add_subdirectory(render)
add_subdirectory(app)

if(KINVIZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KINVIZ_BUILD_BENCH)
  add_subdirectory(bench)
endif()
