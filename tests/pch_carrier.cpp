// Compiled only to make a module's precompiled header for its tests (tests/CMakeLists.txt,
// kinviz_add_tests): a target with the tests' own flags and definitions needs one source.
