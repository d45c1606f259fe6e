# Sanitizer and fuzzer flags for every target of the build (docs/development.md).
#   -DBHYDRO_SANITIZE=address,undefined   ASan + UBSan on every target, UBSan findings fatal
#   -DBHYDRO_FUZZ=ON                      clang only: the fuzz_* harnesses in fuzz/, their readers
#                                         with libFuzzer coverage; implies address,undefined
# The flags are set with add_compile_options/add_link_options before any target is made, so the
# library, the CLI, the tests, the benchmarks and the demos are all built the same way, and
# BHYDRO_SANITIZE_FLAGS is handed to the package consumer test (tests/CMakeLists.txt).
if(BHYDRO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BHYDRO_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang; the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT BHYDRO_SANITIZE)
    set(BHYDRO_SANITIZE "address,undefined" CACHE STRING "Sanitizers on every target" FORCE)
  endif()
endif()

set(BHYDRO_SANITIZE_FLAGS "")
# libFuzzer's coverage instrumentation, for the harnesses' readers alone (fuzz/CMakeLists.txt:
# bhydro_fuzz_readers, bhydro_fuzz_support and fuzz_scene's own copy of the scene parser), not
# for the libraries the tests, the CLI and the demos link: its comparison hooks and edge
# counters cost the instrumented panel solver about 19 % of its CPU (docs/development.md,
# "Measured, fifth session") and buy nothing outside a fuzzer.
set(BHYDRO_FUZZ_COVERAGE_FLAGS "")
if(BHYDRO_FUZZ)
  set(BHYDRO_FUZZ_COVERAGE_FLAGS -fsanitize=fuzzer-no-link)
endif()
if(BHYDRO_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding aborts the program, so the test that reaches it fails
  # (the same as UBSAN_OPTIONS=halt_on_error=1, but without depending on the environment).
  # -fno-omit-frame-pointer: whole stacks in the reports.
  set(BHYDRO_SANITIZE_FLAGS -fsanitize=${BHYDRO_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # File and line in the reports at a fraction of -g's compile time (any build type).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    list(APPEND BHYDRO_SANITIZE_FLAGS -gline-tables-only)
  else()
    list(APPEND BHYDRO_SANITIZE_FLAGS -g1)
  endif()
  add_compile_options(${BHYDRO_SANITIZE_FLAGS})
  add_link_options(${BHYDRO_SANITIZE_FLAGS})
  # The debug line tables name the source tree as "." (compile only): the objects no longer
  # depend on where the tree is, so ccache (with CCACHE_BASEDIR above the trees) shares the
  # instrumented build between checkouts and worktrees; without the map it hashes the build
  # directory into every -g compile and nothing is shared. Reports still name the files
  # (./plugin/src/..., or relative to ./build-asan/... when ccache rewrote the paths).
  add_compile_options(-fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.)
  message(STATUS "bullet-hydro: sanitizers ${BHYDRO_SANITIZE_FLAGS}")
endif()
