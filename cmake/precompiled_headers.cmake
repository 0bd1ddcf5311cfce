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
option(KINVIZ_PCH "Precompile the standard and Eigen headers of the libraries" ${kinviz_pch_default})
# The test programs precompile theirs in every build (with GoogleTest's): parsing the headers
# was most of the Release build's time, about 190 test files at 4-6 s of CPU each. There the false
# reports are turned off instead, for the tests' own code only (assertions and oracles; the
# libraries keep every warning in the Release build).
option(KINVIZ_TEST_PCH "Precompile the standard, Eigen and GoogleTest headers of the tests" ON)
# With them (the sanitizer build, -O1) GCC 12 still reports the -Wstringop-overflow ones: off
# where a precompiled header is used, and -Warray-bounds and -Wstringop-overread too in the test
# programs.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(kinviz_pch_warnings -Wno-stringop-overflow)
  set(kinviz_test_pch_warnings -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
endif()
if(KINVIZ_PCH)
  add_compile_options(${kinviz_pch_warnings})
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

# kinviz_precompile(TARGET): a library's own precompiled header of the common headers.
function(kinviz_precompile target)
  if(KINVIZ_PCH)
    target_precompile_headers(${target} PRIVATE ${KINVIZ_PCH_COMMON})
  endif()
endfunction()

# kinviz_precompile_tests(TARGET): a test carrier's precompiled header of the common headers and
# GoogleTest's.
function(kinviz_precompile_tests target)
  if(KINVIZ_TEST_PCH)
    target_precompile_headers(${target} PRIVATE ${KINVIZ_PCH_COMMON} <gtest/gtest.h>)
    target_compile_options(${target} PRIVATE ${kinviz_test_pch_warnings})
  endif()
endfunction()

# kinviz_reuse_precompiled_tests(TARGET FROM): TARGET uses FROM's precompiled header (both must
# be compiled with the same flags and definitions, as the test programs and their carrier are).
function(kinviz_reuse_precompiled_tests target from)
  if(KINVIZ_TEST_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
    target_compile_options(${target} PRIVATE ${kinviz_test_pch_warnings})
  endif()
endfunction()
