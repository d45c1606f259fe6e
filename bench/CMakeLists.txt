# Google Benchmark programs, one per concern: bench/NAME_bench.cpp.
find_package(benchmark REQUIRED)
file(GLOB BHYDRO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${BHYDRO_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bhydro benchmark::benchmark benchmark::benchmark_main)
  if(TARGET bhydro_render AND name MATCHES "^render")
    target_link_libraries(${name} PRIVATE bhydro_render_capture)
  endif()
  if(TARGET bhydro_demos)
    target_link_libraries(${name} PRIVATE bhydro_demos)
  endif()
  target_compile_definitions(${name} PRIVATE BHYDRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The soak run (bench/soak.cpp): a program with its duration as argument, not a Google Benchmark.
add_executable(bhydro_soak soak.cpp)
target_link_libraries(bhydro_soak PRIVATE bhydro nlohmann_json::nlohmann_json)
