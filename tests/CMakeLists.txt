# One test program per source file, mirroring plugin/src one to one: NAME_test.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB BHYDRO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_library(bhydro_test_support STATIC test_support.cpp)
target_link_libraries(bhydro_test_support PUBLIC bhydro GTest::gtest)
target_include_directories(bhydro_test_support PUBLIC ${PROJECT_SOURCE_DIR}/validation)
target_compile_definitions(bhydro_test_support PUBLIC
  BHYDRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BHYDRO_CLI_PATH="$<TARGET_FILE:bhydro_cli>")
# Under the sanitizers (BHYDRO_SANITIZE) everything runs 2-5 times slower: longer timeouts, and
# the runtime options every test gets (docs/development.md): UBSan stops at its first finding,
# LeakSanitizer skips the third-party leaks listed in lsan.supp.
set(BHYDRO_TEST_TIMEOUT 600)
set(BHYDRO_DISCOVERY_TIMEOUT 60)
set(BHYDRO_SANITIZER_ENV "")
if(BHYDRO_SANITIZE)
  # A test whose problem is too large for the instrumented build may take a smaller one under
  # #ifdef BHYDRO_SANITIZED, saying so (docs/development.md lists them).
  target_compile_definitions(bhydro_test_support PUBLIC BHYDRO_SANITIZED=1)
  set(BHYDRO_TEST_TIMEOUT 2400)
  set(BHYDRO_DISCOVERY_TIMEOUT 300)
  # For the package consumer (its own build, without sanitizer_default_options.cpp).
  set(BHYDRO_SANITIZER_ENV
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
      "ASAN_OPTIONS=detect_leaks=1"
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
foreach(src ${BHYDRO_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bhydro_test_support GTest::gtest_main)
  if(TARGET bhydro_render AND name MATCHES "^render")
    target_link_libraries(${name} PRIVATE bhydro_render_capture)
  endif()
  if(name MATCHES "^render_gltf")
    # The exported glb is read back with assimp.
    target_link_libraries(${name} PRIVATE assimp::assimp)
  endif()
  if(TARGET bhydro_demos AND name MATCHES "^demo")
    target_link_libraries(${name} PRIVATE bhydro_demos)
  endif()
  if(name MATCHES "^capytaine" OR name MATCHES "^db_cli")
    # Capytaine's datasets are written here with netCDF-C, NetCDF3 classic and NetCDF4.
    target_link_libraries(${name} PRIVATE PkgConfig::NETCDF)
  endif()
  if(name MATCHES "^database" OR name MATCHES "^bemio")
    # The database tests write foreign-layout HDF5 files (BEMIO, NetCDF4) with the C API.
    find_package(HDF5 REQUIRED COMPONENTS C)
    target_include_directories(${name} PRIVATE ${HDF5_C_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${HDF5_C_LIBRARIES})
  endif()
  add_dependencies(${name} bhydro_cli)
  set(test_env_property "")
  if(BHYDRO_SANITIZE)
    # The sanitizer options are built in (sanitizer_default_options.cpp).
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_default_options.cpp)
    target_compile_definitions(${name} PRIVATE BHYDRO_LSAN_SUPPRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
    if(name MATCHES "_mpi_test$")
      # Open MPI's components (dlopen'ed by MPI_Init, unloaded by MPI_Finalize) leave their
      # allocations behind; LeakSanitizer sees them after the unload as frames of an "<unknown
      # module>", which no suppression can name. Leak checking off for the ranks of these two
      # programs only (ASan and UBSan stay on; one value: gtest_discover_tests would split a list).
      set(test_env_property ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endif()
  endif()
  # A test that calls GTEST_SKIP (e.g. sweep_mpi_test without mpirun) is reported skipped.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT ${BHYDRO_DISCOVERY_TIMEOUT}
                       PROPERTIES TIMEOUT ${BHYDRO_TEST_TIMEOUT} ${test_env_property}
                                  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()

# The exported package works for a downstream project: find_package(BulletHydro).
add_test(NAME PackageConsumer COMMAND ${CMAKE_COMMAND}
         -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
         -DPACKAGE_DIR=${PROJECT_BINARY_DIR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
         "-DSANITIZE_FLAGS=${BHYDRO_SANITIZE_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run.cmake)
set_tests_properties(PackageConsumer PROPERTIES TIMEOUT ${BHYDRO_TEST_TIMEOUT} ENVIRONMENT "${BHYDRO_SANITIZER_ENV}"
                     COST 23)

# The longest tests first under ctest -j (ctest_costs.cmake), read after the discovered tests'
# lists (appended last to TEST_INCLUDE_FILES, after every gtest_discover_tests above).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/ctest_costs.cmake)
