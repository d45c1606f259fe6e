# libFuzzer harnesses (BHYDRO_FUZZ=ON, clang): one fuzz_NAME.cpp per input reader, each with its
# seed corpus in corpus/NAME/ (docs/development.md). Every target of the build carries
# -fsanitize=address,undefined (cmake/BulletHydroSanitizers.cmake); libFuzzer's coverage
# (-fsanitize=fuzzer-no-link, BHYDRO_FUZZ_COVERAGE_FLAGS) is given here to what the harnesses
# read with, and to nothing the test suite links (it costs the instrumented panel solver about
# 19 % of its CPU). The harnesses add libFuzzer's main. `fuzz_all` builds them all.
#
# The mesh and database harnesses link a static library of the reader sources alone (the 24
# translation units their entry points reach, found from the objects' undefined symbols), not
# the whole of bhydro: building them takes minutes instead of the whole instrumented library
# (about 170 translation units), and the fuzzer's coverage map holds the readers' code only.
# fuzz_scene (parseScene, in the Bullet adapter) links bhydro, which has no coverage, and
# compiles its own instrumented copy of plugin/src/bullet/scene_parser.cpp: the executable's
# definitions (parseScene and its helpers, all but parseScene in an anonymous namespace) take
# the place of libbhydro's, so the fuzzer sees the scene parser's edges. The loaders a scene
# names (meshes, databases) run uninstrumented there: their own harnesses cover them.
set(BHYDRO_FUZZ_READER_SOURCES
  database/aqwa_import.cpp database/bemio_io.cpp database/capytaine_import.cpp database/h5_util.cpp database/isolated_read.cpp
  database/json_io.cpp database/nemoh_import.cpp database/netcdf3_header.cpp database/text_util.cpp database/wamit_import.cpp
  hydro_database.cpp mesh/mesh.cpp mesh/mesh_io.cpp mesh/mesh_self_intersection.cpp mesh/mesh_validation.cpp
  mesh/gltf_check.cpp mesh/obj_reader.cpp mesh/ply_reader.cpp mesh/stl_reader.cpp mesh/text_lines.cpp
  radiation/retardation_kernel.cpp radiation/special_functions.cpp waves/wave_kernels.cpp
  waves/waves.cpp)
# The packages of plugin/CMakeLists.txt that are scoped to its directory.
find_package(HDF5 REQUIRED COMPONENTS C)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(OpenMP COMPONENTS CXX)
list(TRANSFORM BHYDRO_FUZZ_READER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/plugin/src/core/)
add_library(bhydro_fuzz_readers STATIC ${BHYDRO_FUZZ_READER_SOURCES})
target_compile_options(bhydro_fuzz_readers PRIVATE ${BHYDRO_FUZZ_COVERAGE_FLAGS})
target_include_directories(bhydro_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/plugin/include
                           PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(bhydro_fuzz_readers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json assimp::assimp
                      ${HDF5_C_LIBRARIES} PkgConfig::FFTW3 PkgConfig::NETCDF)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bhydro_fuzz_readers PUBLIC OpenMP::OpenMP_CXX)
endif()

# The harnesses' shared pieces, once for the reader harnesses; fuzz_scene compiles its own copy
# against bhydro.
add_library(bhydro_fuzz_support STATIC harness_support.cpp)
target_compile_options(bhydro_fuzz_support PRIVATE ${BHYDRO_FUZZ_COVERAGE_FLAGS})
target_link_libraries(bhydro_fuzz_support PUBLIC bhydro_fuzz_readers)

add_custom_target(fuzz_all)
file(GLOB BHYDRO_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${BHYDRO_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "fuzz_scene")
    add_executable(${name} ${src} harness_support.cpp ${PROJECT_SOURCE_DIR}/plugin/src/bullet/scene_parser.cpp)
    target_link_libraries(${name} PRIVATE bhydro nlohmann_json::nlohmann_json)
  else()
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE bhydro_fuzz_support)
  endif()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_all ${name})
endforeach()
