# libFuzzer harnesses (BHYDRO_FUZZ=ON, clang): one fuzz_NAME.cpp per input reader, each with its
# seed corpus in corpus/NAME/ (docs/development.md). Every library of the build already carries
# -fsanitize=fuzzer-no-link,address,undefined (cmake/BulletHydroSanitizers.cmake).
file(GLOB BHYDRO_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${BHYDRO_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} fuzz_support.cpp)
  target_link_libraries(${name} PRIVATE bhydro)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
