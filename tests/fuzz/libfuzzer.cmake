# libFuzzer entry points for the scene parser and evaluator, the expression compiler and the PNG
# decoder (tests/fuzz/libfuzzer_entry.cpp with the targets of fuzz_targets.cpp), built only with
# -DKINVIZ_LIBFUZZER=ON and clang (the top-level CMakeLists instruments everything with
# -fsanitize=fuzzer-no-link and ASan+UBSan then). They link only what the targets reach:
# the core and the scene layer, and the PNG reader with its file helpers, not the renderers.
# docs/testing.md, "libFuzzer", says how to run them.
add_library(kinviz_fuzz_png STATIC ${PROJECT_SOURCE_DIR}/app/io/png.cpp
                                   ${PROJECT_SOURCE_DIR}/app/io/atomic_file.cpp
                                   ${PROJECT_SOURCE_DIR}/app/io/temp_cleanup.cpp
                                   ${PROJECT_SOURCE_DIR}/app/cli/short_path.cpp)
target_include_directories(kinviz_fuzz_png PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinviz_fuzz_png PUBLIC scene PkgConfig::DEFLATE PNG::PNG ZLIB::ZLIB)

foreach(target Scene Expression Png)
  string(TOLOWER ${target} name)
  add_executable(kinviz_libfuzz_${name} ${CMAKE_CURRENT_LIST_DIR}/libfuzzer_entry.cpp
                                        ${CMAKE_CURRENT_LIST_DIR}/fuzz_targets.cpp)
  target_compile_definitions(kinviz_libfuzz_${name} PRIVATE KINVIZ_FUZZ_TARGET=${target})
  target_link_libraries(kinviz_libfuzz_${name} PRIVATE kinviz_fuzz_png)
  target_link_options(kinviz_libfuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
