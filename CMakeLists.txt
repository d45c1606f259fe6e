cmake_minimum_required(VERSION 3.22)
project(BulletHydro VERSION 0.1.0 LANGUAGES C CXX)

# bullet-hydro: nonlinear hydrodynamics for the Bullet physics engine.
# Targets:
#   BulletHydro::bhydro_core  physics core (meshes, waves, clipping, BEM), no Bullet, no rendering
#   BulletHydro::bhydro       the Bullet adapter (HydroWorld, scenes), built on Bullet's float64 build
#   bhydro_render             off-screen renderer (OSMesa), optional: draws frame descriptions, no Bullet
#   bhydro_render_capture     frames from a Simulation or a recorded run, glTF export (render_capture/)
#   bhydro                    the command-line program

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Inline member functions (Eigen's evaluators and products, nlohmann/json's, the project's
# headers') that a library does not inline are emitted hidden in it: each library calls its own
# instance directly instead of through the PLT to whichever instance the dynamic linker found
# first (free inline functions keep default visibility). Under ASan + UBSan the suite runs about
# twice as fast with it (docs/development.md, "Measured, sixth session"). No header of the
# project has a static local in an inline function, the one case where each library would get
# its own copy.
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BHYDRO_BUILD_TESTS "Build the unit tests" ON)
option(BHYDRO_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(BHYDRO_BUILD_RENDER "Build the OSMesa off-screen renderer" ON)
option(BHYDRO_BUILD_PYTHON "Build the Python module bhydro (when pybind11, python3-dev and numpy are found)" ON)
option(BHYDRO_NATIVE "Vectorise the wave kernels for the build machine (-march=native)" ON)
set(BHYDRO_SANITIZE "" CACHE STRING "Sanitizers on every target, e.g. address,undefined (docs/development.md)")
option(BHYDRO_FUZZ "Build the libFuzzer harnesses fuzz_* in fuzz/ (clang only; implies address,undefined)" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BulletHydroDependencies)
include(BulletHydroSanitizers)

add_subdirectory(plugin)
if(BHYDRO_BUILD_RENDER)
  add_subdirectory(render)
  add_subdirectory(render_capture)
endif()
add_subdirectory(demos)
add_subdirectory(apps)
if(BHYDRO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BHYDRO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BHYDRO_FUZZ)
  add_subdirectory(fuzz)
endif()
if(BHYDRO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Package export: find_package(BulletHydro) gives BulletHydro::bhydro.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)
install(EXPORT BulletHydroTargets NAMESPACE BulletHydro::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/BulletHydro)
export(EXPORT BulletHydroTargets NAMESPACE BulletHydro::
       FILE ${CMAKE_CURRENT_BINARY_DIR}/BulletHydroTargets.cmake)
configure_package_config_file(cmake/BulletHydroConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/BulletHydroConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/BulletHydro)
# The build tree is a usable package too (BulletHydro_DIR=build).
configure_file(cmake/BulletHydroDependencies.cmake ${CMAKE_CURRENT_BINARY_DIR}/BulletHydroDependencies.cmake COPYONLY)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/BulletHydroConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/BulletHydroConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/BulletHydroConfigVersion.cmake
              cmake/BulletHydroDependencies.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/BulletHydro)
