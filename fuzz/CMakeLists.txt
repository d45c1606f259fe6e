# libFuzzer harnesses (BHYDRO_FUZZ=ON, clang): one fuzz_NAME.cpp per input reader, each with its
# seed corpus in corpus/NAME/ (docs/development.md). Every library of the build already carries
# -fsanitize=fuzzer-no-link,address,undefined (cmake/BulletHydroSanitizers.cmake); the
# harnesses add libFuzzer's main. `fuzz_all` builds them all.
add_library(bhydro_fuzz_support STATIC harness_support.cpp)
target_link_libraries(bhydro_fuzz_support PUBLIC bhydro)
add_custom_target(fuzz_all)
file(GLOB BHYDRO_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${BHYDRO_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bhydro_fuzz_support)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_all ${name})
endforeach()
