# libFuzzer entry points for the scene parser and evaluator, the expression compiler and the PNG
# decoder (tests/fuzz/libfuzzer_entry.cpp with the targets of fuzz_targets.cpp), built only with
# -DKINVIZ_LIBFUZZER=ON and clang (the top-level CMakeLists instruments everything with
# -fsanitize=fuzzer-no-link and ASan+UBSan then). They link the application: the generated
# target runs whole commands (figure, render, ...), and fuzz_targets.cpp dispatches to it.
# docs/testing.md, "libFuzzer", says how to run them.
add_library(kinviz_fuzz_generated STATIC ${CMAKE_CURRENT_LIST_DIR}/generated_target.cpp
                                         ${CMAKE_CURRENT_LIST_DIR}/scene_generator.cpp
                                         ${CMAKE_CURRENT_LIST_DIR}/option_generator.cpp)
target_include_directories(kinviz_fuzz_generated PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinviz_fuzz_generated PUBLIC kinviz_app)
foreach(target Scene Expression Png Generated)
  string(TOLOWER ${target} name)
  add_executable(kinviz_libfuzz_${name} ${CMAKE_CURRENT_LIST_DIR}/libfuzzer_entry.cpp
                                        ${CMAKE_CURRENT_LIST_DIR}/fuzz_targets.cpp)
  target_compile_definitions(kinviz_libfuzz_${name} PRIVATE KINVIZ_FUZZ_TARGET=${target})
  target_link_libraries(kinviz_libfuzz_${name} PRIVATE kinviz_fuzz_generated)
  target_link_options(kinviz_libfuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
