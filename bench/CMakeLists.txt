# Google Benchmarks: one executable per bench/*_bench.cpp. Run them by hand (see docs/benchmarks.md).
find_package(benchmark REQUIRED)
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE kinviz_app benchmark::benchmark)
endforeach()
