# Precompiled headers: the standard library, Eigen and (for the tests) GoogleTest headers that
# nearly every translation unit includes are parsed once per target instead of once per file.
# Parsing them is most of a file's compile time (so3_test.cpp: 8.0 s of CPU, 5.6 s with the
# header precompiled), and the CI builds the tree twice from scratch.
# Only external headers are listed: the project's own headers change often and would rebuild
# everything. A file still includes what it uses (the precompiled header only makes it cheap).
# The sanitizer build uses them; the Release build does not: GCC 12 loses the system-header
# status of libstdc++ code that comes from a precompiled header, and at -O2 and above its known
# false -Warray-bounds and -Wstringop-overflow reports inside std::string (GCC bug 105329, as
# -Wrestrict above) then reach our files (framing_items.cpp, scene_view.cpp, four tests). Turning
# those warnings off would lose them for our own code in the one optimised build.
if(KINVIZ_SANITIZE)
  set(kinviz_pch_default ON)
else()
  set(kinviz_pch_default OFF)
endif()
option(KINVIZ_PCH "Precompile the standard, Eigen and GoogleTest headers" ${kinviz_pch_default})
# With them (the sanitizer build, -O1) GCC 12 still reports the -Wstringop-overflow ones.
if(KINVIZ_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-stringop-overflow)
endif()

set(KINVIZ_PCH_COMMON
    <algorithm>
    <array>
    <cmath>
    <cstdint>
    <functional>
    <map>
    <memory>
    <optional>
    <sstream>
    <stdexcept>
    <string>
    <string_view>
    <utility>
    <vector>
    <Eigen/Core>
    <Eigen/Geometry>
    <Eigen/LU>)

# kinviz_precompile(TARGET [GTEST]): TARGET's own precompiled header of the common headers
# (and of GoogleTest with GTEST).
function(kinviz_precompile target)
  if(NOT KINVIZ_PCH)
    return()
  endif()
  set(headers ${KINVIZ_PCH_COMMON})
  if("GTEST" IN_LIST ARGN)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()

# kinviz_reuse_precompiled(TARGET FROM): TARGET uses FROM's precompiled header (both must be
# compiled with the same flags and definitions, as the test programs and their main are).
function(kinviz_reuse_precompiled target from)
  if(KINVIZ_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
